#pragma once
// Study manifests (manifests/*.toml, schema 1): parsing with strict validation, and expansion
// into runs with content-derived identities. The schema is documented in manifests/README.md.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "studies/parameters.hpp"

namespace regolith::studies {

inline constexpr std::int64_t kManifestSchema = 1;

// A manifest that cannot run; the message reads "FILE:LINE: KEY.PATH: what is wrong".
struct ManifestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SweepAxis {
  std::string path;  // "gravity", "environment", "seed" or a parameter's dotted path
  std::vector<Value> values;
};

struct Manifest {
  std::string file;
  std::string name;
  std::string scenario;  // consolidation | cutting | repose | biaxial
  std::int64_t root_seed = 0;
  ParamSet base;  // every parameter: defaults, overridden by the manifest's tables
  std::map<std::string, ParamSet> environments;  // name -> {vdw, hamaker, layer_thickness}
  std::vector<SweepAxis> sweep;                  // gravity, environment, seed, then the others
  std::map<std::string, int> lines;              // where each key was set, for messages
};

struct RunSpec {
  std::string id;  // short hash of the canonical resolved parameters
  ParamSet params;  // everything the run depends on (thread count is not a parameter)
  std::vector<std::pair<std::string, Value>> swept;  // this run's value of each sweep axis
};

Manifest loadManifest(const std::string& path);
Manifest parseManifest(const std::string& text, const std::string& file_name);

// The Cartesian product of the sweep, in manifest order (the last axis varies fastest).
// Throws ManifestError for a combination that is inconsistent (e.g. d_min > d_max).
std::vector<RunSpec> expand(const Manifest& m);

// The replicate's RNG seed: a function of the root seed and the replicate index only.
std::uint64_t replicateSeed(std::int64_t root_seed, std::int64_t replicate);

// `key=value` (value as TOML writes it: 0.5, true, "contact_point"), checked as a manifest
// line would be: a known parameter, its type, bounds and choices. `where` names the source.
std::pair<std::string, Value> parseParameterAssignment(const std::string& assignment, const std::string& where);

// A parameter set as JSON (as run.json stores it) and back.
nlohmann::json toJson(const ParamSet& p);
ParamSet fromJson(const nlohmann::json& j);
// Canonical JSON of a parameter set (sorted keys, shortest round-trip numbers) and its hash.
std::string canonicalJson(const ParamSet& p);
std::string shortHash(const std::string& text);
// Whether parameters stored as JSON (a run.json's, perhaps from before an omit_at_default
// parameter existed) describe the same run as p.
bool sameIdentity(const nlohmann::json& stored, const ParamSet& p);

// The parameters a stage depends on (its own and earlier stages'), and the key of its cached
// result: their hash.
ParamSet stageParameters(const ParamSet& params, Stage stage);
std::string stageKey(const ParamSet& params, Stage stage);

// Particle-steps a job will take, for `expand`'s estimate and the runner's ETA: the specimen
// (every layer to its time limit, on half the disks on average), the cached consolidated ground
// (cutting and repose, to its time limit; 0 for the others, whose run does it) and the run (a
// slump to its expected duration, slumpDuration). Upper bounds, except the slump's.
struct JobWork {
  double specimen = 0, consolidation = 0, run = 0;
};
JobWork estimateJobWork(const ParamSet& params, const std::string& scenario);
// Simulated seconds the blade needs for its travel.
double cuttingDuration(const ParamSet& params);

}  // namespace regolith::studies
