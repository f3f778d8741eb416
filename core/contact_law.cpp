#include "core/contact_law.hpp"

#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace regolith::core {

namespace {

// One table of built-in environments: adding one is one entry.
const std::vector<Environment>& environmentTable() {
  static const std::vector<Environment> table = {
      {"terrestrial", false, 4.3e-20, 1.5e-8},
      {"lunar", true, 4.3e-20, 1.5e-8},
  };
  return table;
}

double vdwPressure(const Material& m, const Environment& env) {
  if (!env.vdw) return 0.0;
  const double d = env.layer_thickness;
  return env.hamaker * m.thickness / (6.0 * std::numbers::pi * d * d * d);
}

double stiffnessFactor(const Material& m) {
  // "per_ball": Table 1's value is each ball's stiffness; two in series give half.
  return m.stiffness_is == StiffnessReading::PerBall ? 0.5 : 1.0;
}

}  // namespace

Environment builtinEnvironment(std::string_view name) {
  for (const auto& e : environmentTable())
    if (e.name == name) return e;
  throw std::invalid_argument(fmt::format("unknown environment '{}' (built in: terrestrial, lunar)", name));
}

std::vector<std::string> builtinEnvironmentNames() {
  std::vector<std::string> names;
  for (const auto& e : environmentTable()) names.push_back(e.name);
  return names;
}

namespace {

// Each reading's names, one table a kind: the lookups both ways and the error's list of
// choices come from it.
template <class E>
struct Named {
  E value;
  std::string_view name;
};
constexpr Named<CommonRadius> kCommonRadii[] = {{CommonRadius::Harmonic, "harmonic"}, {CommonRadius::Mean, "mean"}};
constexpr Named<StiffnessReading> kStiffnessReadings[] = {{StiffnessReading::Contact, "contact"},
                                                          {StiffnessReading::PerBall, "per_ball"}};
constexpr Named<LeverArm> kLeverArms[] = {{LeverArm::Radius, "radius"},
                                          {LeverArm::ContactPoint, "contact_point"},
                                          {LeverArm::LammpsGranular, "lammps_granular"}};
constexpr Named<LimitNormal> kLimitNormals[] = {{LimitNormal::Elastic, "elastic"}, {LimitNormal::Total, "total"}};
constexpr Named<SlidingCap> kSlidingCaps[] = {{SlidingCap::Spring, "spring"},
                                              {SlidingCap::SpringAndDashpot, "spring_and_dashpot"}};

template <class E, std::size_t N>
E byName(const Named<E> (&table)[N], std::string_view key, std::string_view n) {
  std::string choices;
  for (const auto& e : table) {
    if (e.name == n) return e.value;
    choices += choices.empty() ? std::string(e.name) : fmt::format(" | {}", e.name);
  }
  throw std::invalid_argument(fmt::format("unknown {} '{}' ({})", key, n, choices));
}

template <class E, std::size_t N>
std::string_view nameIn(const Named<E> (&table)[N], E value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return "?";
}

}  // namespace

CommonRadius commonRadiusByName(std::string_view n) { return byName(kCommonRadii, "common_radius", n); }
StiffnessReading stiffnessReadingByName(std::string_view n) { return byName(kStiffnessReadings, "stiffness_is", n); }
LeverArm leverArmByName(std::string_view n) { return byName(kLeverArms, "lever_arm", n); }
LimitNormal limitNormalByName(std::string_view n) { return byName(kLimitNormals, "limit_normal", n); }
SlidingCap slidingCapByName(std::string_view n) { return byName(kSlidingCaps, "sliding_cap", n); }

std::string_view name(CommonRadius c) { return nameIn(kCommonRadii, c); }
std::string_view name(StiffnessReading s) { return nameIn(kStiffnessReadings, s); }
std::string_view name(LeverArm a) { return nameIn(kLeverArms, a); }
std::string_view name(LimitNormal l) { return nameIn(kLimitNormals, l); }
std::string_view name(SlidingCap c) { return nameIn(kSlidingCaps, c); }

ContactLaw diskLaw(const Material& m, const Environment& env) {
  ContactLaw law;
  const double f = stiffnessFactor(m);
  law.kn = m.kn * f;
  law.ks = m.ks * f;
  law.mu = m.friction;
  law.beta = m.rolling_beta;
  law.kappa = m.rolling_kappa;
  law.cn_coef = 2.0 * m.damping_ratio * std::sqrt(law.kn);
  law.cs_coef = 2.0 * m.shear_damping_ratio * std::sqrt(law.ks);
  law.xi_r = m.rolling_damping;
  law.vdw_pressure = vdwPressure(m, env);
  law.rolling = true;
  law.clamp = m.damping_clamp;
  law.common_radius = m.common_radius;
  law.lever_shift = m.lever_arm == LeverArm::ContactPoint ? 0.5 : 0.0;
  law.torque_lever_shift = m.lever_arm == LeverArm::Radius ? 0.0 : 0.5;
  law.limit_on_total_normal = m.limit_normal == LimitNormal::Total;
  law.cap_spring_and_dashpot = m.sliding_cap == SlidingCap::SpringAndDashpot;
  return law;
}

ContactLaw wallLaw(const Material& m, const Environment& env, const WallSurface& surface) {
  ContactLaw law = diskLaw(m, env);
  law.mu = surface.friction;
  law.rolling = surface.rolling;
  if (!surface.vdw) law.vdw_pressure = 0.0;
  // LAMMPS's fix wall/gran takes a wall contact's torque on the rim.
  if (m.lever_arm == LeverArm::LammpsGranular) law.torque_lever_shift = 0.0;
  return law;
}

}  // namespace regolith::core
