// The earthmoving equation against its textbook limits (Rankine, Coulomb) and against the
// wedge's equilibrium solved as a linear system.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <tuple>
#include <unistd.h>

#include <Eigen/Dense>

#include "tables/analytic_cut.hpp"
#include "tables/earthmoving.hpp"

using namespace regolith::tables;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
double rankineKp(double phi_deg) { return std::pow(std::tan((45.0 + phi_deg / 2.0) * kDeg), 2); }
}  // namespace

TEST(Earthmoving, ASmoothVerticalBladeMeetsRankinesPassiveWedge) {
  for (const double phi : {25.0, 38.8, 42.6}) {
    EarthmovingInputs in{.unit_weight = 20.9e3, .depth = 0.07, .friction_deg = phi};
    const EarthmovingForce f = earthmovingForce(in);
    EXPECT_NEAR(f.horizontal, 0.5 * 20.9e3 * 0.07 * 0.07 * rankineKp(phi), 1e-6 * f.horizontal) << phi;
    EXPECT_NEAR(f.failure_angle_deg, 45.0 - phi / 2.0, 1e-3) << phi;
    EXPECT_NEAR(f.vertical, 0.0, 1e-9 * f.horizontal);
    // With cohesion: + 2 c d sqrt(Kp), at the same failure plane.
    in.cohesion = 200.0;
    const EarthmovingForce fc = earthmovingForce(in);
    EXPECT_NEAR(fc.cohesion_part, 2.0 * 200.0 * 0.07 * std::sqrt(rankineKp(phi)), 1e-6 * fc.cohesion_part);
    EXPECT_NEAR(fc.horizontal, f.horizontal + fc.cohesion_part, 1e-6 * fc.horizontal);
  }
  // docs/procedures.md §5's band: 223 N/m terrestrial at 1 g, 1393 N/m lunar at 5 g.
  EXPECT_NEAR(earthmovingForce({.unit_weight = 20.9e3, .depth = 0.07, .friction_deg = 38.8}).horizontal, 223, 1);
  EXPECT_NEAR(earthmovingForce({.unit_weight = 5 * 20.9e3, .depth = 0.07, .friction_deg = 42.6, .cohesion = 200})
                  .horizontal,
              1393, 1);
}

TEST(Earthmoving, ARoughVerticalBladeMeetsCoulombsPassiveThrust) {
  for (const double phi : {30.0, 38.8}) {
    for (const double delta : {10.0, phi / 2.0, 26.6}) {
      const EarthmovingForce f = earthmovingForce(
          {.unit_weight = 20.9e3, .depth = 0.07, .blade_friction_deg = delta, .friction_deg = phi});
      const double coulomb = 0.5 * 20.9e3 * 0.07 * 0.07 * coulombPassiveCoefficient(phi, delta);
      EXPECT_NEAR(f.total, coulomb, 1e-6 * coulomb) << phi << " " << delta;
      EXPECT_NEAR(f.horizontal, coulomb * std::cos(delta * kDeg), 1e-6 * coulomb);
    }
  }
  EXPECT_NEAR(coulombPassiveCoefficient(38.8, 0.0), rankineKp(38.8), 1e-12);
}

TEST(LowerBoundPassive, ASmoothWallIsRankineWithBellsCohesion) {
  for (const double phi : {25.0, 38.8, 41.8, 43.7}) {
    EXPECT_NEAR(lowerBoundPassiveCoefficient(phi, 0.0), rankineKp(phi), 1e-12 * rankineKp(phi)) << phi;
    // Corresponding states at delta = 0 are Bell's 2 c d sqrt(Kp); both parts match the planar wedge.
    const EarthmovingInputs in{.unit_weight = 20.9e3, .depth = 0.07, .friction_deg = phi, .cohesion = 234.0};
    const EarthmovingForce lb = lowerBoundCut(in), wedge = earthmovingForce(in);
    EXPECT_NEAR(lb.cohesion_part, 2.0 * 234.0 * 0.07 * std::sqrt(rankineKp(phi)), 1e-9 * lb.cohesion_part);
    EXPECT_NEAR(lb.weight_part, wedge.weight_part, 1e-6 * wedge.weight_part);
    EXPECT_NEAR(lb.horizontal, wedge.horizontal, 1e-6 * wedge.horizontal);
    EXPECT_NEAR(lb.vertical, 0.0, 1e-12);
  }
  // phi -> 0: the undrained passive pressure sigma_v + 2 c, a force 2 c d.
  const EarthmovingForce tresca =
      lowerBoundCut({.unit_weight = 0.0, .depth = 0.07, .friction_deg = 1e-4, .cohesion = 234.0});
  EXPECT_NEAR(tresca.cohesion_part, 2.0 * 234.0 * 0.07, 1e-5 * 2.0 * 234.0 * 0.07);
}

TEST(LowerBoundPassive, AFullyRoughWallHasTheClosedFormAndARougherOneShearsInTheSoil) {
  // delta = phi: 2 theta = 90 deg + phi and the root vanishes, Kp = (1 + sin phi) e^((pi/2 + phi) tan phi);
  // at 30 deg 1.5 e^(2 pi / (3 sqrt 3)) = 5.0262 (by hand).
  EXPECT_NEAR(lowerBoundPassiveCoefficient(30.0, 30.0), 5.026202276, 1e-8);
  for (const double phi : {20.0, 41.8}) {
    const double p = phi * kDeg;
    EXPECT_NEAR(lowerBoundPassiveCoefficient(phi, phi),
                (1.0 + std::sin(p)) * std::exp((std::numbers::pi / 2.0 + p) * std::tan(p)), 1e-10);
    EXPECT_EQ(lowerBoundPassiveCoefficient(phi, phi + 10.0), lowerBoundPassiveCoefficient(phi, phi));
  }
  EXPECT_TRUE(std::isnan(lowerBoundPassiveCoefficient(0.0, 0.0)));
  // A smooth blade leaning back (rake 75 deg): the wall zone's principal axis, along its normal,
  // lies 15 deg above the Rankine zone's; no fan turns that way, a discontinuity does: Rankine's
  // 3 times (cos rho - S) / (cos rho + S), sin rho = sin 30 cos 15, S = sin 30 sin 15 (by hand).
  EXPECT_NEAR(lowerBoundPassiveCoefficient(30.0, 0.0, 15.0), 2.227445, 1e-6);
  EXPECT_TRUE(std::isnan(lowerBoundCut({.unit_weight = 1, .depth = 1, .rake_deg = 0, .friction_deg = 30})
                             .horizontal));
  EXPECT_TRUE(std::isnan(
      lowerBoundCut({.unit_weight = 1, .depth = 1, .adhesion = 10, .friction_deg = 30}).horizontal));
}

TEST(LowerBoundPassive, ItRisesWithWallFrictionAndStaysBelowThePlanarWedge) {
  for (const double phi : {30.0, 38.8, 41.8, 43.7}) {
    double previous = lowerBoundPassiveCoefficient(phi, 0.0);
    for (double delta = 2.0; delta <= phi; delta += 2.0) {
      const double kp = lowerBoundPassiveCoefficient(phi, delta);
      EXPECT_GT(kp, previous) << phi << " " << delta;
      // The wedge (an upper bound) with the same wall: its horizontal coefficient Kp cos(delta).
      EXPECT_LT(kp, coulombPassiveCoefficient(phi, delta) * std::cos(delta * kDeg)) << phi << " " << delta;
      previous = kp;
    }
  }
  // The paper's blade (mu 0.5) in the calibrated terrestrial soil: the wedge says 1.8 x as much.
  const double delta = std::atan(0.5) / kDeg;
  const EarthmovingInputs in{.unit_weight = 20.9e3, .depth = 0.07, .blade_friction_deg = delta, .friction_deg = 41.8};
  const double ratio = earthmovingForce(in).horizontal / lowerBoundCut(in).horizontal;
  EXPECT_GT(ratio, 1.75);
  EXPECT_LT(ratio, 1.85);
  EXPECT_NEAR(lowerBoundCut(in).vertical, -lowerBoundCut(in).horizontal * 0.5, 1e-9);
}

TEST(LowerBoundPassive, ASmoothWallLyingFaceDownIsPrandtlsBearingCapacity) {
  // Lean -90 deg: the "wall" is a smooth footing pressing on the surface beside a surcharge q;
  // the fan turns 90 deg, Prandtl's N_q = e^(pi tan phi) tan^2(45 + phi/2), and the cohesion by
  // corresponding states is N_c = (N_q - 1) cot phi (at 30 deg: 18.40 and 30.14, the textbooks').
  for (const double phi : {20.0, 30.0, 41.8}) {
    const double p = phi * kDeg;
    const double nq = std::exp(std::numbers::pi * std::tan(p)) * rankineKp(phi);
    EXPECT_NEAR(lowerBoundPassiveCoefficient(phi, 0.0, -90.0 + 1e-9), nq, 1e-6 * nq) << phi;
  }
  EXPECT_NEAR(lowerBoundPassiveCoefficient(30.0, 0.0, -90.0 + 1e-9), 18.401, 1e-3);
  EXPECT_NEAR((lowerBoundPassiveCoefficient(30.0, 0.0, -90.0 + 1e-9) - 1.0) / std::tan(30.0 * kDeg), 30.140, 1e-3);
  EXPECT_TRUE(std::isnan(lowerBoundPassiveCoefficient(30.0, 0.0, -90.0)));
}

TEST(LowerBoundPassive, ALeaningBladeIsTheVerticalOneTurnedAndStaysBelowThePlanarWedge) {
  const double delta = std::atan(0.5) / kDeg, phi = 41.8;
  const EarthmovingInputs vertical{.unit_weight = 20.9e3, .depth = 0.07, .blade_friction_deg = delta,
                                   .friction_deg = phi, .cohesion = 200.0, .surcharge = 50.0};
  // The fan turns by lean less than for a vertical wall: Kp(lean) = Kp(0) e^(-2 lean tan phi).
  for (const double lean : {-20.0, 10.0, 30.0})
    EXPECT_NEAR(lowerBoundPassiveCoefficient(phi, delta, lean),
                lowerBoundPassiveCoefficient(phi, delta) * std::exp(-2.0 * lean * kDeg * std::tan(phi * kDeg)), 1e-12);
  double previous = std::numeric_limits<double>::infinity();
  for (const double lean : {-20.0, -10.0, 0.0, 10.0, 15.0, 20.0, 30.0}) {
    EarthmovingInputs in = vertical;
    in.rake_deg = 90.0 - lean;
    // The wedge with the adhesion c tan(delta) / tan(phi) that corresponding states lend the
    // stress field's blade: the same blade, so the field's force (a lower bound) is below it.
    EarthmovingInputs with_adhesion = in;
    with_adhesion.adhesion = in.cohesion * std::tan(delta * kDeg) / std::tan(phi * kDeg);
    const EarthmovingForce lb = lowerBoundCut(in), wedge = earthmovingForce(with_adhesion);
    // The face's normal force over its length d / cos(lean), turned by lean - delta.
    const double kn = lowerBoundPassiveCoefficient(phi, delta, lean), length = 0.07 / std::cos(lean * kDeg);
    const double normal = kn * (0.5 * 20.9e3 * 0.07 + 50.0) * length + (kn - 1.0) * 200.0 / std::tan(phi * kDeg) * length;
    EXPECT_NEAR(lb.horizontal, normal * std::cos((lean - delta) * kDeg) / std::cos(delta * kDeg), 1e-9 * normal);
    EXPECT_NEAR(lb.vertical, normal * std::sin((lean - delta) * kDeg) / std::cos(delta * kDeg), 1e-9 * normal);
    EXPECT_NEAR(lb.weight_part + lb.cohesion_part + lb.surcharge_part, lb.horizontal, 1e-9 * lb.horizontal);
    EXPECT_LT(lb.horizontal, wedge.horizontal) << lean;
    EXPECT_LT(lb.horizontal, previous) << "leaning back eases the cut: " << lean;
    previous = lb.horizontal;
  }
  // At a lean of (asin(sin delta / sin phi) + delta) / 2 = 34.3 deg the fan vanishes: the Rankine
  // field meets the blade at delta, its failure planes are straight, and the wedge (upper bound)
  // and the field (lower bound) are one exact solution.
  const double alpha = 0.5 * (std::asin(std::sin(delta * kDeg) / std::sin(phi * kDeg)) / kDeg + delta);
  EarthmovingInputs exact = vertical;
  exact.rake_deg = 90.0 - alpha;
  EarthmovingInputs exact_wedge = exact;
  exact_wedge.adhesion = exact.cohesion * std::tan(delta * kDeg) / std::tan(phi * kDeg);
  EXPECT_NEAR(lowerBoundCut(exact).horizontal, earthmovingForce(exact_wedge).horizontal,
              1e-6 * lowerBoundCut(exact).horizontal);
  EXPECT_NEAR(earthmovingForce(exact_wedge).failure_angle_deg, 45.0 - phi / 2.0, 1e-3);
  // Past it a discontinuity takes the fan's place: the coefficient goes on falling, continuous
  // through that lean, and stays below the wedge.
  const double eps = 1e-7;
  EXPECT_NEAR(lowerBoundPassiveCoefficient(phi, delta, alpha + eps), lowerBoundPassiveCoefficient(phi, delta, alpha - eps),
              1e-6);
  double kp_before = lowerBoundPassiveCoefficient(phi, delta, alpha);
  for (const double lean : {35.0, 40.0, 45.0, 50.0, 60.0}) {
    EarthmovingInputs in = vertical;
    in.rake_deg = 90.0 - lean;
    EarthmovingInputs with_adhesion = in;
    with_adhesion.adhesion = in.cohesion * std::tan(delta * kDeg) / std::tan(phi * kDeg);
    const double kp = lowerBoundPassiveCoefficient(phi, delta, lean);
    EXPECT_LT(kp, kp_before) << lean;
    EXPECT_LT(lowerBoundCut(in).horizontal, earthmovingForce(with_adhesion).horizontal) << lean;
    kp_before = kp;
  }
}

namespace {
// The stress (compression positive) of a zone at failure, mean p, major principal axis at beta
// (radians from the horizontal).
Eigen::Matrix2d zoneStress(double p, double beta, double phi) {
  const double r = p * std::sin(phi), c = std::cos(2 * beta), s = std::sin(2 * beta);
  return (Eigen::Matrix2d() << p + r * c, r * s, r * s, p - r * c).finished();
}
}  // namespace

// A blade leaning back past the fan: the field the coefficient implies is built here from the
// Mohr-Coulomb zones alone, and checked for what makes it statically admissible.
TEST(LowerBoundPassive, PastTheFanADiscontinuityJoinsTwoZonesAtFailure) {
  for (const auto& [phi_deg, delta_deg, lean_deg] :
       {std::tuple{41.8, std::atan(0.5) / kDeg, 45.0}, {30.0, 20.0, 40.0}, {43.7, 26.6, 60.0}, {35.0, 0.0, 20.0}}) {
    const double phi = phi_deg * kDeg, delta = delta_deg * kDeg, lean = lean_deg * kDeg;
    const double kp = lowerBoundPassiveCoefficient(phi_deg, delta_deg, lean_deg);
    ASSERT_TRUE(std::isfinite(kp));
    // Under a level surface loaded by 1: Rankine's passive zone, sigma_v = 1, the major axis horizontal.
    const Eigen::Matrix2d rankine = zoneStress(1.0 / (1.0 - std::sin(phi)), 0.0, phi);
    EXPECT_NEAR(rankine(1, 1), 1.0, 1e-12);
    // Along the face (normal n at lean above the horizontal): the traction kp n plus the
    // friction, kp tan(delta), down the face on the soil rising along it; a zone at failure
    // carries it with its major axis alpha below n.
    const Eigen::Vector2d n(std::cos(lean), std::sin(lean)), down(std::sin(lean), -std::cos(lean));
    const double alpha = 0.5 * (std::asin(std::sin(delta) / std::sin(phi)) + delta);
    const double p_wall = kp / (std::cos(delta) * (std::cos(delta) + std::sqrt(std::pow(std::sin(phi), 2) -
                                                                                 std::pow(std::sin(delta), 2))));
    const Eigen::Matrix2d wall = zoneStress(p_wall, lean - alpha, phi);
    const Eigen::Vector2d t_face = wall * n;
    EXPECT_NEAR(t_face.dot(n), kp, 1e-9 * kp) << lean_deg;
    EXPECT_NEAR(t_face.dot(down), kp * std::tan(delta), 1e-9 * kp) << lean_deg;
    // The two zones must meet on a line from the blade's top that dips into the soil, between
    // the surface (dip 0) and the face (dip 90 deg - lean), the traction on it the same from
    // both sides: a root of the shear components' gap where the normal ones agree too (their
    // gap only touches zero there: two Mohr circles through one point of the envelope's ray).
    const auto normal_gap = [&](double dip) {
      const Eigen::Vector2d m(std::sin(dip), std::cos(dip));
      return m.dot((rankine - wall) * m);
    };
    const auto shear_gap = [&](double dip) {
      const Eigen::Vector2d m(std::sin(dip), std::cos(dip)), t(std::cos(dip), -std::sin(dip));
      return t.dot((rankine - wall) * m);
    };
    int joins = 0;
    const int steps = 20000;
    const double face_dip = std::numbers::pi / 2 - lean;
    for (int k = 0; k < steps; ++k) {
      double lo = face_dip * k / steps, hi = face_dip * (k + 1) / steps;
      if (shear_gap(lo) * shear_gap(hi) > 0) continue;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (shear_gap(lo) * shear_gap(mid) <= 0 ? hi : lo) = mid;
      }
      if (std::abs(normal_gap(lo)) < 1e-9 * kp) ++joins;
    }
    EXPECT_EQ(joins, 1) << phi_deg << " " << delta_deg << " " << lean_deg;
    // The mean stress falls across it (the fan's e^(2 theta tan phi) < 1, to first order).
    EXPECT_LT(p_wall, 1.0 / (1.0 - std::sin(phi)));
  }
}

TEST(LowerBoundPassive, TheResultantActsAtAThirdOfTheDepthForWeightAndAtHalfForCohesion) {
  const double d = 0.07;
  const EarthmovingForce weight = lowerBoundCut({.unit_weight = 20.9e3, .depth = d, .friction_deg = 41.8});
  EXPECT_NEAR(lowerBoundResultantHeight(weight, d), d / 3.0, 1e-15);
  const EarthmovingForce cohesion = lowerBoundCut({.depth = d, .friction_deg = 43.7, .cohesion = 234.0});
  EXPECT_NEAR(lowerBoundResultantHeight(cohesion, d), d / 2.0, 1e-15);
  // Both: the parts' heights weighted by the parts (hand sum, 1:1 gives 5 d / 12).
  EarthmovingForce half{};
  half.weight_part = half.cohesion_part = 100.0;
  half.horizontal = 200.0;
  EXPECT_NEAR(lowerBoundResultantHeight(half, d), 5.0 * d / 12.0, 1e-15);
}

TEST(Earthmoving, WithoutCohesionTheForceIsProportionalToGravity) {
  EarthmovingInputs in{.unit_weight = 20.9e3 / 6, .depth = 0.07, .rake_deg = 75, .blade_friction_deg = 26.6,
                       .friction_deg = 41.8};
  const EarthmovingForce low = earthmovingForce(in);
  in.unit_weight *= 30;  // 1/6 g -> 5 g
  const EarthmovingForce high = earthmovingForce(in);
  EXPECT_NEAR(high.horizontal / low.horizontal, 30.0, 1e-6);
  EXPECT_NEAR(high.failure_angle_deg, low.failure_angle_deg, 1e-3);
  // With cohesion the force is no longer proportional: the cohesive part is the same.
  in.cohesion = 230;
  const EarthmovingForce hc = earthmovingForce(in);
  in.unit_weight /= 30;
  const EarthmovingForce lc = earthmovingForce(in);
  EXPECT_GT(lc.horizontal / low.horizontal, hc.horizontal / high.horizontal);
}

// The wedge's two equilibrium equations solved for the blade force P and the soil reaction R
// at a given failure plane, from the forces' directions alone, against the N factors.
TEST(Earthmoving, TheNFactorsAreTheWedgesEquilibrium) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const EarthmovingInputs in{.unit_weight = 1e3 + 1e5 * u(rng), .depth = 0.02 + 0.2 * u(rng),
                               .rake_deg = 45 + 45 * u(rng), .blade_friction_deg = 30 * u(rng),
                               .adhesion = 500 * u(rng), .friction_deg = 20 + 25 * u(rng),
                               .cohesion = 2000 * u(rng), .surcharge = 3000 * u(rng)};
    const double beta = 10 + 50 * u(rng);
    const double a = in.rake_deg * kDeg, b = beta * kDeg, phi = in.friction_deg * kDeg,
                 delta = in.blade_friction_deg * kDeg, d = in.depth;
    const double top = d * (1 / std::tan(a) + 1 / std::tan(b));  // the wedge's surface length
    const Eigen::Vector2d weight(0, -(0.5 * in.unit_weight * d * top + in.surcharge * top));
    const Eigen::Vector2d cohesion = -in.cohesion * d / std::sin(b) * Eigen::Vector2d(std::cos(b), std::sin(b));
    const Eigen::Vector2d adhesion = in.adhesion * d / std::sin(a) * Eigen::Vector2d(std::cos(a), -std::sin(a));
    Eigen::Matrix2d m;
    m.col(0) << std::sin(a + delta), std::cos(a + delta);  // P's direction on the wedge
    m.col(1) << -std::sin(b + phi), std::cos(b + phi);    // R's
    const Eigen::Vector2d pr = m.colPivHouseholderQr().solve(-(weight + cohesion + adhesion));
    const EarthmovingForce f = earthmovingForceAt(in, beta);
    if (pr(1) < 0) continue;  // the plane would have to pull: no wedge
    EXPECT_NEAR(f.total, pr(0), 1e-9 * std::abs(pr(0))) << k;
  }
}

TEST(Earthmoving, AnImpossibleWedgeIsNotANumber) {
  const EarthmovingInputs in{.unit_weight = 1e4, .depth = 0.1, .friction_deg = 40};
  EXPECT_TRUE(std::isnan(earthmovingForceAt(in, 150).total));  // b + phi beyond 180 deg
  EXPECT_TRUE(std::isnan(earthmovingForceAt(in, 0).total));
}

TEST(CalibratedEnvelope, ANegativeInterceptIsReadThroughTheOriginAndABadNumberIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith-envelope-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "mohr_coulomb.csv").string();
  std::ofstream(path) << "environment,friction_angle_deg,cohesion_kPa,r2,n,friction_angle_c0_deg\n"
                         "lunar,43.7,0.23,0.99,12,43.8\nterrestrial,42.2,-1.08,0.99,12,41.8\n";
  const auto e = envelopesFrom(path);
  EXPECT_EQ(e.at("lunar").phi_deg, 43.7);
  EXPECT_EQ(e.at("lunar").c_kPa, 0.23);
  EXPECT_EQ(e.at("terrestrial").phi_deg, 41.8);  // the fit through the origin
  EXPECT_EQ(e.at("terrestrial").c_kPa, 0.0);
  std::ofstream(path) << "environment,friction_angle_deg,cohesion_kPa,r2,n,friction_angle_c0_deg\n"
                         "lunar,43.7,0.23,0.99,12,43.8\nterrestrial,42.2,x,0.99,12,41.8\n";
  try {
    envelopesFrom(path);
    FAIL() << "a bad number was read";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("mohr_coulomb.csv:3: cohesion_kPa"), std::string::npos) << err.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(HeapSurcharge, AUniformHeapIsRankinesSurchargeAndOneBeyondTheWedgeIsNone) {
  // Smooth vertical blade, c = 0: Rankine's passive wedge with a surcharge, P = gamma d^2 Kp / 2
  // + q d Kp, its plane at 45 - phi/2 whatever q. A heap of uniform rise h over the whole wedge
  // gives q = gamma h; the same heap only beyond the wedge's far end, or a trough, gives none.
  const Envelope env{40.0, 0.0};
  const double rho = 2600, g = 1.0, e = 0.25, d = 0.05, h = 0.02, tip = 0.1;
  const double gamma = rho * 9.8 * g / (1 + e), kp = rankineKp(40.0);
  std::vector<double> x, rise, far, trough;
  for (int i = 0; i <= 1000; ++i) {
    x.push_back(1e-3 * i);
    rise.push_back(x.back() >= tip ? h : 0.0);
    far.push_back(x.back() > tip + 0.2 ? h : 0.0);
    trough.push_back(x.back() >= tip ? -h : 0.0);
  }
  const HeapCut c = predictedCutWithHeap(env, rho, g, e, d, 0.0, 0.0, tip, x, rise);
  EXPECT_NEAR(c.q, gamma * h, 1e-9 * gamma * h);
  EXPECT_NEAR(c.force.failure_angle_deg, 45.0 - 20.0, 1e-3);
  EXPECT_NEAR(c.from_x, tip, 1e-15);
  EXPECT_NEAR(c.to_x, tip + d / std::tan(25.0 * kDeg), 1e-6);
  EXPECT_NEAR(c.force.horizontal, 0.5 * gamma * d * d * kp + gamma * h * d * kp, 1e-6 * c.force.horizontal);
  EXPECT_NEAR(c.force.surcharge_part, gamma * h * d * kp, 1e-6 * c.force.surcharge_part);
  EXPECT_LE(c.iterations, 3);
  const double plain = predictedCut(env, rho, g, e, d, 0.0, 0.0).horizontal;
  EXPECT_EQ(predictedCutWithHeap(env, rho, g, e, d, 0.0, 0.0, tip, x, far).q, 0.0);
  EXPECT_EQ(predictedCutWithHeap(env, rho, g, e, d, 0.0, 0.0, tip, x, far).force.horizontal, plain);
  EXPECT_EQ(predictedCutWithHeap(env, rho, g, e, d, 0.0, 0.0, tip, x, trough).q, 0.0);
}

TEST(HeapSurcharge, TheWedgesSpanAndItsSurchargeAreSolvedTogether) {
  // A heap that stops half-way along the wedge's top: its q is gamma h times the share of the
  // span it covers, and the span is the one the equation's plane gives with that q (rough,
  // cohesive blade with its tip leading: the plane moves with q, so the fixed point is not the first guess).
  const Envelope env{35.0, 0.5};
  const double rho = 2600, g = 0.5, e = 0.22, d = 0.07, h = 0.03, tip = 0.05, attack = 20.0, mu = 0.5;
  const double gamma = rho * 9.8 * g / (1 + e);
  std::vector<double> x, rise;
  const double edge = tip - d * std::tan(attack * kDeg) + 0.04;
  for (int i = 0; i <= 5000; ++i) {
    x.push_back(1e-4 * i);
    rise.push_back(x.back() <= edge ? h : 0.0);
  }
  const HeapCut c = predictedCutWithHeap(env, rho, g, e, d, attack, mu, tip, x, rise);
  EXPECT_NEAR(c.from_x, tip - d * std::tan(attack * kDeg), 1e-12);
  EXPECT_NEAR(c.to_x, tip + d / std::tan(c.force.failure_angle_deg * kDeg), 1e-5);  // the plane with this q
  EXPECT_GT(c.to_x, edge);  // the heap covers part of the span
  const double share = (edge - c.from_x) / (c.to_x - c.from_x);
  EXPECT_NEAR(c.q, gamma * h * share, gamma * h * 3e-4 / (c.to_x - c.from_x));  // one 0.1 mm point either way
  const EarthmovingForce again = predictedCut(env, rho, g, e, d, attack, mu, c.q);
  EXPECT_EQ(again.horizontal, c.force.horizontal);
  EXPECT_GT(c.iterations, 1);
}

TEST(HeapSurcharge, TheCurvedFailureReachesAsFarAsItsSlipLineFromTheTip) {
  // A smooth vertical blade: Rankine's plane, d cot(45 - phi/2) ahead, whatever the surcharge.
  for (const double phi : {30.0, 41.8})
    EXPECT_NEAR(lowerBoundSurfaceReach({.depth = 0.07, .friction_deg = phi, .surcharge = 500.0}),
                0.07 / std::tan((45.0 - phi / 2.0) * kDeg), 1e-12);
  // Where the fan closes the slip line is the wedge's plane at 45 - phi/2 from the tip: the
  // wedge's span, d tan(lean) behind the tip to d cot(45 - phi/2) ahead of it.
  const double phi = 41.8, delta = std::atan(0.5) / kDeg, d = 0.07;
  const double alpha = 0.5 * (std::asin(std::sin(delta * kDeg) / std::sin(phi * kDeg)) / kDeg + delta);
  const EarthmovingInputs closed{.depth = d, .rake_deg = 90.0 - alpha, .blade_friction_deg = delta, .friction_deg = phi};
  EXPECT_NEAR(lowerBoundSurfaceReach(closed), d * std::tan(alpha * kDeg) + d / std::tan((45.0 - phi / 2.0) * kDeg),
              1e-12);
  // A rough vertical blade: the spiral carries the slip line past Rankine's plane.
  const EarthmovingInputs rough{.depth = d, .blade_friction_deg = delta, .friction_deg = phi};
  EXPECT_GT(lowerBoundSurfaceReach(rough), d / std::tan((45.0 - phi / 2.0) * kDeg));
  // Past the fan the slip line kinks at the discontinuity: continuous through the lean where
  // the fan closes, and at 45 deg of lean (delta = atan 0.5, phi = 41.8) the two straight pieces
  // by hand: from the tip (0.07, -0.07) at 10.64 + 24.1 deg to the discontinuity dipping 19.22
  // deg, then at 24.1 deg to the surface.
  EarthmovingInputs past = rough, before = rough;
  past.rake_deg = 90.0 - (alpha + 1e-7);
  before.rake_deg = 90.0 - (alpha - 1e-7);
  EXPECT_NEAR(lowerBoundSurfaceReach(past), lowerBoundSurfaceReach(before), 1e-8);
  EarthmovingInputs lean45 = rough;
  lean45.rake_deg = 45.0;
  EXPECT_NEAR(lowerBoundSurfaceReach(lean45), 0.2025, 5e-4);
  EXPECT_LT(lowerBoundSurfaceReach(lean45), lowerBoundSurfaceReach(past));  // leaning back, the surface comes nearer

  // A uniform heap over the whole reach: q = gamma h, the field's surcharge term Kp q d, no iteration.
  const Envelope env{phi, 0.0};
  const double rho = 2600, g = 1.0, e = 0.22, h = 0.02, tip = 0.1;
  const double gamma = rho * 9.8 * g / (1 + e), kp = lowerBoundPassiveCoefficient(phi, delta);
  std::vector<double> x, rise;
  for (int i = 0; i <= 2000; ++i) {
    x.push_back(1e-4 * i);
    rise.push_back(x.back() >= tip ? h : 0.0);
  }
  const HeapCut c = predictedCutWithHeap(env, rho, g, e, d, 0.0, 0.5, tip, x, rise, FailureSurface::lower_bound);
  EXPECT_NEAR(c.q, gamma * h, 1e-9 * gamma * h);
  EXPECT_NEAR(c.to_x - c.from_x, lowerBoundSurfaceReach(rough), 1e-12);
  EXPECT_NEAR(c.force.surcharge_part, kp * gamma * h * d, 1e-9 * c.force.surcharge_part);
  EXPECT_LE(c.iterations, 2);
  // Past the fan (40 deg) the span is the kinked slip line's.
  const HeapCut leaning = predictedCutWithHeap(env, rho, g, e, d, 40.0, 0.5, tip, x, rise, FailureSurface::lower_bound);
  EarthmovingInputs at40 = rough;
  at40.rake_deg = 50.0;
  EXPECT_NEAR(leaning.to_x - leaning.from_x, lowerBoundSurfaceReach(at40), 1e-12);
  EXPECT_TRUE(std::isfinite(leaning.q));
}

TEST(EnvironmentIncrement, RankinesWedgeGivesTheCohesionTermAtEveryGravityAndAFrictionTermInProportionToIt) {
  // Smooth vertical blade: P = gamma d^2 Kp / 2 + 2 c d sqrt(Kp) (Rankine). With one friction
  // angle in both environments the lunar increment is the cohesion term, the same at 1/6 g and
  // 5 g, and its share of the lunar force falls as the weight term grows.
  const double rho = 2600, e = 0.22, d = 0.07, phi = 40.0, c_kPa = 0.5, kp = rankineKp(phi);
  for (const double g : {1.0 / 6.0, 5.0}) {
    const double gamma = rho * 9.8 * g / (1 + e), weight = 0.5 * gamma * d * d * kp,
                 cohesion = 2 * 1e3 * c_kPa * d * std::sqrt(kp);
    const EnvironmentIncrement i = predictedIncrement({phi, 0.0}, {phi, c_kPa}, rho, g, e, d, 0.0, 0.0);
    EXPECT_NEAR(i.terrestrial, weight, 1e-6 * weight) << g;
    EXPECT_NEAR(i.increment, cohesion, 1e-6 * cohesion) << g;
    EXPECT_NEAR(i.share, cohesion / (weight + cohesion), 1e-6) << g;
  }
  // The same envelope in both: nothing added.
  const EnvironmentIncrement none = predictedIncrement({phi, c_kPa}, {phi, c_kPa}, rho, 1.0, e, d, 0.0, 0.5);
  EXPECT_EQ(none.increment, 0.0);
  EXPECT_EQ(none.share, 0.0);
  // No cohesion, a steeper lunar angle: the increment is the weight terms' difference, 30 x from
  // 1/6 g to 5 g, and its share the same at both.
  const auto low = predictedIncrement({38.8, 0.0}, {42.6, 0.0}, rho, 1.0 / 6.0, e, d, 0.0, 0.0);
  const auto high = predictedIncrement({38.8, 0.0}, {42.6, 0.0}, rho, 5.0, e, d, 0.0, 0.0);
  EXPECT_NEAR(high.increment / low.increment, 30.0, 1e-6);
  EXPECT_NEAR(low.share, 1 - rankineKp(38.8) / rankineKp(42.6), 1e-6);
  EXPECT_NEAR(high.share, low.share, 1e-9);
}

TEST(EnvironmentIncrement, TheImpliedTerrestrialCohesionGivesBackTheShareItWasReadFrom) {
  const Envelope t{38.8, 0.0}, l{42.6, 0.2};
  for (const double g : {1.0 / 6.0, 1.0}) {
    for (const double c : {0.0, 0.35, 0.86, 4.0}) {
      const double share = predictedIncrement({38.8, c}, {42.6, c + 0.2}, 2600, g, 0.22, 0.07, 0.0, 0.5).share;
      EXPECT_NEAR(impliedTerrestrialCohesion(t, l, share, 2600, g, 0.22, 0.07, 0.0, 0.5), c, 1e-6) << g << " " << c;
    }
    // A share above the cohesionless soil's, or below what any cohesion gives, has none.
    const double at0 = predictedIncrement(t, l, 2600, g, 0.22, 0.07, 0.0, 0.5).share;
    EXPECT_TRUE(std::isnan(impliedTerrestrialCohesion(t, l, at0 + 0.01, 2600, g, 0.22, 0.07, 0.0, 0.5)));
    EXPECT_TRUE(std::isnan(impliedTerrestrialCohesion(t, l, 0.01, 2600, g, 0.22, 0.07, 0.0, 0.5)));
  }
  // One friction angle in both (vdW as cohesion alone), Rankine's wedge: the share is
  // 2 dc d sqrt(Kp) / (gamma d^2 Kp / 2 + 2 (c + dc) d sqrt(Kp)) by hand, for c = 0.5 kPa.
  const double rho = 2600, e = 0.22, d = 0.07, kp = rankineKp(40.0), gamma = rho * 9.8 / (1 + e), dc = 200.0;
  const double c = 500.0,
               share = 2 * dc * d * std::sqrt(kp) / (0.5 * gamma * d * d * kp + 2 * (c + dc) * d * std::sqrt(kp));
  EXPECT_NEAR(impliedTerrestrialCohesion({40.0, 0.0}, {40.0, 0.2}, share, rho, 1.0, e, d, 0.0, 0.0), c / 1e3, 1e-6);
}
