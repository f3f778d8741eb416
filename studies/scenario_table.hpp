#pragma once
// Every scenario, declared once: what its runs start from, its columns of summary.csv, the
// simulated time of a run (the work estimate), the checks a manifest's run must pass beyond
// each parameter's own, its run function and the tables it adds beside summary.csv. The
// manifest, the runner, status and expand ask this table: adding a scenario is its own file
// plus one entry in scenario_table.cpp.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "studies/parameters.hpp"
#include "studies/scenario.hpp"
#include "studies/study_tables.hpp"

namespace regolith::studies {

struct ScenarioKind {
  std::string name;
  // Runs start from a consolidated ground cached per seed, gravity and environment (else from
  // the specimen), and the scenario settles its disks under the run's gravity.
  bool starts_from_ground = false;
  bool settles_under_gravity = true;
  std::function<const std::vector<std::string>&()> columns;
  std::function<double(const ParamSet&)> run_time;  // simulated seconds of a run's own stage
  // A manifest's run: fail(key, message) where parameters that are each valid do not go together.
  std::function<void(const ParamSet&, const std::function<void(const std::string&, const std::string&)>& fail)> check;
  // One run: `input_h5` is the consolidated ground or the specimen (starts_from_ground).
  std::function<void(const ParamSet&, const std::string& input_h5, const JobContext&)> run;
  // A finished run's reductions worked out again from its recorded series (`summarize
  // --reduce-again`); the result.json columns it rewrote. Empty: the scenario has none.
  std::function<std::vector<std::string>(const ParamSet&, const std::string& run_dir)> reduce_again;
  // Columns of summary.csv worked out from a run's parameters and result beside the result's
  // own (names, then the values; empty: none).
  std::function<const std::vector<std::string>&()> derived_columns;
  std::function<std::map<std::string, std::string>(const ParamSet&, const std::map<std::string, std::string>& result)>
      derive;
  // Tables beside summary.csv from the finished runs (empty: none).
  std::function<void(const std::filesystem::path& study_dir, const std::vector<std::string>& extra_axes,
                     const std::vector<ResultRow>& rows)>
      study_tables;
};

const std::vector<ScenarioKind>& scenarioTable();
const ScenarioKind* findScenario(const std::string& name);  // nullptr when there is none
// Throws std::invalid_argument listing the scenarios there are.
const ScenarioKind& scenarioKind(const std::string& name);
std::string scenarioNames();  // "consolidation, cutting, repose, biaxial"

}  // namespace regolith::studies
