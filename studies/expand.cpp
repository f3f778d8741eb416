#include "expand.hpp"

#include <fmt/format.h>

#include "manifest.hpp"

namespace regolith {

int runExpand(const std::string& path) {
  const Manifest m = loadManifest(path);
  const auto runs = expand(m);
  fmt::print("study {} (scenario {}, root_seed {}): {} runs\n", m.name, m.scenario, m.root_seed, runs.size());
  std::string header = fmt::format("{:<14}", "run_id");
  for (const auto& axis : m.sweep) header += fmt::format(" {:>14}", axis.path);
  header += fmt::format(" {:>14} {:>14}", "specimen", "particle_steps");
  fmt::print("{}\n", header);
  double total = 0;
  for (const auto& r : runs) {
    std::string row = fmt::format("{:<14}", r.id);
    for (const auto& [k, v] : r.swept) {
      std::string s = describe(v);
      if (s.size() > 2 && s.front() == '"') s = s.substr(1, s.size() - 2);
      row += fmt::format(" {:>14}", s);
    }
    const double work = estimateWork(r.params, m.scenario);
    total += work;
    row += fmt::format(" {:>14} {:>14.3g}", stageKey(r.params, Stage::Specimen), work);
    fmt::print("{}\n", row);
  }
  fmt::print("estimated work: {:.3g} particle-steps in all (consolidation counted to its time limit: an upper bound)\n", total);
  return 0;
}

}  // namespace regolith
