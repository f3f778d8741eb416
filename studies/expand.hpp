#pragma once
#include <string>

namespace regolith::studies {
// `regolith expand MANIFEST`: prints the run table and the work estimate; runs nothing.
int runExpand(const std::string& manifest_path);
}  // namespace regolith::studies
