#pragma once
// Every manifest parameter, its type, default (the paper's value or docs/model.md's [choice]),
// bounds and the stage it belongs to. One table: adding a parameter is one entry.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace regolith::studies {

using Value = std::variant<bool, std::int64_t, double, std::string>;
enum class ParamType { Boolean, Integer, Real, String };

// Stages, in order: a stage's result depends on its own parameters and those of earlier ones.
enum class Stage { Specimen = 0, Consolidation = 1, Run = 2 };

struct ParamSpec {
  std::string path;  // dotted, e.g. "material.damping_ratio"
  ParamType type;
  Value default_value;
  Stage stage;
  std::optional<double> min, max;  // inclusive bounds for numbers
  bool min_exclusive = false;
  std::vector<std::string> choices;  // for strings
  std::string doc;
  // Added after run ids were first issued: left out of run ids and stage keys while it holds
  // its default, which must reproduce the behaviour from before it existed. Results made
  // before it was added keep their ids. Every parameter added from now on sets it.
  bool omit_at_default = false;
  // Added later with a new behaviour as its default: left out of run ids and stage keys while
  // it holds this value, the behaviour from before it existed, so the results made before keep
  // their ids and runs at the new default get new ones.
  std::optional<Value> legacy_value = std::nullopt;
};

const std::vector<ParamSpec>& parameterTable();
const ParamSpec* findParameter(const std::string& path);

// Parameters of a user-defined environment `environments.<name>.<key>`.
const std::vector<ParamSpec>& environmentParameterTable();

std::string describe(const Value& v);  // as TOML would write it
// The table of manifests/README.md: every parameter, its type, default, stage and meaning.
std::string parameterTableMarkdown();
std::string typeName(ParamType t);

// Resolved parameters of one run: every parameter with a value, ordered by path.
using ParamSet = std::map<std::string, Value>;

// Whether a scenario settles a ground under gravity (the consolidation stage): all but the
// biaxial test, whose sample is the specimen itself.
bool scenarioSettlesUnderGravity(const std::string& scenario);

// What a run's id and stage keys are made of: the set without the omit_at_default parameters
// that hold their default, the parameters that hold their legacy_value, and for a scenario
// that does not settle under gravity the consolidation parameters added with a legacy_value.
ParamSet identityParameters(const ParamSet& p);

// A record written before a parameter was added lacks it: the set with each such parameter
// given the value that reproduces the behaviour of then (its legacy_value, or its default where
// it is omitted at its default). Parameters the record has are kept as they are.
ParamSet withParametersAddedSince(ParamSet p);

double getReal(const ParamSet& p, const std::string& path);
std::int64_t getInt(const ParamSet& p, const std::string& path);
const std::string& getString(const ParamSet& p, const std::string& path);
bool getBool(const ParamSet& p, const std::string& path);

}  // namespace regolith::studies
