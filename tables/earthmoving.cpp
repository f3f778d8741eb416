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

// A stress discontinuity that turns the principal axes by `turn` (radians, > 0) between two
// zones at failure: the traction on it has obliquity rho, sin rho = sin phi cos(turn), and is
// the far point of one zone's Mohr circle and the near point of the other's, so the mean
// stresses stand in the ratio (cos rho - S) / (cos rho + S), S = sin phi sin(turn) (low over
// high). To first order e^(-2 turn tan phi), the fan's.
struct Discontinuity {
  double rho;          // obliquity of the traction on it
  double mean_ratio;   // mean stress beyond it over before it, < 1
};
Discontinuity discontinuity(double phi, double turn) {
  const double sin_rho = std::sin(phi) * std::cos(turn), s = std::sin(phi) * std::sin(turn);
  const double cos_rho = std::sqrt(1.0 - sin_rho * sin_rho);
  return {std::asin(sin_rho), (cos_rho - s) / (cos_rho + s)};
}

// Where that discontinuity runs from the corner where the face meets the surface: this angle
// (radians) below the surface, between the Rankine zone (above it) and the wall zone; the
// Rankine zone's traction on it is its near point, 2 psi = rho + 90 deg + turn from the
// horizontal major principal stress.
double discontinuityDip(const Discontinuity& d, double turn) {
  return std::numbers::pi / 4 - 0.5 * (d.rho + turn);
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
  const double wall_zone = std::cos(delta) / (1.0 - sp) * (std::cos(delta) + std::sqrt(std::max(0.0, sp * sp - sd * sd)));
  if (theta >= 0.0) return wall_zone * std::exp(2.0 * theta * std::tan(phi));
  // Leaning back further, the axes turn the other way, which no fan can do: a discontinuity
  // from the corner turns them, the mean stress falling across it. It must dip into the soil
  // above the face, which meets the surface at 90 deg - lean.
  const Discontinuity d = discontinuity(phi, -theta);
  if (!(discontinuityDip(d, -theta) < std::numbers::pi / 2 - wall_lean_deg * kDeg)) return kNaN;
  return wall_zone * d.mean_ratio;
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
  const double alpha = wallZoneAngle(phi, delta), lean = lean_deg * kDeg;
  const double mu = std::numbers::pi / 4 - phi / 2;
  if (alpha < lean) {
    // Past the fan: from the tip (d tan lean, -d), the corner at the origin, the slip line runs
    // at mu above the wall zone's major principal axis (lean - alpha above the horizontal) to
    // the discontinuity, then at mu above the horizontal through the Rankine zone to the surface.
    const double turn = lean - alpha, dip = discontinuityDip(discontinuity(phi, turn), turn);
    const double w = turn + mu, tx = in.depth * std::tan(lean), ty = -in.depth;
    // tip + s (cos w, sin w) = r (cos dip, -sin dip)
    const double s = (tx * std::sin(dip) + ty * std::cos(dip)) / -(std::cos(w) * std::sin(dip) + std::sin(w) * std::cos(dip));
    const double px = tx + s * std::cos(w), py = ty + s * std::sin(w);
    return px - py / std::tan(mu);
  }
  const double theta = alpha - lean;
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
