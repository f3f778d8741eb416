#include "studies/expand.hpp"

#include <set>

#include <fmt/format.h>

#include "studies/manifest.hpp"
#include "tables/bodies.hpp"

namespace regolith::studies {

int runExpand(const std::string& path) {
  const Manifest m = loadManifest(path);
  const auto runs = expand(m);
  fmt::print("study {} (scenario {}, root_seed {}): {} runs\n", m.name, m.scenario, m.root_seed, runs.size());
  std::string header = fmt::format("{:<14}", "run_id");
  for (const auto& axis : m.sweep) header += fmt::format(" {:>14}", axis.path);
  header += fmt::format(" {:>14} {:>14}", "specimen", "run_steps");
  fmt::print("{}\n", header);
  // Each cached stage is counted once, as the runner makes it once for every run that shares it.
  double runs_work = 0, specimens_work = 0, grounds_work = 0;
  std::set<std::string> specimens, grounds;
  for (const auto& r : runs) {
    std::string row = fmt::format("{:<14}", r.id);
    for (const auto& [k, v] : r.swept) {
      std::string s = describe(v);
      if (s.size() > 2 && s.front() == '"') s = s.substr(1, s.size() - 2);
      if (k == "gravity" && std::holds_alternative<double>(v))
        if (const auto body = tables::bodyOfGravityFactor(std::get<double>(v))) s = fmt::format("{:.4g} {}", std::get<double>(v), *body);
      row += fmt::format(" {:>14}", s);
    }
    const JobWork work = estimateJobWork(r.params, m.scenario);
    runs_work += work.run;
    const std::string specimen = stageKey(r.params, Stage::Specimen);
    if (specimens.insert(specimen).second) specimens_work += work.specimen;
    if (work.consolidation > 0 && grounds.insert(stageKey(r.params, Stage::Consolidation)).second)
      grounds_work += work.consolidation;
    row += fmt::format(" {:>14} {:>14.3g}", specimen, work.run);
    fmt::print("{}\n", row);
  }
  fmt::print("estimated work: {:.3g} particle-steps in all: the runs {:.3g}, {} specimen(s) {:.3g}",
             runs_work + specimens_work + grounds_work, runs_work, specimens.size(), specimens_work);
  if (!grounds.empty()) fmt::print(", {} consolidated ground(s) {:.3g}", grounds.size(), grounds_work);
  fmt::print(" (stages counted to their time limits: an upper bound for them)\n");
  return 0;
}

}  // namespace regolith::studies
