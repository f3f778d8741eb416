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

CommonRadius commonRadiusByName(std::string_view n) {
  if (n == "harmonic") return CommonRadius::Harmonic;
  if (n == "mean") return CommonRadius::Mean;
  throw std::invalid_argument(fmt::format("unknown common_radius '{}' (harmonic | mean)", n));
}

StiffnessReading stiffnessReadingByName(std::string_view n) {
  if (n == "contact") return StiffnessReading::Contact;
  if (n == "per_ball") return StiffnessReading::PerBall;
  throw std::invalid_argument(fmt::format("unknown stiffness_is '{}' (contact | per_ball)", n));
}

LeverArm leverArmByName(std::string_view n) {
  if (n == "radius") return LeverArm::Radius;
  if (n == "contact_point") return LeverArm::ContactPoint;
  throw std::invalid_argument(fmt::format("unknown lever_arm '{}' (radius | contact_point)", n));
}

LimitNormal limitNormalByName(std::string_view n) {
  if (n == "elastic") return LimitNormal::Elastic;
  if (n == "total") return LimitNormal::Total;
  throw std::invalid_argument(fmt::format("unknown limit_normal '{}' (elastic | total)", n));
}

SlidingCap slidingCapByName(std::string_view n) {
  if (n == "spring") return SlidingCap::Spring;
  if (n == "spring_and_dashpot") return SlidingCap::SpringAndDashpot;
  throw std::invalid_argument(fmt::format("unknown sliding_cap '{}' (spring | spring_and_dashpot)", n));
}

std::string_view name(CommonRadius c) { return c == CommonRadius::Harmonic ? "harmonic" : "mean"; }
std::string_view name(StiffnessReading s) {
  return s == StiffnessReading::Contact ? "contact" : "per_ball";
}
std::string_view name(LeverArm a) { return a == LeverArm::Radius ? "radius" : "contact_point"; }
std::string_view name(LimitNormal l) { return l == LimitNormal::Elastic ? "elastic" : "total"; }
std::string_view name(SlidingCap c) { return c == SlidingCap::Spring ? "spring" : "spring_and_dashpot"; }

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
  law.limit_on_total_normal = m.limit_normal == LimitNormal::Total;
  law.cap_spring_and_dashpot = m.sliding_cap == SlidingCap::SpringAndDashpot;
  return law;
}

ContactLaw wallLaw(const Material& m, const Environment& env, const WallSurface& surface) {
  ContactLaw law = diskLaw(m, env);
  law.mu = surface.friction;
  law.rolling = surface.rolling;
  if (!surface.vdw) law.vdw_pressure = 0.0;
  return law;
}

}  // namespace regolith::core
