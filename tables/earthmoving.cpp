#include "tables/earthmoving.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <boost/math/tools/minima.hpp>

namespace regolith::tables {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double cot(double x) { return std::cos(x) / std::sin(x); }

// The angle (radians) between the wall zone's major principal stress and the wall's normal in
// the lower-bound field: half of asin(sin delta / sin phi) + delta (the wall's stress point on
// the Mohr circle). delta in radians, already capped at phi.
double wallZoneAngle(double phi, double delta) {
  return 0.5 * (std::asin(std::min(1.0, std::sin(delta) / std::sin(phi))) + delta);
}

}  // namespace

EarthmovingForce earthmovingForceAt(const EarthmovingInputs& in, double failure_angle_deg) {
  EarthmovingForce f;
  f.failure_angle_deg = failure_angle_deg;
  const double a = in.rake_deg * kDeg, b = failure_angle_deg * kDeg, phi = in.friction_deg * kDeg;
  const double delta = in.blade_friction_deg * kDeg;
  const double bp = b + phi;
  const double denominator = std::cos(a + delta) + std::sin(a + delta) * cot(bp);
  if (!(b > 0) || !(bp < std::numbers::pi) || !(denominator > 0)) {
    f.total = f.horizontal = f.vertical = kNaN;
    f.weight_part = f.cohesion_part = f.adhesion_part = f.surcharge_part = kNaN;
    return f;
  }
  const double cot_a = std::abs(in.rake_deg - 90.0) < 1e-12 ? 0.0 : cot(a);
  const double n_gamma = (cot_a + cot(b)) / (2.0 * denominator);
  const double n_c = (1.0 + cot(b) * cot(bp)) / denominator;
  const double n_ca = (1.0 - cot_a * cot(bp)) / denominator;
  const double n_q = (cot_a + cot(b)) / denominator;
  const double d = in.depth;
  const double weight = in.unit_weight * d * d * n_gamma, cohesion = in.cohesion * d * n_c;
  const double adhesion = in.adhesion * d * n_ca, surcharge = in.surcharge * d * n_q;
  f.total = weight + cohesion + adhesion + surcharge;
  const double h = std::sin(a + delta), v = std::cos(a + delta);
  f.horizontal = f.total * h;
  f.vertical = f.total * v;
  f.weight_part = weight * h;
  f.cohesion_part = cohesion * h;
  f.adhesion_part = adhesion * h;
  f.surcharge_part = surcharge * h;
  return f;
}

EarthmovingForce earthmovingForce(const EarthmovingInputs& in) {
  const auto total = [&](double b) {
    const double p = earthmovingForceAt(in, b).total;
    return std::isfinite(p) ? p : std::numeric_limits<double>::max();
  };
  // A scan finds the basin (P runs to infinity at both ends of the admissible range), Brent's
  // method the minimum in it.
  double best = 0.1, best_p = total(best);
  for (double b = 0.1; b <= 89.9; b += 0.1)
    if (const double p = total(b); p < best_p) best = b, best_p = p;
  const auto [b, p] = boost::math::tools::brent_find_minima(total, std::max(0.05, best - 0.1),
                                                             std::min(89.95, best + 0.1), 40);
  (void)p;
  return earthmovingForceAt(in, b);
}

double coulombPassiveCoefficient(double friction_deg, double wall_friction_deg) {
  const double phi = friction_deg * kDeg, delta = wall_friction_deg * kDeg;
  const double root = std::sqrt(std::sin(phi + delta) * std::sin(phi) / std::cos(delta));
  return std::cos(phi) * std::cos(phi) / (std::cos(delta) * (1.0 - root) * (1.0 - root));
}

double lowerBoundPassiveCoefficient(double friction_deg, double wall_friction_deg, double wall_lean_deg) {
  if (!(friction_deg > 0) || !(std::abs(wall_lean_deg) < 90.0)) return kNaN;
  const double phi = friction_deg * kDeg, delta = std::min(std::abs(wall_friction_deg), friction_deg) * kDeg;
  const double sp = std::sin(phi), sd = std::sin(delta);
  // The wall's stress point on the Mohr circle lies 2 alpha = Delta + delta from the major
  // principal stress's, sin Delta = sin delta / sin phi; the fan turns the principal axes from
  // the Rankine zone's (horizontal) to the wall zone's, alpha below the wall's normal, which
  // itself leans lean_deg above the horizontal: theta = alpha - lean.
  const double theta = wallZoneAngle(phi, delta) - wall_lean_deg * kDeg;
  if (theta < -1e-12) return kNaN;  // a fan turning back: no such field
  return std::cos(delta) / (1.0 - sp) * (std::cos(delta) + std::sqrt(std::max(0.0, sp * sp - sd * sd))) *
         std::exp(2.0 * std::max(0.0, theta) * std::tan(phi));
}

EarthmovingForce lowerBoundCut(const EarthmovingInputs& in) {
  EarthmovingForce f;
  f.failure_angle_deg = kNaN;
  const double lean_deg = 90.0 - in.rake_deg;
  const double kn = lowerBoundPassiveCoefficient(in.friction_deg, in.blade_friction_deg, lean_deg);
  if (std::isnan(kn) || in.adhesion != 0.0) {
    f.total = f.horizontal = f.vertical = kNaN;
    f.weight_part = f.cohesion_part = f.adhesion_part = f.surcharge_part = kNaN;
    return f;
  }
  // Normal forces on the blade's face, d / cos(lean) long, the overburden at each point its depth.
  const double d = in.depth, phi = in.friction_deg * kDeg, lean = lean_deg * kDeg;
  const double length = d / std::cos(lean);
  const double weight = 0.5 * in.unit_weight * d * length * kn;
  const double cohesion = in.cohesion == 0.0 ? 0.0 : (kn - 1.0) * in.cohesion / std::tan(phi) * length;
  const double surcharge = kn * in.surcharge * length;
  // The thrust at delta to the normal, its friction pulling the blade up the face: horizontal
  // cos(lean - delta) / cos(delta) of the normal force, vertical (down) sin(lean - delta) / cos(delta),
  // as earthmovingForceAt's P sin(a + delta) and P cos(a + delta).
  const double delta = std::min(in.blade_friction_deg, in.friction_deg) * kDeg;
  const double h = std::cos(lean - delta) / std::cos(delta), v = std::sin(lean - delta) / std::cos(delta);
  f.weight_part = weight * h;
  f.cohesion_part = cohesion * h;
  f.surcharge_part = surcharge * h;
  f.horizontal = f.weight_part + f.cohesion_part + f.surcharge_part;
  f.vertical = (weight + cohesion + surcharge) * v;
  f.total = (weight + cohesion + surcharge) / std::cos(delta);
  return f;
}

double lowerBoundSurfaceReach(const EarthmovingInputs& in) {
  const double lean_deg = 90.0 - in.rake_deg;
  if (std::isnan(lowerBoundPassiveCoefficient(in.friction_deg, in.blade_friction_deg, lean_deg))) return kNaN;
  const double phi = in.friction_deg * kDeg, delta = std::min(std::abs(in.blade_friction_deg), in.friction_deg) * kDeg;
  const double alpha = wallZoneAngle(phi, delta);
  const double theta = std::max(0.0, alpha - lean_deg * kDeg), mu = std::numbers::pi / 4 - phi / 2;
  // Polar about the blade's top: the slip line leaves the tip (radius d / cos lean) straight
  // across the wall zone, meeting the fan's first ray at 90 deg - phi (sine rule in that
  // triangle), spirals out by e^(theta tan phi), and runs straight up through the Rankine zone at
  // mu = 45 deg - phi/2 to the surface, 2 r cos(mu) from the top (an isosceles triangle).
  const double tip_radius = in.depth / std::cos(lean_deg * kDeg);
  const double fan_in = tip_radius * std::sin(std::numbers::pi / 2 - mu + alpha) / std::cos(phi);
  return 2.0 * fan_in * std::exp(theta * std::tan(phi)) * std::cos(mu);
}

double lowerBoundResultantHeight(const EarthmovingForce& f, double depth) {
  return (f.weight_part * depth / 3.0 + (f.cohesion_part + f.surcharge_part) * depth / 2.0) / f.horizontal;
}

}  // namespace regolith::tables
