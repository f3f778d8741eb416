#include "studies/parameters.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "studies/scenario_table.hpp"

namespace regolith::studies {

namespace {
using S = Stage;
using T = ParamType;
constexpr double kInf = 1e300;
}  // namespace

const std::vector<ParamSpec>& parameterTable() {
  // Defaults: Table 1 of Jiang et al. 2017 and the [choice]s of docs/model.md / docs/procedures.md.
  static const std::vector<ParamSpec> table = {
      // material (docs/model.md §1-2); the specimen is generated with its own low friction
      {"material.density", T::Real, 2600.0, S::Specimen, 1.0, 1e5, false, {}, "solid density, kg/m^3"},
      {"material.thickness", T::Real, 1.0, S::Specimen, 0.0, kInf, true, {}, "disk thickness t, m"},
      {"material.kn", T::Real, 7.5e7, S::Specimen, 0.0, kInf, true, {}, "normal contact stiffness, N/m"},
      {"material.ks", T::Real, 5.0e7, S::Specimen, 0.0, kInf, true, {}, "tangential contact stiffness, N/m"},
      {"material.stiffness_is", T::String, std::string("contact"), S::Specimen, {}, {}, false,
       {"contact", "per_ball"}, "Table 1's k read as a contact value, or per ball (halved)"},
      {"material.friction", T::Real, 1.0, S::Consolidation, 0.0, 100.0, false, {}, "disk-disk friction mu"},
      {"material.rolling_beta", T::Real, 1.3, S::Consolidation, 0.0, 10.0, false, {}, "contact width B = beta * rbar"},
      {"material.damping_ratio", T::Real, 0.4, S::Specimen, 0.0, 1.0, false, {}, "normal dashpot ratio xi_n"},
      {"material.shear_damping_ratio", T::Real, 0.4, S::Specimen, 0.0, 1.0, false, {}, "shear dashpot ratio xi_s"},
      {"material.rolling_kappa", T::Real, 0.5, S::Consolidation, 0.0, 2.0, true, {}, "d(theta_r) = kappa (w_i - w_j) dt"},
      {"material.rolling_damping", T::Real, 0.0, S::Consolidation, 0.0, 1.0, false, {}, "rolling dashpot ratio"},
      {"material.common_radius", T::String, std::string("harmonic"), S::Specimen, {}, {}, false,
       {"harmonic", "mean"}, "common radius of a contact"},
      {"material.damping_clamp", T::Boolean, true, S::Specimen, {}, {}, false, {}, "F_n >= -F_v"},
      {"material.lever_arm", T::String, std::string("radius"), S::Specimen, {}, {}, false,
       {"radius", "contact_point", "lammps_granular"},
       "where the tangential velocity and torques are taken: each disk's rim r, or the contact point r - u_n/2, or "
       "as LAMMPS GRANULAR: the velocity on the rims, pair torques at the contact point, wall torques on the rim",
       true},
      {"material.limit_normal", T::String, std::string("elastic"), S::Specimen, {}, {}, false,
       {"elastic", "total"},
       "the normal force the sliding and rolling limits scale with: the spring's kn u_n, or spring and dashpot "
       "after the clamp (LAMMPS's reading)",
       true},
      {"material.sliding_cap", T::String, std::string("spring"), S::Specimen, {}, {}, false,
       {"spring", "spring_and_dashpot"},
       "what the Coulomb limit caps: the tangential spring (no shear dashpot while sliding), or spring and dashpot "
       "together (LAMMPS's reading)",
       true},
      // walls (docs/model.md §3)
      {"walls.floor_friction", T::Real, 1.0, S::Consolidation, 0.0, 100.0, false, {}, "bin floor mu"},
      {"walls.side_friction", T::Real, 0.0, S::Consolidation, 0.0, 100.0, false, {}, "bin sides mu"},
      {"walls.blade_friction", T::Real, 0.5, S::Run, 0.0, 100.0, false, {}, "blade mu (steel-regolith)"},
      // specimen (docs/procedures.md §1)
      {"specimen.length", T::Real, 0.5, S::Specimen, 0.0, kInf, true, {}, "bin length L, m"},
      {"specimen.height", T::Real, 0.15, S::Specimen, 0.0, kInf, true, {}, "ground height H, m"},
      {"specimen.void_ratio", T::Real, 0.22, S::Specimen, 0.18, 2.0, false, {}, "planar void ratio e"},
      {"specimen.d_min", T::Real, 1.5e-3, S::Specimen, 0.0, kInf, true, {}, "smallest diameter, m"},
      {"specimen.d_max", T::Real, 2.0e-3, S::Specimen, 0.0, kInf, true, {}, "largest diameter, m"},
      {"specimen.layers", T::Integer, std::int64_t{10}, S::Specimen, 1.0, 1000.0, false, {}, "UCM layers N"},
      {"specimen.undercompaction", T::Real, 0.15, S::Specimen, 0.0, 1.0, false, {}, "U_1 of the bottom layer"},
      {"specimen.undercompaction_exponent", T::Real, 1.0, S::Specimen, 0.0, 10.0, true, {}, "p in U_k = U_1((N-k)/(N-1))^p"},
      {"specimen.compaction_friction", T::Real, 0.15, S::Specimen, 0.0, 10.0, false, {},
       "mu during compaction (the most uniform layers at e = 0.22 of 0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.4: README)"},
      {"specimen.compaction_speed", T::Real, 0.05, S::Specimen, 0.0, 100.0, true, {}, "top plate speed, m/s"},
      {"specimen.max_compaction_stress", T::Real, 10000.0, S::Specimen, 0.0, kInf, true, {},
       "the plate pauses above this stress (Pa): a layer that jams is compacted by creep, not crushed"},
      {"specimen.equilibrium_ratio", T::Real, 1e-2, S::Specimen, 0.0, 1.0, true, {},
       "a layer is done when the plate is at its height, kinetic energy is low and (if the layer pushes on the plate) mean unbalanced / mean contact force is below this"},
      {"specimen.kinetic_fraction", T::Real, 1e-3, S::Specimen, 0.0, 1.0, true, {},
       "... and kinetic energy is below this fraction of (1/2) M v_plate^2"},
      {"specimen.max_layer_time", T::Real, 1.0, S::Specimen, 0.0, kInf, true, {}, "give up on a layer after, s"},
      // time (docs/model.md §4)
      {"time.step_fraction", T::Real, 0.15, S::Specimen, 0.0, 5.0, true, {}, "dt = f sqrt(m_min/kn)"},
      {"time.force_step", T::Boolean, false, S::Specimen, {}, {}, false, {}, "allow f > 0.3"},
      // consolidation (docs/procedures.md §2)
      {"consolidation.unbalanced_ratio", T::Real, 1e-3, S::Consolidation, 0.0, 1.0, true, {},
       "equilibrium: mean unbalanced / mean contact force below this"},
      {"consolidation.kinetic_ratio", T::Real, 1e-6, S::Consolidation, 0.0, 1.0, true, {},
       "... and kinetic energy below this times total weight times mean diameter"},
      {"consolidation.min_time", T::Real, 0.02, S::Consolidation, 0.0, kInf, false, {}, "cycle at least, s"},
      {"consolidation.max_time", T::Real, 3.0, S::Consolidation, 0.0, kInf, true, {}, "give up after, s"},
      {"consolidation.average_time", T::Real, 0.01, S::Consolidation, 0.0, kInf, false, {},
       "the stress profile is averaged over this much further cycling, s (0: one snapshot)"},
      {"consolidation.relax_time", T::Real, 0.0, S::Consolidation, 0.0, kInf, false, {},
       "cycle the specimen this long without gravity first, with the run's model and no top plate, s",
       false, Value{0.0}},
      {"consolidation.gravity_ramp_time", T::Real, 1.0, S::Consolidation, 0.0, kInf, false, {},
       "gravity rises linearly from 0 to g over this time, s (0: at once, as before; at once the ground overshoots "
       "its weight and locks in horizontal stress: README)",
       false, Value{0.0}},
      {"consolidation.strip_height", T::Real, 0.01, S::Consolidation, 0.0, kInf, true, {}, "stress strips, m"},
      {"consolidation.wall_margin", T::Real, 0.05, S::Consolidation, 0.0, kInf, false, {}, "strips stay this far from the sides, m"},
      // cutting (docs/procedures.md §3)
      {"cutting.depth", T::Real, 0.07, S::Run, 0.0, kInf, true, {}, "depth of the blade tip below the surface, m"},
      {"cutting.attack_angle", T::Real, 0.0, S::Run, -60.0, 60.0, false, {},
       "blade inclination from vertical, degrees; positive: the tip leads and the top leans back (rake 90 - angle); "
       "an inclined blade is set in place, the disks behind and under it taken out"},
      {"cutting.speed", T::Real, 0.01, S::Run, 0.0, kInf, true, {}, "blade speed v after the acceleration, m/s"},
      {"cutting.acceleration_time", T::Real, 0.5, S::Run, 0.0, kInf, false, {},
       "the blade accelerates uniformly to v in this time (a = v / t: 2v per s by default), s"},
      {"cutting.travel", T::Real, 0.10, S::Run, 0.0, kInf, true, {}, "blade travel at which the test ends, m"},
      {"cutting.blade_above_surface", T::Real, 0.12, S::Run, 0.0, kInf, true, {},
       "blade length above the initial surface (catches the heap), m"},
      {"cutting.output_interval", T::Real, 1e-4, S::Run, 0.0, kInf, true, {}, "series row every this much travel, m"},
      {"cutting.smoothing_window", T::Real, 2e-3, S::Run, 0.0, kInf, false, {},
       "centred moving average over this much travel, m"},
      {"cutting.peak_drop", T::Real, 0.1, S::Run, 0.0, 1.0, true, {},
       "the initial peak is the first maximum of smoothed F_x followed by a drop of this fraction"},
      {"cutting.energy_at", T::Real, 0.0825, S::Run, 0.0, kInf, true, {}, "report W at this travel, m (<= travel)"},
      {"cutting.mean_force_from", T::Real, 0.005, S::Run, 0.0, kInf, false, {},
       "mean_force_N_per_m is the mean F_x over the travel from here, m (past the acceleration's 2.5 mm)", true},
      {"cutting.mean_force_to", T::Real, 0.025, S::Run, 0.0, kInf, true, {},
       "... to here or the end of the travel, m: a level no single stick-slip event swings, beside the initial peak", true},
      {"cutting.snapshot_interval", T::Real, 0.01, S::Run, 0.0, kInf, false, {},
       "field snapshots every this much travel (and at energy_at), m; 0: only at the start and end"},
      {"cutting.map_cell", T::Real, 5.0, S::Run, 0.0, kInf, true, {}, "gridded map cell, in mean diameters"},
      {"cutting.affected_speed_ratio", T::Real, 0.2, S::Run, 0.0, kInf, true, {},
       "affected zone: disks faster than this times v"},
      {"walls.blade_rolling", T::Boolean, false, S::Run, {}, {}, false, {}, "rolling resistance at blade contacts"},
      {"walls.blade_vdw", T::Boolean, false, S::Run, {}, {}, false, {}, "vdW attraction at blade contacts (lunar runs)"},
      // angle of repose (docs/procedures.md §4): the box is the specimen (length x height)
      {"repose.runout", T::Real, 3.0, S::Run, 0.0, kInf, true, {}, "run-out floor beyond the gate, in box heights"},
      {"repose.floor_rolling", T::Boolean, true, S::Run, {}, {}, false, {},
       "rolling resistance at the floor and run-out contacts (without it a lone disk rolls on)"},
      {"repose.lift_speed", T::Real, 0.0, S::Run, 0.0, kInf, false, {},
       "0: the gate (right wall) is removed at once; > 0: it is lifted at this speed, m/s"},
      {"repose.lift_froude", T::Real, 0.0, S::Run, 0.0, kInf, false, {},
       "> 0: the gate's speed as a Froude number v / sqrt(g H), H the box height, the same at every g (overrides lift_speed)",
       true},
      {"repose.damping_ratio", T::Real, -1.0, S::Run, -1.0, 1.0, false, {},
       "-1: the slump keeps the material's; >= 0: the slump's alone (the dashpots of repose.damping_scope), on the "
       "specimen made with the material's",
       true},
      {"repose.damping_scope", T::String, std::string("normal_only"), S::Run, {}, {}, false,
       {"normal_only", "normal_and_shear"},
       "the dashpots repose.damping_ratio sets for the slump: xi_n alone, or xi_n and xi_s (Table 1's one viscous "
       "damping ratio for both)",
       true},
      {"repose.kinetic_ratio", T::Real, 1e-6, S::Run, 0.0, 1.0, true, {},
       "settled: kinetic energy below this times total weight times mean diameter"},
      {"repose.min_time", T::Real, 0.3, S::Run, 0.0, kInf, false, {}, "slump at least, s"},
      {"repose.max_time", T::Real, 10.0, S::Run, 0.0, kInf, true, {}, "give up after, s"},
      {"repose.discard", T::Real, 0.15, S::Run, 0.0, 0.45, false, {}, "fraction of the slope dropped at each end"},
      // biaxial compression (docs/procedures.md §4): the sample is the specimen (length = width)
      {"biaxial.confining_kPa", T::Real, 10.0, S::Run, 0.0, kInf, true, {}, "confining stress sigma_3, kPa"},
      {"biaxial.strain_rate", T::Real, 0.05, S::Run, 0.0, kInf, true, {},
       "axial strain rate, 1/s (inertial number I = rate d sqrt(rho / sigma_3) is reported)"},
      {"biaxial.max_strain", T::Real, 0.15, S::Run, 0.0, 0.5, true, {}, "compress to this axial strain"},
      {"biaxial.servo_gain", T::Real, 0.1, S::Run, 0.0, 1.0, true, {},
       "alpha of the wall servo v = alpha A (sigma - sigma_3) / (kn N_c dt) (the dashpots make > 0.13 chatter)"},
      {"biaxial.servo_integral_time", T::Real, 1e-3, S::Run, 0.0, kInf, true, {},
       "integral time of the servo, s (removes the lag behind a dilating sample)"},
      {"biaxial.servo_speed_cap", T::Real, 0.05, S::Run, 0.0, kInf, true, {},
       "the servo's fastest wall, m/s (0.01 could not follow a collapsing sample)"},
      {"biaxial.isotropic_max_time", T::Real, 1.0, S::Run, 0.0, kInf, true, {}, "isotropic confinement at most, s"},
      {"biaxial.platen_friction", T::Real, 0.0, S::Run, 0.0, 100.0, false, {}, "platen mu (lateral walls: 0)"},
      {"biaxial.output_interval", T::Real, 1e-3, S::Run, 0.0, kInf, true, {}, "a series row every this much axial strain"},
      {"biaxial.smoothing", T::Real, 5e-3, S::Run, 0.0, kInf, false, {}, "moving average of the deviator over this strain"},
      // output
      {"output.checkpoint_interval", T::Real, 600.0, S::Run, 1.0, kInf, false, {}, "seconds of wall time between checkpoints"},
  };
  return table;
}

const std::vector<ParamSpec>& environmentParameterTable() {
  static const std::vector<ParamSpec> table = {
      {"vdw", T::Boolean, true, S::Consolidation, {}, {}, false, {}, "van der Waals branch on"},
      {"hamaker", T::Real, 4.3e-20, S::Consolidation, 0.0, kInf, true, {}, "Hamaker constant A, J"},
      {"layer_thickness", T::Real, 1.5e-8, S::Consolidation, 0.0, kInf, true, {}, "adsorbed layer D, m"},
  };
  return table;
}

bool scenarioSettlesUnderGravity(const std::string& scenario) {
  const ScenarioKind* k = findScenario(scenario);
  return k == nullptr || k->settles_under_gravity;
}

ParamSet identityParameters(const ParamSet& p) {
  const auto scenario = p.find("study.scenario");
  const bool settles = scenario == p.end() || !std::holds_alternative<std::string>(scenario->second) ||
                       scenarioSettlesUnderGravity(std::get<std::string>(scenario->second));
  ParamSet kept;
  for (const auto& [path, v] : p) {
    const ParamSpec* s = findParameter(path);
    const bool before_it_existed =
        s && ((s->omit_at_default && v == s->default_value) || (s->legacy_value && v == *s->legacy_value));
    // A consolidation parameter added later means nothing to a run that never settles a ground.
    const bool unread = s && s->legacy_value && s->stage == Stage::Consolidation && !settles;
    if (!before_it_existed && !unread) kept.emplace(path, v);
  }
  return kept;
}

ParamSet withParametersAddedSince(ParamSet p) {
  for (const auto& spec : parameterTable()) {
    if (spec.legacy_value) p.try_emplace(spec.path, *spec.legacy_value);
    else if (spec.omit_at_default) p.try_emplace(spec.path, spec.default_value);
  }
  return p;
}

const ParamSpec* findParameter(const std::string& path) {
  for (const auto& p : parameterTable())
    if (p.path == path) return &p;
  return nullptr;
}

std::string typeName(ParamType t) {
  switch (t) {
    case T::Boolean: return "boolean";
    case T::Integer: return "integer";
    case T::Real: return "number";
    case T::String: return "string";
  }
  return "?";
}

std::string parameterTableMarkdown() {
  const auto stage = [](Stage st) {
    return st == Stage::Specimen ? "specimen" : st == Stage::Consolidation ? "consolidation" : "run";
  };
  const auto kind = [](ParamType t) {
    return t == T::Real ? "real" : t == T::Integer ? "integer" : t == T::Boolean ? "boolean" : "string";
  };
  const auto row = [&](const std::string& key, const ParamSpec& p) {
    std::string doc = p.doc;
    if (!p.choices.empty()) {
      doc += " (";
      for (std::size_t i = 0; i < p.choices.size(); ++i) doc += (i ? ", " : "") + p.choices[i];
      doc += ")";
    }
    if (p.omit_at_default) doc += " [added later: not in the run id at its default]";
    if (p.legacy_value) doc += fmt::format(" [added later: not in the run id at {}, the behaviour before it]", describe(*p.legacy_value));
    std::string def = describe(p.default_value);
    if (p.type == T::Real && def.find_first_of(".e") == std::string::npos) def += ".0";
    return fmt::format("| `{}` | {} | `{}` | {} | {} |\n", key, kind(p.type), def, stage(p.stage), doc);
  };
  std::string out = "| key | type | default | stage | meaning |\n|---|---|---|---|---|\n";
  for (const auto& p : parameterTable()) out += row(p.path, p);
  for (const auto& p : environmentParameterTable()) out += row("environments.NAME." + p.path, p);
  return out;
}

std::string describe(const Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<X, std::string>) return fmt::format("\"{}\"", x);
        else if constexpr (std::is_same_v<X, double>) return fmt::format("{}", x);
        else return fmt::format("{}", x);
      },
      v);
}

namespace {
template <class X>
const X& get(const ParamSet& p, const std::string& path) {
  const auto it = p.find(path);
  if (it == p.end()) throw std::out_of_range(fmt::format("parameter {} is not set", path));
  if (const X* x = std::get_if<X>(&it->second)) return *x;
  throw std::logic_error(fmt::format("parameter {} has another type", path));
}
}  // namespace

double getReal(const ParamSet& p, const std::string& path) {
  const auto it = p.find(path);
  if (it != p.end())
    if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
  return get<double>(p, path);
}
std::int64_t getInt(const ParamSet& p, const std::string& path) { return get<std::int64_t>(p, path); }
const std::string& getString(const ParamSet& p, const std::string& path) { return get<std::string>(p, path); }
bool getBool(const ParamSet& p, const std::string& path) { return get<bool>(p, path); }

}  // namespace regolith::studies
