#include "studies/study.hpp"

#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "core/engine_fingerprint.hpp"
#include "core/state_hash.hpp"
#include "studies/scenario.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

void writeJson(const fs::path& p, const nlohmann::json& j) { tables::writeTextAtomically(p.string(), j.dump(2) + "\n"); }

nlohmann::json finishedRunRecord(const fs::path& run_dir) {
  auto j = readJson(run_dir / "run.json");
  if (j.is_null() || j.value("status", "") != "done" || !fs::exists(run_dir / "result.json")) return nullptr;
  return j;
}

fs::path prepareStudyDir(const std::string& manifest, const std::string& out) {
  const Manifest m = loadManifest(manifest);
  expand(m);  // the whole sweep is valid before anything is written
  const fs::path dir = fs::path(out) / m.name;
  fs::create_directories(dir);
  std::ifstream in(manifest);
  std::stringstream text;
  text << in.rdbuf();
  tables::writeTextAtomically((dir / "manifest.toml").string(), text.str());
  return dir;
}

NeededStages neededStages(const Study& s, const std::vector<const RunSpec*>& unfinished) {
  NeededStages n;
  std::set<std::string> specimens, grounds;
  for (const RunSpec* r : unfinished) {
    if (s.cachesConsolidation()) {
      const std::string ck = s.consolidationKey(*r);
      if (grounds.insert(ck).second) n.consolidations.push_back({ck, r});
      if (s.consolidationDone(ck)) continue;
    }
    if (const std::string sk = s.specimenKey(*r); specimens.insert(sk).second) n.specimens.push_back({sk, r});
  }
  return n;
}

PendingWork pendingWork(const Study& s) {
  PendingWork w;
  std::vector<const RunSpec*> unfinished;
  for (const auto& r : s.runs)
    if (!s.runDone(r)) {
      unfinished.push_back(&r);
      w.runs.push_back("run:" + r.id);
    }
  const NeededStages n = neededStages(s, unfinished);
  for (const auto& st : n.specimens)
    if (!s.specimenDone(st.key)) w.specimens.push_back("specimen:" + st.key);
  for (const auto& st : n.consolidations)
    if (!s.consolidationDone(st.key)) w.consolidations.push_back("consolidation:" + st.key);
  return w;
}

const std::string& thisEngine() {
  static const std::string f = core::hexHash(core::engineFingerprint());
  return f;
}

std::string thisEngineFor(const ParamSet& params) {
  ParamSet physics;  // what materialFrom and environmentFrom read, less the environment's name
  for (const auto& [k, v] : params)
    if (k.starts_with("material.") || k.starts_with("environment.")) physics[k] = v;
  static std::mutex mutex;
  static std::map<std::string, std::string> known;
  const std::string key = toJson(physics).dump();
  const std::lock_guard<std::mutex> hold(mutex);
  auto it = known.find(key);
  if (it == known.end())
    it = known.emplace(key, core::hexHash(engineFingerprint(materialFrom(params), environmentFrom(params)))).first;
  return it->second;
}

EngineVerdict engineVerdict(const nlohmann::json& run_record, const ParamSet& params) {
  const auto verdict = [](const std::string& recorded, const std::string& mine) {
    return recorded == mine ? EngineMatch::Same : EngineMatch::Other;
  };
  if (const std::string own = tables::provenanceField(run_record, "run_engine_fingerprint"); own != tables::kUnknownMaker)
    return {verdict(own, thisEngineFor(params)), true};
  if (const std::string engine = tables::recordedEngine(run_record); engine != tables::kUnknownMaker)
    return {verdict(engine, thisEngine()), false};
  return {};
}

std::map<RunMaker, int> finishedRunMakers(const Study& s) {
  std::map<RunMaker, int> out;
  for (const auto& r : s.runs)
    if (const auto j = s.doneRecord(r); !j.is_null())
      ++out[{tables::recordedBinary(j), tables::recordedEngine(j), engineVerdict(j, r.params)}];
  return out;
}

}  // namespace regolith::studies
