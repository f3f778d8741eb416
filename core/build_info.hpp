#pragma once
// What built this binary: stamped into every output (provenance).
#include <string>

namespace regolith::core {

struct BuildInfo {
  std::string version;
  std::string git_commit;
  bool git_dirty;
  std::string compiler;
  std::string flags;
};

const BuildInfo& buildInfo();

}  // namespace regolith::core
