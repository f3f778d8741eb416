#pragma once
// A study folder (OUT/<study>) as the runner and the Slurm submitter see it: its manifest, its
// runs, where each stage and run keeps its files, and what is finished.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/manifest.hpp"
#include "studies/scenario_table.hpp"

namespace regolith::studies {

// A JSON file, or null if it is missing or unreadable (e.g. being replaced).
nlohmann::json readJson(const std::filesystem::path& p);
// A run folder's run.json if the run finished there (it says "done" and result.json exists);
// null otherwise.
nlohmann::json finishedRunRecord(const std::filesystem::path& run_dir);
void writeJson(const std::filesystem::path& p, const nlohmann::json& j);  // atomically

// Copies the manifest into OUT/<study>/manifest.toml after validating all of it; returns the
// study folder.
std::filesystem::path prepareStudyDir(const std::string& manifest, const std::string& out);

struct Study {
  std::filesystem::path dir, cache;
  Manifest manifest;
  std::vector<RunSpec> runs;

  explicit Study(const std::filesystem::path& study_dir)
      : dir(study_dir), cache(study_dir.parent_path() / "cache"),
        manifest(loadManifest((study_dir / "manifest.toml").string())), runs(expand(manifest)) {}

  std::filesystem::path specimenDir(const std::string& key) const { return cache / ("specimen-" + key); }
  std::filesystem::path consolidatedDir(const std::string& key) const { return cache / ("consolidated-" + key); }
  // Cutting and repose start from a consolidated ground shared by every run of one seed,
  // gravity and environment (the consolidation scenario consolidates within the run).
  bool cachesConsolidation() const { return scenarioKind(manifest.scenario).starts_from_ground; }
  std::string consolidationKey(const RunSpec& r) const { return stageKey(r.params, Stage::Consolidation); }
  bool consolidationDone(const std::string& key) const {
    return std::filesystem::exists(consolidatedDir(key) / "result.json") &&
           std::filesystem::exists(consolidatedDir(key) / "consolidated.h5");
  }
  // The job a run waits for.
  std::string prerequisite(const RunSpec& r) const {
    return cachesConsolidation() ? "consolidation:" + consolidationKey(r) : "specimen:" + specimenKey(r);
  }
  std::filesystem::path runDir(const RunSpec& r) const { return dir / r.id; }
  std::string specimenKey(const RunSpec& r) const { return stageKey(r.params, Stage::Specimen); }
  bool specimenDone(const std::string& key) const {
    return std::filesystem::exists(specimenDir(key) / "specimen.json");
  }
  // A finished run's run.json; null while it is not finished.
  nlohmann::json doneRecord(const RunSpec& r) const { return finishedRunRecord(runDir(r)); }
  bool runDone(const RunSpec& r) const { return !doneRecord(r).is_null(); }
  const RunSpec* findRun(const std::string& id) const {
    for (const auto& r : runs)
      if (r.id == id) return &r;
    return nullptr;
  }
};

// The stages that the unfinished runs `unfinished` need, made or not, in the order of first
// use: each one's consolidated ground (where the scenario caches one), and the specimen of each
// whose ground is not made yet (a made ground needs no specimen). run, status and submit all
// follow it, so none of them makes a stage that nothing left will read.
struct NeededStage {
  std::string key;
  const RunSpec* run;  // the first of `unfinished` that needs it
};
struct NeededStages {
  std::vector<NeededStage> specimens, consolidations;
};
NeededStages neededStages(const Study& s, const std::vector<const RunSpec*>& unfinished);

// The jobs still to do, stage by stage, in the order they must run: specimens, consolidated
// grounds (cutting only), runs. Names are "specimen:<key>", "consolidation:<key>", "run:<id>".
struct PendingWork {
  std::vector<std::string> specimens, consolidations, runs;
};
PendingWork pendingWork(const Study& s);


// This binary's engine fingerprint (hex) of the default material in both built-in environments,
// as `regolith --version` prints it and every record's `provenance.engine_fingerprint` holds.
const std::string& thisEngine();
// This binary's engine fingerprint (hex) of a run's own material and environment, as its
// record's `provenance.run_engine_fingerprint` holds; worked out once per material and
// environment (a few tens of ms each).
std::string thisEngineFor(const ParamSet& params);

// Whether the binary that made a finished run had this binary's engine: judged on the run's own
// material and environment where its record carries `run_engine_fingerprint` (`own`), else on
// the default material alone (records before it: a change to a branch that only other materials
// reach goes unseen there), or not at all (records before either).
enum class EngineMatch { Unknown, Same, Other };
struct EngineVerdict {
  EngineMatch match = EngineMatch::Unknown;
  bool own = false;
  auto operator<=>(const EngineVerdict&) const = default;
};
EngineVerdict engineVerdict(const nlohmann::json& run_record, const ParamSet& params);

// How many finished runs each binary and engine fingerprint (recordedBinary, recordedEngine)
// made, and how their engine compares with this binary's. Run ids leave out the code version,
// so a resumed study can mix binaries; the fingerprint tells whether their engines step to the
// same bits.
struct RunMaker {
  std::string binary, engine;
  EngineVerdict verdict;
  auto operator<=>(const RunMaker&) const = default;
};
std::map<RunMaker, int> finishedRunMakers(const Study& s);

}  // namespace regolith::studies
