#pragma once
// Every manifest parameter, its type, default (the paper's value or MODEL.md's [choice]),
// bounds and the stage it belongs to. One table: adding a parameter is one entry.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace regolith {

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

double getReal(const ParamSet& p, const std::string& path);
std::int64_t getInt(const ParamSet& p, const std::string& path);
const std::string& getString(const ParamSet& p, const std::string& path);
bool getBool(const ParamSet& p, const std::string& path);

}  // namespace regolith
