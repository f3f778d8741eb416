// Engine-level verification cases with known answers (docs/procedures.md §6), each stepping the
// full engine: lists, force loop, integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "core/neighbor.hpp"
#include "core/world.hpp"
#include "tests/core/fixtures.hpp"

using namespace regolith::core;
using regolith::testing::diskMass;

namespace {

constexpr double kR = 0.875e-3;
const Environment kTerr = builtinEnvironment("terrestrial");
const Environment kLunar = builtinEnvironment("lunar");

// A few disks alone: no gravity, a tight skin, never re-sorted (the particle order is the
// test's), and a time step at `fraction` of the critical one.
void isolate(World& w, double fraction) {
  w.setSortInterval(0);
  w.setSkin(1e-5);
  w.setGravity({0, 0});
  w.setTimeStep(stableTimeStep(w.particles().minMass(), w.diskContactLaw().kn, fraction));
}

// Disk 0 (id 1) fixed at the origin; disk 1 (id 2) resting on it with overlap u0, in a world
// with fixed particle order.
World stackedPair(const Environment& env, double u0, const Material& m = Material{}) {
  World w(m, env);
  w.particles().add(1, 0.0, 0.0, kR, m.density);
  w.particles().add(2, 0.0, 2 * kR - u0, kR, m.density);
  w.particles().fixTranslation(0);
  w.particles().fixRotation(0);
  isolate(w, 0.15);
  w.setThreads(1);
  return w;
}

double overlapOf(const World& w) {
  const auto& p = w.particles();
  return p.r[0] + p.r[1] - std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0]);
}

double steps(const World& w, double seconds) { return std::ceil(seconds / w.timeStep()); }

// Applies a load quasi-statically: gravity ramps linearly to g over `ramp` seconds, then holds.
// (A sudden load overshoots by up to twice its static displacement, which is not what the
// static onset tests ask about.)
void rampGravity(World& w, const Vec2& g, double ramp, double hold) {
  const auto n_ramp = static_cast<std::int64_t>(steps(w, ramp));
  for (std::int64_t k = 1; k <= n_ramp; ++k) {
    w.setGravity(g * (static_cast<double>(k) / n_ramp));
    w.step();
  }
  w.run(static_cast<std::int64_t>(steps(w, hold)));
}

}  // namespace

TEST(Physics, PressedPairOverlapIsLoadOverStiffness) {
  for (const auto& env : {kTerr, kLunar}) {
    World w = stackedPair(env, 0.0);
    const double p = 1.5;  // N/m
    const double fv = w.diskContactLaw().vdwForce(kR);
    w.setGravity({0, -p / diskMass(kR)});
    w.run(static_cast<std::int64_t>(steps(w, 0.02)));
    // Static: kn u_n - F_v = P. Damped to rest, the residual is round-off.
    EXPECT_NEAR(overlapOf(w), (p + fv) / w.diskContactLaw().kn, 1e-6 * (p + fv) / 7.5e7) << env.name;
    EXPECT_NEAR(w.particles().fy[1], 0.0, 1e-6 * p) << env.name;
  }
}

TEST(Physics, PullOffAtVdwForce) {
  const double fv = diskLaw(Material{}, kLunar).vdwForce(kR);
  const double kn = 7.5e7;
  for (const double pull : {0.99, 1.01}) {  // 1 % either side of the onset
    World w = stackedPair(kLunar, fv / kn);  // at rest: adhesion alone holds the overlap
    rampGravity(w, {0, pull * fv / diskMass(kR)}, 0.01, 0.01);
    if (pull < 1.0) {
      EXPECT_EQ(w.touchingPairs(), 1u);
      EXPECT_NEAR(overlapOf(w), (1.0 - pull) * fv / kn, 1e-6 * fv / kn);
    } else {
      EXPECT_EQ(w.touchingPairs(), 0u);
      EXPECT_LT(overlapOf(w), -1e-4);  // gone, and accelerating away
    }
  }
  // Without vdW any pull separates.
  World t = stackedPair(kTerr, 0.0);
  t.setGravity({0, 0.01 * fv / diskMass(kR)});
  t.run(static_cast<std::int64_t>(steps(t, 0.02)));
  EXPECT_EQ(t.touchingPairs(), 0u);
}

TEST(Physics, SlidingOnsetAtMuTimesLoadPlusVdw) {
  // Upper disk with rotation held, pressed by P and pushed sideways by Q (tilted gravity).
  const double p = 0.769;  // about F_v, so vacuum doubles the sliding strength
  for (const auto& env : {kTerr, kLunar}) {
    const double fv = diskLaw(Material{}, env).vdwForce(kR);
    const double limit = 1.0 * (p + fv);
    for (const double ratio : {0.99, 1.01}) {  // 1 % either side of the onset
      World w = stackedPair(env, fv / 7.5e7);  // at rest before the load
      w.particles().fixRotation(1);
      const double q = ratio * limit;
      rampGravity(w, {q / diskMass(kR), -p / diskMass(kR)}, 0.01, 0.01);
      const double dx = w.particles().x[1];
      if (ratio < 1.0)
        EXPECT_LT(std::abs(dx), 2.0 * q / 5.0e7) << env.name;  // elastic: Q / ks
      else
        EXPECT_GT(dx, 1e-5) << env.name;  // slides away
    }
  }
}

TEST(Physics, RollingMomentGrowsWithKrKappaThenCapsAtLoadPlusVdw) {
  const double p = 1.0;
  for (const auto& env : {kTerr, kLunar}) {
    for (const double kappa : {0.5, 1.0}) {
      Material m;
      m.rolling_kappa = kappa;
      const double fv = diskLaw(m, env).vdwForce(kR);
      World w = stackedPair(env, (p + fv) / 7.5e7, m);
      // Counter-rotating at prescribed rates: no tangential slip, pure relative rotation.
      auto& q = w.particles();
      q.fixTranslation(1);
      q.fixRotation(1);
      const double omega = 0.02;
      q.w[0] = -omega;  // disk 0 is body i, disk 1 body j: w_i - w_j = -2 omega
      q.w[1] = omega;
      const int n = 50;
      w.run(n);
      const ContactLaw& law = w.diskContactLaw();
      const double kr = law.rollingStiffness(kR);
      // Disk j receives +M with M = K_r kappa (w_i - w_j) t; tq[1] = -r fs + M with fs = 0.
      EXPECT_NEAR(q.tq[1], kr * kappa * (-2 * omega) * n * w.timeStep(), 1e-12 * kr) << env.name;
      EXPECT_NEAR(q.tq[0], -q.tq[1], 1e-18);
      w.run(static_cast<std::int64_t>(steps(w, 0.02)));  // the cap is reached after ~4 ms
      const double cap = (p + fv) * law.beta * kR / 6.0;
      EXPECT_NEAR(std::abs(q.tq[1]), cap, 1e-9 * cap) << env.name << " kappa " << kappa;
    }
  }
}

TEST(Physics, AContactMadeAgainStartsWithoutTheOldOnesHistory) {
  // docs/model.md §2: at u_n <= 0 a contact is deleted with all its history. A pair that sheared and
  // twisted, parted by less than the skin (so it keeps its slot in the list) and touched again
  // must start from F_s = M = 0, not from what the old contact stored.
  for (const auto& env : {kTerr, kLunar}) {
    const double u0 = 1e-7;
    World w = stackedPair(env, u0);
    auto& q = w.particles();
    q.fixTranslation(1);
    q.fixRotation(1);
    q.w[1] = 0.02;  // disk j spins in place: v_t = -w r_j, w_i - w_j = -w; both springs load
    const int n = 50;
    w.run(n);
    const auto loaded = w.pairHistory();
    ASSERT_EQ(loaded.size(), 1u) << env.name;
    const ContactLaw& law = w.diskContactLaw();
    const double dt = w.timeStep();
    EXPECT_NEAR(loaded[0].fs, law.ks * 0.02 * kR * n * dt, 1e-9 * law.ks * 0.02 * kR * n * dt) << env.name;
    EXPECT_GT(std::abs(loaded[0].mr), 0.0) << env.name;

    const double y_touching = q.y[1];
    q.y[1] += u0 + 1e-7;  // a gap of 1e-7 m, a hundredth of the skin
    w.step();
    EXPECT_EQ(w.touchingPairs(), 0u) << env.name;
    EXPECT_TRUE(w.pairHistory().empty()) << env.name;

    q.w[1] = 0.0;  // back to the same overlap, at rest: nothing to load the springs
    q.y[1] = y_touching;
    w.step();
    EXPECT_EQ(w.touchingPairs(), 1u) << env.name;
    EXPECT_TRUE(w.pairHistory().empty()) << env.name;
    EXPECT_EQ(q.fx[1], 0.0) << env.name;  // no tangential force along t = (-1, 0)
    EXPECT_EQ(q.tq[1], 0.0) << env.name;  // no moment
    EXPECT_EQ(w.rebuildCount(), 1u) << env.name;  // the same list throughout: the slot was reused
  }
}

namespace {

// Two equal free disks 2 um apart, approaching head-on at relative speed 2 v0, stepped for
// `seconds`.
World headOnPair(const Material& m, double fraction, const Environment& env, double v0, double seconds) {
  World w(m, env);
  w.particles().add(1, -kR - 1e-6, 0.0, kR, m.density);
  w.particles().add(2, kR + 1e-6, 0.0, kR, m.density);
  w.particles().vx[0] = v0;
  w.particles().vx[1] = -v0;
  isolate(w, fraction);
  w.run(static_cast<std::int64_t>(std::ceil(seconds / w.timeStep())));
  return w;
}

// Their collision's restitution e.
double headOnRestitution(const Material& m, double fraction, const Environment& env = kTerr, double v0 = 0.1) {
  const World w = headOnPair(m, fraction, env, v0, 2e-4);
  EXPECT_EQ(w.touchingPairs(), 0u);
  return (w.particles().vx[1] - w.particles().vx[0]) / (2 * v0);
}

double dashpotRestitution(double xi) { return std::exp(-std::numbers::pi * xi / std::sqrt(1 - xi * xi)); }

// With F_n >= 0 the contact lets go when kn u + c du/dt = 0, before u returns to 0.
double clampedDashpotRestitution(double xi) {
  const double s = std::sqrt(1 - xi * xi);
  const double phi = std::numbers::pi - std::atan(2 * xi * s / (1 - 2 * xi * xi));
  return std::exp(-xi * phi / s) * ((xi / s) * std::sin(phi) - std::cos(phi));
}

// The same collision by the law alone: the overlap u of two equal disks (m_eff = m/2) from
// first touch at du/dt = 2 v0, m_eff u'' = -F_n, F_n = kn u - F_v + c_n u' >= -F_v (docs/model.md §2),
// integrated by RK4 at a thousandth of a millionth of the contact's half period until u <= 0;
// returns e, or 0 if the disks are still together after 50 half periods (captured).
double lawRestitution(const ContactLaw& law, double m_eff, double fv, double v0) {
  const double cn = law.cn_coef * std::sqrt(m_eff);
  const double half_period = std::numbers::pi * std::sqrt(m_eff / law.kn);
  const double h = half_period / 2e5;
  const auto acc = [&](double u, double du) { return -std::max(law.kn * u - fv + cn * du, -fv) / m_eff; };
  double u = 0, du = 2 * v0;
  for (double t = 0; t < 50 * half_period; t += h) {
    const double k1u = du, k1v = acc(u, du);
    const double k2u = du + 0.5 * h * k1v, k2v = acc(u + 0.5 * h * k1u, du + 0.5 * h * k1v);
    const double k3u = du + 0.5 * h * k2v, k3v = acc(u + 0.5 * h * k2u, du + 0.5 * h * k2v);
    const double k4u = du + h * k3v, k4v = acc(u + h * k3u, du + h * k3v);
    const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    const double dun = du + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (un <= 0) return -(du + u / (u - un) * (dun - du)) / (2 * v0);  // at u = 0, interpolated
    u = un;
    du = dun;
  }
  return 0.0;
}

}  // namespace

TEST(Physics, RestitutionOfTheNormalDashpot) {
  Material m;
  m.damping_clamp = false;
  const double e = dashpotRestitution(0.4);
  EXPECT_NEAR(e, 0.254, 0.0005);
  // The error is first order in w0 dt (the dashpot sees the half-step velocity; contact start
  // and end fall between steps): w0 dt = f sqrt(2) for equal disks, so a few per cent of e
  // at f = 0.15 and ~0.1 % at f = 0.005.
  EXPECT_NEAR(headOnRestitution(m, 0.15), e, 0.03 * e);
  EXPECT_NEAR(headOnRestitution(m, 0.02), e, 0.03 * e);
  EXPECT_NEAR(headOnRestitution(m, 0.005), e, 0.005 * e);
  // The default clamp (no net pull) lets go early, when kn u + c du/dt = 0: e = 0.364.
  m.damping_clamp = true;
  const double ec = clampedDashpotRestitution(0.4);
  EXPECT_NEAR(ec, 0.3635, 0.0005);
  EXPECT_NEAR(headOnRestitution(m, 0.02), ec, 0.03 * ec);
  EXPECT_NEAR(headOnRestitution(m, 0.005), ec, 0.005 * ec);
}

TEST(Physics, RestitutionInVacuumFallsWithSpeedUntilAdhesionCaptures) {
  // The default clamped law in the lunar environment: F_v pulls while the disks touch, so a
  // slower collision keeps less of its speed, and below about 3 mm/s the pair stays together.
  // The reference integrates the law alone; without F_v it gives the closed form above.
  const Material m;
  const ContactLaw law = diskLaw(m, kLunar);
  const double m_eff = diskMass(kR) / 2, fv = law.vdwForce(kR);
  EXPECT_NEAR(lawRestitution(law, m_eff, 0.0, 0.1), clampedDashpotRestitution(0.4), 1e-6);
  const double fast = lawRestitution(law, m_eff, fv, 0.1), slow = lawRestitution(law, m_eff, fv, 0.01);
  EXPECT_NEAR(fast, 0.3547, 0.0005);
  EXPECT_NEAR(slow, 0.2597, 0.0005);
  EXPECT_EQ(lawRestitution(law, m_eff, fv, 0.002), 0.0);
  EXPECT_NEAR(headOnRestitution(m, 0.005, kLunar, 0.1), fast, 0.005 * fast);
  EXPECT_NEAR(headOnRestitution(m, 0.005, kLunar, 0.01), slow, 0.01 * slow);
  // Captured: the pair ends at rest in contact, at the overlap adhesion alone holds.
  const World w = headOnPair(m, 0.05, kLunar, 0.002, 2e-3);
  EXPECT_EQ(w.touchingPairs(), 1u);
  EXPECT_NEAR(overlapOf(w), fv / law.kn, 1e-3 * fv / law.kn);
  EXPECT_LT(std::abs(w.particles().vx[1] - w.particles().vx[0]), 1e-6);
}

namespace {
// Oblique collision without damping or friction; returns |E_after - E_before| / E_before.
// (With friction the law itself dissipates: the tangential and rolling caps fall to zero
// with the overlap as the contact ends, so only the normal spring can be checked this way.)
double undampedEnergyError(double fraction, double gap) {
  Material m;
  m.damping_ratio = m.shear_damping_ratio = 0.0;
  m.friction = 0.0;
  World w(m, kTerr);
  // Centres 0.3 r apart across the line of approach, surfaces 2 um apart.
  const double dy = 0.3 * kR, reach = 1.9 * kR + gap;
  w.particles().add(1, 0.0, 0.0, kR, m.density);
  w.particles().add(2, std::sqrt(reach * reach - dy * dy), dy, 0.9 * kR, m.density);
  auto& p = w.particles();
  p.vx[0] = 0.1;
  p.vy[0] = 0.05;
  p.vx[1] = -0.1;
  isolate(w, fraction);
  w.prepare();
  const double e0 = w.energy().total();
  int touching_steps = 0;
  w.addObserver(1, [&](const World& ww) { touching_steps += ww.touchingPairs() > 0; });
  w.run(static_cast<std::int64_t>(std::ceil(3e-4 / w.timeStep())));
  EXPECT_GT(touching_steps, 10);  // the collision happened, over many steps
  EXPECT_EQ(w.touchingPairs(), 0u);
  return std::abs(w.energy().total() - e0) / e0;
}
}  // namespace

// Worst error over a few phases of the contact against the step grid (the phase at which
// contact starts and ends scatters single runs).
double worstEnergyError(double fraction) {
  double worst = 0;
  for (const double gap : {1.0e-6, 1.3e-6, 1.7e-6, 2.1e-6})
    worst = std::max(worst, undampedEnergyError(fraction, gap));
  return worst;
}

TEST(Physics, UndampedCollisionConservesEnergyToSecondOrder) {
  const double e16 = worstEnergyError(0.16), e4 = worstEnergyError(0.04), e1 = worstEnergyError(0.01);
  EXPECT_LT(e16, 5e-3);
  // Two halvings of dt: a second-order error falls 16-fold, a first-order one 4-fold.
  EXPECT_LT(e4, e16 / 6.0);
  EXPECT_LT(e1, e4 / 6.0);
}

TEST(Physics, SlidingDiskEndsRollingAtTwoThirdsSpeed) {
  Material m;
  World w(m, kTerr);
  const double g = 9.8, v0 = 0.1;
  w.particles().add(1, 0.01, kR - diskMass(kR) * g / m.kn, kR, m.density);
  w.particles().vx[0] = v0;
  w.addWall({.name = "floor", .a = {-1, 0}, .b = {1, 0}, .surface = {.friction = 0.5}});
  w.setGravity({0, -g});
  w.setSkin(1e-5);
  w.setTimeStep(stableTimeStep(w.particles().minMass(), m.kn, 0.15));
  w.run(static_cast<std::int64_t>(steps(w, 0.03)));  // slip ends after v0/(3 mu g) = 6.8 ms
  const auto& p = w.particles();
  EXPECT_NEAR(p.vx[0], 2.0 * v0 / 3.0, 0.002 * v0);
  EXPECT_NEAR(p.w[0] * kR, -p.vx[0], 0.002 * v0);  // rolling without slip
}

TEST(Physics, RollingResistanceAtAFloorStopsARollingDisk) {
  // A disk rolling without slip on a floor whose contacts resist rolling: the plastic moment
  // M = m g B / 6 (B = beta r) brakes it at a = -M / (1.5 m r) = -g beta / 9, so it stops after
  // 9 v0^2 / (2 g beta). Without the resistance it rolls on at v0.
  Material m;
  const double g = 9.8, v0 = 0.05;
  auto rollOn = [&](bool rolling) {
    World w(m, kTerr);
    w.particles().add(1, 0.0, kR - diskMass(kR) * g / m.kn, kR, m.density);
    w.particles().vx[0] = v0;
    w.particles().w[0] = -v0 / kR;
    w.addWall({.name = "floor", .a = {-1, 0}, .b = {1, 0}, .surface = {.friction = 0.5, .rolling = rolling}});
    w.setGravity({0, -g});
    w.setSkin(1e-5);
    w.setTimeStep(stableTimeStep(w.particles().minMass(), m.kn, 0.15));
    double reach = 0;
    w.addObserver(1, [&](const World& ww) { reach = std::max(reach, ww.particles().x[0]); });
    w.run(static_cast<std::int64_t>(steps(w, 2.0 * 9.0 * v0 / (g * m.rolling_beta))));
    return std::pair{reach, w.particles().vx[0]};
  };
  const auto [reach, v_end] = rollOn(true);
  EXPECT_NEAR(reach, 9.0 * v0 * v0 / (2.0 * g * m.rolling_beta), 0.01 * reach);
  EXPECT_LT(std::abs(v_end), 0.01 * v0);
  EXPECT_NEAR(rollOn(false).second, v0, 1e-3 * v0);
}

namespace {
// A disk hits a floor with a large tangential speed; returns (spin, measured e).
std::pair<double, double> obliqueImpact(const Material& m, double mu, double vn, double vt,
                                        double fraction) {
  World w(m, kTerr);
  w.particles().add(1, 0.0, kR + 1e-6, kR, m.density);
  w.particles().vx[0] = vt;
  w.particles().vy[0] = -vn;
  w.addWall({.name = "floor", .a = {-1, 0}, .b = {1, 0}, .surface = {.friction = mu}});
  w.setGravity({0, 0});
  w.setSkin(1e-5);
  w.setTimeStep(stableTimeStep(w.particles().minMass(), m.kn, fraction));
  w.run(static_cast<std::int64_t>(std::ceil(2e-4 / w.timeStep())));
  EXPECT_EQ(w.wall(0).contacts, 0);
  return {w.particles().w[0], w.particles().vy[0] / vn};
}
}  // namespace

TEST(Physics, ObliqueImpactWithGrossSlidingSpin) {
  const double mu = 0.5, vn = 0.1, vt = 1.0;  // vt > 3 mu (1 + e) vn: slides throughout
  Material elastic;
  elastic.damping_ratio = elastic.shear_damping_ratio = 0.0;
  // Time-step error as in the restitution test: a few per cent at f = 0.02, 0.3 % at 0.005.
  const auto [w1, e1] = obliqueImpact(elastic, mu, vn, vt, 0.005);
  EXPECT_NEAR(e1, 1.0, 1e-3);
  EXPECT_NEAR(w1, -2 * mu * (1 + e1) * vn / kR, 0.003 * std::abs(w1));
  Material damped;
  damped.damping_clamp = false;  // the tangential impulse is then mu times the normal one
  for (const double f : {0.02, 0.005}) {
    const auto [w2, e2] = obliqueImpact(damped, mu, vn, vt, f);
    EXPECT_NEAR(e2, 0.254, 0.01);
    EXPECT_NEAR(w2, -2 * mu * (1 + e2) * vn / kR, (f > 0.01 ? 0.03 : 0.003) * std::abs(w2));
  }
}

TEST(Physics, ColumnAtRestFloorCarriesTheWeight) {
  // In vacuum too: the adhesion between disks is internal and cancels, and the walls attract
  // none. A packing in vacuum never quite comes to rest: measured, a jitter of 1e-11 to
  // 2e-10 J among these 120 disks that does not decay, 2e-4 of the weight on the floor (likely
  // F_v switching on and off as contacts at u_n ~ 0 make and break within a step). So the
  // floor's force is averaged over 0.2 s, as consolidation averages its stresses.
  for (const auto& env : {kTerr, kLunar}) {
    World w = regolith::testing::pouredBox(120, 0.012, 7, env);
    w.run(static_cast<std::int64_t>(steps(w, 0.4)));
    double weight = 0, potential = 0;
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      weight += w.particles().m[i] * 9.8;
      potential += w.particles().m[i] * 9.8 * w.particles().y[i];
    }
    double floor_sum = 0, side_max = 0;
    std::int64_t samples = 0;
    w.addObserver(1, [&](const World& ww) {
      floor_sum += -ww.wall(0).force.y();
      side_max = std::max(side_max, std::abs(ww.wall(1).force.y()));
      ++samples;
    });
    w.run(static_cast<std::int64_t>(steps(w, 0.2)));
    EXPECT_LT(w.energy().kinetic(), 1e-7 * potential) << env.name;  // at rest
    EXPECT_NEAR(floor_sum / static_cast<double>(samples), weight, 1e-5 * weight) << env.name;
    EXPECT_LT(side_max, 1e-9 * weight) << env.name;  // frictionless sides carry none
  }
}

TEST(Physics, SpinningDiskDrivesItsNeighbourLikeAGear) {
  // Disk 1 spins at a prescribed +w on top of disk 0 (free to turn), both held in place at
  // overlap u0. Sliding friction mu kn u0 at the contact turns disk 0 the other way; the
  // rolling moment, once plastic, opposes that with kn u0 B/6.
  for (const auto& env : {kTerr, kLunar}) {
    const double u0 = 2e-8;
    World w = stackedPair(env, u0);
    auto& q = w.particles();
    q.inv_i[0] = 2.0 / (q.m[0] * kR * kR);  // disk 0 free to turn
    q.fixTranslation(1);
    q.fixRotation(1);
    q.w[1] = 10.0;
    w.run(10);  // tangential spring capped after 1 step, rolling after ~5; gears lock after ~17
    const ContactLaw& law = w.diskContactLaw();
    const double fe = law.kn * u0;
    EXPECT_LT(q.w[0], 0.0) << env.name;
    EXPECT_NEAR(q.tq[0], -kR * law.mu * fe + fe * law.beta * kR / 6.0, 1e-9 * kR * fe) << env.name;
  }
}

namespace {
Material withLeverArm(LeverArm a) {
  Material m;
  m.lever_arm = a;
  return m;
}

// Two disks at +-a on the x axis moving as one rigid body turning at `turn` about the origin,
// held to that motion (no step moves them), alone in their box.
World rigidlyTurningPair(const Material& m, const Environment& env, double a, double turn) {
  World w(m, env);
  auto& q = w.particles();
  q.add(1, -a, 0.0, kR, m.density);
  q.add(2, a, 0.0, kR, m.density);
  q.vy[0] = -turn * a;
  q.vy[1] = turn * a;
  for (std::size_t i = 0; i < 2; ++i) {
    q.w[i] = turn;
    q.fixTranslation(i);
    q.fixRotation(i);
  }
  isolate(w, 0.15);
  return w;
}
}  // namespace

TEST(Physics, APairTurningRigidlyLoadsNoShearAtTheContactPoint) {
  // Two disks overlapping by u0 move as one rigid body turning at W about their midpoint
  // (v = W z x r, w = W; held to that motion for one step, whose straight drift departs from
  // the turn by (W dt)^2, 3e-8 of the rim's shear at W = 1 rad/s). Taken at the contact point
  // (lever r - u0/2) the contact's two material points move together: v_t = 0, no shear. Taken
  // on the rims (lever r, the default) they are u0 apart along n, so v_t = -W u0 and one step
  // loads F_s = K_s W u0 dt: over a rigid turn theta, K_s u0 theta, i.e. (K_s / mu K_n) theta
  // of the contact's strength.
  const double u0 = 1e-7, turn = 1.0, a = kR - 0.5 * u0;
  for (const auto& env : {kTerr, kLunar})
    for (const LeverArm lever : {LeverArm::Radius, LeverArm::ContactPoint}) {
      const Material m = withLeverArm(lever);
      World w = rigidlyTurningPair(m, env, a, turn);
      w.step();
      const auto h = w.pairHistory();
      ASSERT_EQ(h.size(), 1u);
      const double rim_shear = w.diskContactLaw().ks * turn * u0 * w.timeStep();
      if (lever == LeverArm::Radius)
        EXPECT_NEAR(h[0].fs, rim_shear, 1e-6 * rim_shear) << env.name;
      else
        EXPECT_LT(std::abs(h[0].fs), 1e-6 * rim_shear) << env.name;
    }
}

TEST(Physics, TorquesAtTheContactPointConserveAngularMomentum) {
  // An oblique collision of two free disks, one spinning, with gross sliding. Velocity Verlet
  // gives L(n+1) = L(n) + dt (M(n) + M(n+1)) / 2 exactly, M the total moment of the contact
  // forces about the origin. At the contact point the pair's forces act at one point, M = 0,
  // and L (orbital plus spin) keeps its value to rounding. On the rims they act u_n apart
  // along n: M = -u_n F_s, and L moves by dt times the trapezoidal sum of that, to the digit.
  const double v0 = 0.1, spin = 300.0;
  for (const auto& env : {kTerr, kLunar})
    for (const LeverArm lever : {LeverArm::Radius, LeverArm::ContactPoint}) {
      const Material m = withLeverArm(lever);
      World w(m, env);
      auto& q = w.particles();
      const double offset = 0.4 * kR, reach = 2 * kR + 2e-6;  // 2 um apart along the line
      q.add(1, 0.0, 0.0, kR, m.density);
      q.add(2, std::sqrt(reach * reach - offset * offset), offset, kR, m.density);
      q.vx[0] = v0;
      q.vx[1] = -v0;
      q.w[1] = spin;
      isolate(w, 0.15);
      const auto angularMomentum = [&] {
        double l = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
          l += q.m[i] * (q.x[i] * q.vy[i] - q.y[i] * q.vx[i]) + 0.5 * q.m[i] * q.r[i] * q.r[i] * q.w[i];
        return l;
      };
      const auto rimMoment = [&] {  // -u_n F_s summed over the touching contacts
        double moment = 0;
        for (const ContactRecord& c : w.contacts())
          moment -= c.overlap * cross(c.normal, c.force_on_j);
        return moment;
      };
      w.prepare();
      const double l0 = angularMomentum();
      double predicted = 0, previous = rimMoment();
      int touching_steps = 0;
      for (int k = 0; k < 200; ++k) {
        w.step();
        const double now = rimMoment();
        predicted += 0.5 * w.timeStep() * (previous + now);
        previous = now;
        touching_steps += w.touchingPairs() > 0;
      }
      ASSERT_GT(touching_steps, 5) << env.name;
      EXPECT_EQ(w.touchingPairs(), 0u) << env.name;  // the collision is over
      const double drift = angularMomentum() - l0;
      const double scale = std::abs(l0);
      if (lever == LeverArm::Radius) {
        EXPECT_GT(std::abs(predicted), 1e-5 * scale) << env.name;  // 1.3e-4 of L here
        EXPECT_NEAR(drift, predicted, 1e-6 * std::abs(predicted)) << env.name;
      } else {
        EXPECT_LT(std::abs(drift), 1e-12 * scale) << env.name;
      }
    }
}

TEST(Physics, AWallContactsLeverIsTheRimOrTheContactPoint) {
  // A disk held on a floor at overlap u0, spinning in place at w: one step loads the
  // tangential spring by K_s w arm dt, arm = r on the rim, r - u0/2 at the contact point; the
  // torque is the same arm times the tangential force. LAMMPS's reading takes both on the rim.
  const double u0 = 1e-7, spin = 50.0;
  for (const LeverArm lever : {LeverArm::Radius, LeverArm::ContactPoint, LeverArm::LammpsGranular}) {
    const Material m = withLeverArm(lever);
    World w(m, kTerr);
    auto& q = w.particles();
    q.add(1, 0.0, kR - u0, kR, m.density);
    q.w[0] = spin;
    q.fixTranslation(0);
    q.fixRotation(0);
    w.addWall({.name = "floor", .a = {-1, 0}, .b = {1, 0}, .surface = {.friction = 1.0}});
    w.setSkin(1e-5);
    w.setGravity({0, 0});
    w.setTimeStep(stableTimeStep(q.minMass(), m.kn, 0.15));
    w.step();
    const auto h = w.wallHistory();
    ASSERT_EQ(h.size(), 1u);
    const double arm = lever == LeverArm::ContactPoint ? kR - 0.5 * u0 : kR;
    const double expected = m.ks * spin * arm * w.timeStep();
    EXPECT_NEAR(std::abs(h[0].fs), expected, 1e-9 * expected) << name(lever);
    // The two arms differ by u0 / (2 r) = 5.7e-5 of the load: far above the tolerance.
    EXPECT_GT(std::abs(std::abs(h[0].fs) - m.ks * spin * (lever == LeverArm::ContactPoint ? kR : kR - 0.5 * u0) * w.timeStep()),
              10e-9 * expected);
    const auto contacts = w.contacts();
    ASSERT_EQ(contacts.size(), 1u);
    const double f_t = std::abs(cross(contacts[0].normal, contacts[0].force_on_j));
    EXPECT_NEAR(std::abs(q.tq[0]), arm * f_t, 1e-9 * kR * f_t) << name(lever);
  }
}

TEST(Physics, LammpsGranularTakesTheVelocityOnTheRimsAndAPairsTorqueAtTheContactPoint) {
  // The rigidly turning pair of the test above, one step: the shear loads as on the rims
  // (K_s W u0 dt), and each disk's torque is its lever times the tangential force, the lever
  // r - u0/2 for this reading and the contact-point one, r for the rims.
  const double u0 = 1e-7, turn = 1.0, a = kR - 0.5 * u0;
  for (const LeverArm lever : {LeverArm::Radius, LeverArm::ContactPoint, LeverArm::LammpsGranular}) {
    const Material m = withLeverArm(lever);
    World w = rigidlyTurningPair(m, kTerr, a, turn);
    const auto& q = w.particles();
    w.step();
    const auto h = w.pairHistory();
    ASSERT_EQ(h.size(), 1u);
    const double rim_shear = w.diskContactLaw().ks * turn * u0 * w.timeStep();
    if (lever == LeverArm::ContactPoint)
      EXPECT_LT(std::abs(h[0].fs), 1e-6 * rim_shear) << name(lever);
    else
      EXPECT_NEAR(h[0].fs, rim_shear, 1e-6 * rim_shear) << name(lever);
    const auto contacts = w.contacts();
    ASSERT_EQ(contacts.size(), 1u);
    const double f_t = cross(contacts[0].normal, contacts[0].force_on_j);  // along t = z x n
    const double lever_arm = lever == LeverArm::Radius ? kR : kR - 0.5 * u0;
    ASSERT_GT(std::abs(f_t), 0.0);
    for (std::size_t i = 0; i < 2; ++i)  // no rolling moment: the two spin alike
      EXPECT_NEAR(std::abs(q.tq[i]), lever_arm * std::abs(f_t), 1e-9 * kR * std::abs(f_t)) << name(lever);
  }
}

TEST(Physics, VerletListNeverMissesAContact) {
  // Against brute force at every 25th step of a lively scene (fast disks, rebuilds, re-sorts).
  World w = regolith::testing::pouredBox(600, 0.03, 21, kTerr);
  auto& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.5 * std::sin(1.7 * i);
    p.vy[i] = 0.5 * std::cos(2.3 * i);
  }
  w.setSortInterval(300);
  int checks = 0;
  w.addObserver(25, [&](const World& ww) {
    // The same pairs, not only as many.
    const PairList touching = bruteForcePairList(ww.particles(), 0.0);
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected, found;
    for (std::size_t s = 0; s < touching.size(); ++s) expected.emplace(touching.first[s], touching.second[s]);
    for (const auto& c : ww.contacts())
      if (!c.wall) found.emplace(std::min(c.i, c.j), std::max(c.i, c.j));
    EXPECT_EQ(found, expected) << "step " << ww.stepCount();
    EXPECT_EQ(ww.touchingPairs(), expected.size()) << "step " << ww.stepCount();
    ++checks;
  });
  w.run(3000);
  EXPECT_EQ(checks, 120);
  EXPECT_GT(w.rebuildCount(), 20);
}

TEST(Physics, StabilityGuardCatchesBlowUpsAndEscapes) {
  World w = stackedPair(kTerr, 0.5 * kR);  // half a radius of overlap: not a DEM state
  w.prepare();
  EXPECT_THROW(w.checkStability(), std::runtime_error);
  World ok = stackedPair(kTerr, 1e-8);
  ok.prepare();
  EXPECT_NO_THROW(ok.checkStability());
  ok.setDomain({-0.01, -0.01}, {0.01, 0.001});  // the upper disk sits at y = 1.75 mm
  EXPECT_THROW(ok.checkStability(), std::runtime_error);
}
