#include "studies/manifest.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "core/contact_law.hpp"
#include "core/counter_rng.hpp"
#include "core/world.hpp"
#include "studies/scenario_table.hpp"
#include "tables/bodies.hpp"

namespace regolith::studies {

namespace {

const std::set<std::string> kParameterTables = {"material", "walls", "specimen", "time", "consolidation", "cutting", "repose", "biaxial", "output"};

int lineOf(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string kindOf(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& key, const std::string& what) {
  throw ManifestError(fmt::format("{}:{}: {}: {}", file, line, key, what));
}

// Converts a TOML value to the parameter's type, checking type, bounds and choices.
Value convert(const std::string& file, const std::string& key, const toml::node& n, const ParamSpec& spec) {
  const int line = lineOf(n);
  Value v;
  switch (spec.type) {
    case ParamType::Boolean:
      if (!n.is_boolean()) fail(file, line, key, "expected a boolean, got " + kindOf(n));
      v = *n.value<bool>();
      break;
    case ParamType::Integer:
      if (!n.is_integer()) fail(file, line, key, "expected an integer, got " + kindOf(n));
      v = *n.value<std::int64_t>();
      break;
    case ParamType::Real:
      if (!n.is_number()) fail(file, line, key, "expected a number, got " + kindOf(n));
      v = *n.value<double>();
      if (!std::isfinite(std::get<double>(v))) fail(file, line, key, "must be finite");
      break;
    case ParamType::String:
      if (!n.is_string()) fail(file, line, key, "expected a string, got " + kindOf(n));
      v = *n.value<std::string>();
      break;
  }
  if (spec.type == ParamType::Real || spec.type == ParamType::Integer) {
    const double x = spec.type == ParamType::Real ? std::get<double>(v) : static_cast<double>(std::get<std::int64_t>(v));
    if (spec.min && (spec.min_exclusive ? !(x > *spec.min) : !(x >= *spec.min)))
      fail(file, line, key, fmt::format("{} is out of range: must be {} {}", x, spec.min_exclusive ? ">" : ">=", *spec.min));
    if (spec.max && !(x <= *spec.max))
      fail(file, line, key, fmt::format("{} is out of range: must be <= {}", x, *spec.max));
  }
  if (!spec.choices.empty()) {
    const auto& s = std::get<std::string>(v);
    if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
      fail(file, line, key, fmt::format("'{}' is not one of: {}", s, fmt::join(spec.choices, ", ")));
  }
  return v;
}

const toml::table& requireTable(const std::string& file, const toml::node& n, const std::string& key) {
  if (!n.is_table()) fail(file, lineOf(n), key, "expected a table, got " + kindOf(n));
  return *n.as_table();
}

Stage stageOf(const std::string& path) {
  if (const ParamSpec* s = findParameter(path)) return s->stage;
  if (path == "run.seed" || path == "run.rng_seed") return Stage::Specimen;
  if (path == "run.gravity" || path == "run.environment" || path.rfind("environment.", 0) == 0)
    return Stage::Consolidation;
  return Stage::Run;
}

// Checks that need several parameters together; `where` names the line of a key.
void checkConsistency(const Manifest& m, const ParamSet& p) {
  const auto where = [&](const std::string& key) {
    const auto it = m.lines.find(key);
    return it == m.lines.end() ? 0 : it->second;
  };
  const double d_min = getReal(p, "specimen.d_min"), d_max = getReal(p, "specimen.d_max");
  if (d_min > d_max)
    fail(m.file, where("specimen.d_min"), "specimen.d_min",
         fmt::format("d_min = {} exceeds d_max = {}", d_min, d_max));
  const double f = getReal(p, "time.step_fraction");
  if (f > 0.3 && !getBool(p, "time.force_step"))
    fail(m.file, where("time.step_fraction"), "time.step_fraction",
         fmt::format("{} exceeds the stability guard 0.3 (set time.force_step = true to run anyway)", f));
  if (d_max > 0.25 * std::min(getReal(p, "specimen.length"), getReal(p, "specimen.height")))
    fail(m.file, where("specimen.d_max"), "specimen.d_max", "disks must be far smaller than the bin");
  // One value means "the material's", so that every other negative cannot be a second id of it.
  if (const double xi = getReal(p, "repose.damping_ratio"); xi < 0 && xi != -1.0)
    fail(m.file, where("repose.damping_ratio"), "repose.damping_ratio",
         fmt::format("{} is neither -1 (the material's) nor a ratio in [0, 1]", xi));
  if (scenarioSettlesUnderGravity(m.scenario)) {
    // The ground cannot be at rest before its top has had time to fall its own height, which
    // takes at least sqrt(2 H / g) (longer while gravity ramps up); the consolidation stops at
    // relax + ramp + max_time. A bound from below: a ground refused here would surely not settle.
    const double g = tables::kOneG * getReal(p, "run.gravity"), height = getReal(p, "specimen.height");
    const double before = getReal(p, "consolidation.relax_time") + getReal(p, "consolidation.gravity_ramp_time");
    const double limit = getReal(p, "consolidation.max_time");
    const double fall = g > 0 ? std::sqrt(2.0 * height / g) : INFINITY;
    if (fall > before + limit) {
      const auto body = tables::bodyOfGravityFactor(getReal(p, "run.gravity"));
      fail(m.file, where("gravity"), "sweep.gravity",
           fmt::format("at g = {:.4g} m/s^2{} the {} m ground cannot settle in time: its top needs sqrt(2 H / g) "
                       "= {:.3g} s to fall its height, and the consolidation stops {} s after gravity is fully on "
                       "(consolidation.max_time); set consolidation.max_time above {:.3g} s (the settling costs "
                       "that much simulated time per ground)",
                       g, body ? " (" + *body + ")" : "", height, fall, limit, fall - before));
    }
  }
  if (const auto& check = scenarioKind(m.scenario).check)
    check(p, [&](const std::string& key, const std::string& message) {
      fail(m.file, where(key), key, message);
    });
}

}  // namespace

Manifest loadManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ManifestError(fmt::format("{}: cannot open the manifest", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parseManifest(ss.str(), path);
}

Manifest parseManifest(const std::string& text, const std::string& file) {
  toml::table doc;
  try {
    doc = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw ManifestError(fmt::format("{}:{}:{}: TOML syntax: {}", file, e.source().begin.line,
                                    e.source().begin.column, e.description()));
  }
  Manifest m;
  m.file = file;
  for (const auto& spec : parameterTable()) m.base[spec.path] = spec.default_value;

  // schema
  const toml::node* schema = doc.get("schema");
  if (!schema) fail(file, 1, "schema", fmt::format("missing; this program reads schema = {}", kManifestSchema));
  if (!schema->is_integer() || *schema->value<std::int64_t>() != kManifestSchema)
    fail(file, lineOf(*schema), "schema", fmt::format("this program reads schema = {}", kManifestSchema));

  for (auto&& [k, node] : doc) {
    const std::string key(k.str());
    if (key == "schema" || key == "study" || key == "sweep" || key == "environments") continue;
    if (!kParameterTables.count(key))
      fail(file, lineOf(node), key,
           "unknown key (top-level keys: schema, study, sweep, environments, material, walls, specimen, "
           "time, consolidation, cutting, repose, biaxial, output)");
    for (auto&& [pk, pnode] : requireTable(file, node, key)) {
      const std::string path = key + "." + std::string(pk.str());
      const ParamSpec* spec = findParameter(path);
      if (!spec) fail(file, lineOf(pnode), path, "unknown parameter (see manifests/README.md)");
      m.base[path] = convert(file, path, pnode, *spec);
      m.lines[path] = lineOf(pnode);
    }
  }

  // [study]
  const toml::node* study = doc.get("study");
  if (!study) fail(file, 1, "study", "missing table [study] (name, scenario, root_seed)");
  for (auto&& [k, node] : requireTable(file, *study, "study")) {
    const std::string key = "study." + std::string(k.str());
    if (key == "study.name" || key == "study.scenario") {
      if (!node.is_string()) fail(file, lineOf(node), key, "expected a string");
      (key == "study.name" ? m.name : m.scenario) = *node.value<std::string>();
    } else if (key == "study.root_seed") {
      if (!node.is_integer() || *node.value<std::int64_t>() < 0)
        fail(file, lineOf(node), key, "expected a non-negative integer");
      m.root_seed = *node.value<std::int64_t>();
    } else {
      fail(file, lineOf(node), key, "unknown key (study: name, scenario, root_seed)");
    }
    m.lines[key] = lineOf(node);
  }
  if (m.name.empty()) fail(file, lineOf(*study), "study.name", "missing");
  if (m.name.find_first_of("/\\ \t") != std::string::npos || m.name == "." || m.name == "..")
    fail(file, m.lines["study.name"], "study.name", "must be a plain folder name");
  if (!findScenario(m.scenario))
    fail(file, m.scenario.empty() ? lineOf(*study) : m.lines["study.scenario"], "study.scenario",
         fmt::format("'{}' is not one of: {}", m.scenario, scenarioNames()));

  // [environments.NAME]: built-ins may be redefined, new ones added.
  for (const auto& name : core::builtinEnvironmentNames()) {
    const core::Environment e = core::builtinEnvironment(name);
    m.environments[name] = {{"vdw", e.vdw}, {"hamaker", e.hamaker}, {"layer_thickness", e.layer_thickness}};
  }
  if (const toml::node* envs = doc.get("environments")) {
    for (auto&& [k, node] : requireTable(file, *envs, "environments")) {
      const std::string name(k.str());
      ParamSet& env = m.environments[name];
      if (env.empty())
        for (const auto& spec : environmentParameterTable()) env[spec.path] = spec.default_value;
      for (auto&& [pk, pnode] : requireTable(file, node, "environments." + name)) {
        const std::string key = "environments." + name + "." + std::string(pk.str());
        const ParamSpec* spec = nullptr;
        for (const auto& s : environmentParameterTable())
          if (s.path == pk.str()) spec = &s;
        if (!spec) fail(file, lineOf(pnode), key, "unknown key (vdw, hamaker, layer_thickness)");
        env[spec->path] = convert(file, key, pnode, *spec);
      }
    }
  }

  // [sweep]: every list is an axis; gravity, environment and seed default to one value.
  std::map<std::string, SweepAxis> axes;
  std::vector<std::string> order;
  if (const toml::node* sweep = doc.get("sweep")) {
    for (auto&& [k, node] : requireTable(file, *sweep, "sweep")) {
      const std::string path(k.str());
      const std::string key = "sweep." + path;
      if (!node.is_array() || node.as_array()->empty())
        fail(file, lineOf(node), key, "expected a non-empty list of values");
      SweepAxis axis{path, {}};
      for (const toml::node& item : *node.as_array()) {
        if (path == "gravity") {
          static const ParamSpec g{"gravity", ParamType::Real, 1.0, Stage::Consolidation, 0.0, 100.0, true, {}, ""};
          if (item.is_string()) {  // a body's name: its surface gravity's factor
            const tables::Body* body = tables::findBody(*item.value<std::string>());
            if (!body)
              fail(file, lineOf(item), key,
                   fmt::format("'{}' is not a known body ({}); give a factor of 9.8 m/s^2 instead",
                               *item.value<std::string>(), tables::knownBodyNames()));
            axis.values.emplace_back(tables::gravityFactor(*body));
          } else {
            axis.values.push_back(convert(file, key, item, g));
          }
        } else if (path == "environment") {
          if (!item.is_string()) fail(file, lineOf(item), key, "expected environment names");
          const std::string name = *item.value<std::string>();
          if (!m.environments.count(name))
            fail(file, lineOf(item), key,
                 fmt::format("environment '{}' is neither built in nor defined in [environments.{}]", name, name));
          axis.values.emplace_back(name);
        } else if (path == "seed") {
          if (!item.is_integer() || *item.value<std::int64_t>() < 1)
            fail(file, lineOf(item), key, "expected replicate indices 1, 2, ...");
          axis.values.emplace_back(*item.value<std::int64_t>());
        } else {
          const ParamSpec* spec = findParameter(path);
          if (!spec) fail(file, lineOf(node), key, "unknown parameter to sweep (see manifests/README.md)");
          if (m.lines.count(path))
            fail(file, lineOf(node), key, fmt::format("also set at line {}; set it in one place", m.lines[path]));
          axis.values.push_back(convert(file, key, item, *spec));
        }
      }
      std::set<std::string> seen;
      for (const auto& v : axis.values)
        if (!seen.insert(describe(v)).second) fail(file, lineOf(node), key, fmt::format("{} listed twice", describe(v)));
      m.lines[path] = lineOf(node);
      order.push_back(path);
      axes[path] = std::move(axis);
    }
  }
  for (const auto& [path, def] : {std::pair<std::string, Value>{"gravity", 1.0}, {"environment", std::string("terrestrial")},
                                  {"seed", std::int64_t{1}}})
    if (!axes.count(path)) axes[path] = {path, {def}};
  for (const auto& path : {"gravity", "environment", "seed"}) m.sweep.push_back(axes[path]);
  for (const auto& path : order)
    if (path != "gravity" && path != "environment" && path != "seed") m.sweep.push_back(axes[path]);

  expand(m);  // nothing runs until every combination is valid
  return m;
}

std::uint64_t replicateSeed(std::int64_t root_seed, std::int64_t replicate) {
  // Independent streams per replicate, whatever the run order.
  return core::splitmix64(core::splitmix64(static_cast<std::uint64_t>(root_seed)) ^ static_cast<std::uint64_t>(replicate));
}

std::pair<std::string, Value> parseParameterAssignment(const std::string& assignment, const std::string& where) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ManifestError(fmt::format("{}: '{}': expected key=value", where, assignment));
  const std::string key = assignment.substr(0, eq);
  const ParamSpec* spec = findParameter(key);
  if (!spec) throw ManifestError(fmt::format("{}: {}: no such parameter (`regolith parameters` lists them)", where, key));
  toml::table t;
  try {
    t = toml::parse("value = " + assignment.substr(eq + 1));
  } catch (const toml::parse_error& e) {
    throw ManifestError(fmt::format("{}: {}: '{}' is not a TOML value", where, key, assignment.substr(eq + 1)));
  }
  return {key, convert(where, key, *t.get("value"), *spec)};
}

nlohmann::json toJson(const ParamSet& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : p) std::visit([&](const auto& x) { j[k] = x; }, v);
  return j;
}

ParamSet fromJson(const nlohmann::json& j) {
  ParamSet p;
  for (const auto& [k, v] : j.items()) {
    if (v.is_boolean()) p[k] = v.get<bool>();
    else if (v.is_number_integer()) p[k] = v.get<std::int64_t>();
    else if (v.is_number()) p[k] = v.get<double>();
    else if (v.is_string()) p[k] = v.get<std::string>();
    else throw std::runtime_error(fmt::format("parameter {}: {} is not a parameter value", k, v.dump()));
  }
  return p;
}

std::string canonicalJson(const ParamSet& p) { return toJson(p).dump(); }

bool sameIdentity(const nlohmann::json& stored, const ParamSet& p) {
  try {
    return identityParameters(fromJson(stored)) == identityParameters(p);
  } catch (const std::runtime_error&) {
    return false;  // a value no parameter can hold: some other run's record, not this one
  }
}

std::string shortHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:012x}", h >> 16);
}

ParamSet stageParameters(const ParamSet& params, Stage stage) {
  ParamSet sub;
  for (const auto& [k, v] : params)
    if (static_cast<int>(stageOf(k)) <= static_cast<int>(stage)) sub[k] = v;
  return sub;
}

std::string stageKey(const ParamSet& params, Stage stage) {
  return shortHash(canonicalJson(identityParameters(stageParameters(params, stage))));
}

std::vector<RunSpec> expand(const Manifest& m) {
  std::vector<RunSpec> runs;
  std::vector<std::size_t> idx(m.sweep.size(), 0);
  for (;;) {
    RunSpec r;
    r.params = m.base;
    r.params["study.scenario"] = m.scenario;
    for (std::size_t a = 0; a < m.sweep.size(); ++a) {
      const auto& axis = m.sweep[a];
      const Value& v = axis.values[idx[a]];
      r.swept.emplace_back(axis.path, v);
      const bool special = axis.path == "gravity" || axis.path == "environment" || axis.path == "seed";
      r.params[special ? "run." + axis.path : axis.path] = v;
    }
    r.params["run.rng_seed"] = static_cast<std::int64_t>(
        replicateSeed(m.root_seed, getInt(r.params, "run.seed")) & 0x7fffffffffffffffull);
    for (const auto& [k, v] : m.environments.at(getString(r.params, "run.environment")))
      r.params["environment." + k] = v;
    checkConsistency(m, r.params);
    r.id = shortHash(canonicalJson(identityParameters(r.params)));
    runs.push_back(std::move(r));
    std::size_t a = m.sweep.size();
    while (a > 0) {
      --a;
      if (++idx[a] < m.sweep[a].values.size()) break;
      idx[a] = 0;
      if (a == 0) return runs;
    }
    if (m.sweep.empty()) return runs;
  }
}

JobWork estimateJobWork(const ParamSet& p, const std::string& scenario) {
  // Disks in the bin times steps, to each scenario's time bound (the consolidation to its time
  // limit, an upper bound; the slump to its expected duration; the biaxial sample is not
  // consolidated under gravity).
  const double dmin = getReal(p, "specimen.d_min"), dmax = getReal(p, "specimen.d_max");
  const double mean_area = std::numbers::pi / 4.0 * (dmin * dmin + dmin * dmax + dmax * dmax) / 3.0;
  const double solid = getReal(p, "specimen.length") * getReal(p, "specimen.height") /
                       (1.0 + getReal(p, "specimen.void_ratio"));
  const double n = solid / mean_area;
  const double m_min = getReal(p, "material.density") * std::numbers::pi * dmin * dmin / 4.0 *
                       getReal(p, "material.thickness");
  const double kn = getReal(p, "material.kn") * (getString(p, "material.stiffness_is") == "per_ball" ? 0.5 : 1.0);
  const double dt = getReal(p, "time.step_fraction") * std::sqrt(m_min / kn);
  const double consolidation = getReal(p, "consolidation.max_time");
  JobWork w;
  w.specimen = 0.5 * n * static_cast<double>(getInt(p, "specimen.layers")) * getReal(p, "specimen.max_layer_time") / dt;
  const ScenarioKind& kind = scenarioKind(scenario);
  if (kind.starts_from_ground) w.consolidation = n * consolidation / dt;
  w.run = kind.run_time(p) * n / dt;
  return w;
}

double cuttingDuration(const ParamSet& p) {
  // Uniform acceleration over t_a covers v t_a / 2, then constant speed.
  const double v = getReal(p, "cutting.speed"), ta = getReal(p, "cutting.acceleration_time");
  const double travel = getReal(p, "cutting.travel");
  if (travel <= 0.5 * v * ta) return std::sqrt(2.0 * travel * ta / v);
  return ta + (travel - 0.5 * v * ta) / v;
}

}  // namespace regolith::studies
