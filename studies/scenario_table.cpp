#include "studies/scenario_table.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "studies/biaxial.hpp"
#include "studies/consolidation.hpp"
#include "studies/cutting.hpp"
#include "studies/manifest.hpp"
#include "studies/repose.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

const std::vector<ScenarioKind>& scenarioTable() {
  static const std::vector<ScenarioKind> table = {
      {.name = "consolidation",
       .starts_from_ground = false,
       .settles_under_gravity = true,
       .columns = consolidationColumns,
       .run_time = [](const ParamSet& p) { return getReal(p, "consolidation.max_time"); },
       .check = {},
       .run = [](const ParamSet& p, const std::string& specimen, const JobContext& ctx) { runConsolidation(p, specimen, ctx); },
       .reduce_again = {},
       .derived_columns = {},
       .derive = {},
       .study_tables =
           [](const fs::path& dir, const std::vector<std::string>& axes, const std::vector<ResultRow>& rows) {
             writeInitialStressTable((dir / "initial_stress.csv").string(), axes, rows);
           }},
      {.name = kCuttingScenario,
       .starts_from_ground = true,
       .settles_under_gravity = true,
       .columns = cuttingColumns,
       .run_time = cuttingDuration,
       .check = checkCuttingRun,
       .run = runCutting,
       .reduce_again = reduceRecordedSeriesAgain,
       .derived_columns = analyticCutColumns,
       .derive = analyticCut,
       .study_tables =
           [](const fs::path& dir, const std::vector<std::string>& axes, const std::vector<ResultRow>& rows) {
             writeVdwFractionTable((dir / "vdw_fraction.csv").string(), axes, rows);
             writeFitsTable((dir / "fits.csv").string(), axes, rows);
           }},
      {.name = "repose",
       .starts_from_ground = true,
       .settles_under_gravity = true,
       .columns = reposeColumns,
       .run_time = slumpDuration,
       .check = {},
       .run = runRepose,
       .reduce_again = {},
       .derived_columns = {},
       .derive = {},
       .study_tables = {}},
      {.name = "biaxial",
       .starts_from_ground = false,
       .settles_under_gravity = false,  // a weightless sample between platens
       .columns = biaxialColumns,
       .run_time =
           [](const ParamSet& p) {
             return getReal(p, "biaxial.isotropic_max_time") +
                    getReal(p, "biaxial.max_strain") / getReal(p, "biaxial.strain_rate");
           },
       .check = {},
       .run = runBiaxial,
       .reduce_again = {},
       .derived_columns = {},
       .derive = {},
       .study_tables =
           [](const fs::path& dir, const std::vector<std::string>& axes, const std::vector<ResultRow>& rows) {
             writeMohrCoulombTable((dir / "mohr_coulomb.csv").string(), axes, rows);
           }},
  };
  return table;
}

const ScenarioKind* findScenario(const std::string& name) {
  for (const auto& k : scenarioTable())
    if (k.name == name) return &k;
  return nullptr;
}

std::string scenarioNames() {
  std::string s;
  for (const auto& k : scenarioTable()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

const ScenarioKind& scenarioKind(const std::string& name) {
  if (const ScenarioKind* k = findScenario(name)) return *k;
  throw std::invalid_argument(fmt::format("scenario '{}' is not one of: {}", name, scenarioNames()));
}

}  // namespace regolith::studies
