// The contact evaluator against docs/model.md's numbers and sign conventions (pure, no engine).
#include <gtest/gtest.h>

#include <cmath>

#include "core/contact_law.hpp"

using namespace regolith::core;

namespace {

const Material kTable1;
const Environment kLunar = builtinEnvironment("lunar");
const Environment kTerrestrial = builtinEnvironment("terrestrial");
constexpr double kR = 0.875e-3;  // equal disks: harmonic common radius = r

ContactKinematics still(double overlap, double m_eff = 3e-3) {
  return {overlap, kR, m_eff, 0.0, 0.0, 0.0};
}

}  // namespace

TEST(ContactLaw, VdwForceAndRollingStiffnessMatchModelTable) {
  const ContactLaw law = diskLaw(kTable1, kLunar);
  // docs/model.md §6: A/(6 pi D^3) = 675.9 Pa; F_v = 0.659 / 0.769 / 0.879 N/m; K_r = 8.09.
  EXPECT_NEAR(law.vdw_pressure, 675.9, 0.05);
  EXPECT_NEAR(law.vdwForce(0.75e-3), 0.659, 0.0005);
  EXPECT_NEAR(law.vdwForce(0.875e-3), 0.769, 0.0005);
  EXPECT_NEAR(law.vdwForce(1.0e-3), 0.879, 0.0005);
  EXPECT_NEAR(law.rollingStiffness(kR), 8.09, 0.005);
  EXPECT_NEAR(law.vdwForce(kR) / law.kn, 1.03e-8, 0.005e-8);
  EXPECT_EQ(diskLaw(kTable1, kTerrestrial).vdw_pressure, 0.0);
}

TEST(ContactLaw, CommonRadiusAndStiffnessReadings) {
  Material m = kTable1;
  const ContactLaw h = diskLaw(m, kTerrestrial);
  EXPECT_DOUBLE_EQ(h.commonRadius(1e-3, 0.5e-3), 2 * 1e-3 * 0.5e-3 / 1.5e-3);
  m.common_radius = commonRadiusByName("mean");
  EXPECT_DOUBLE_EQ(diskLaw(m, kTerrestrial).commonRadius(1e-3, 0.5e-3), 0.75e-3);
  m.stiffness_is = stiffnessReadingByName("per_ball");
  EXPECT_DOUBLE_EQ(diskLaw(m, kTerrestrial).kn, 3.75e7);
  EXPECT_DOUBLE_EQ(diskLaw(m, kTerrestrial).ks, 2.5e7);
  EXPECT_THROW(commonRadiusByName("geometric"), std::invalid_argument);
  EXPECT_THROW(stiffnessReadingByName("ball"), std::invalid_argument);
  EXPECT_THROW(builtinEnvironment("mars"), std::invalid_argument);
}

TEST(ContactLaw, StaticNormalForceIsSpringMinusAdhesion) {
  const ContactLaw law = diskLaw(kTable1, kLunar);
  const double p = 2.0;  // N/m pressing
  const double fv = law.vdwForce(kR);
  ContactHistory h;
  // In equilibrium under P the overlap is (P + F_v)/kn and the net normal force is P.
  const auto f = evaluate(law, still((p + fv) / law.kn), h, 1e-6);
  EXPECT_NEAR(f.fn, p, 1e-12);
  ContactHistory h2;
  EXPECT_NEAR(evaluate(diskLaw(kTable1, kTerrestrial), still(p / law.kn), h2, 1e-6).fn, p, 1e-12);
}

TEST(ContactLaw, NormalDashpotOpposesRelativeNormalMotion) {
  ContactLaw law = diskLaw(kTable1, kTerrestrial);
  const double u = 1e-7, m_eff = 3e-3;
  const double cn = 2 * 0.4 * std::sqrt(m_eff * law.kn);
  ContactHistory h;
  auto k = still(u, m_eff);
  k.vn = -0.01;  // approaching: the dashpot adds compression
  EXPECT_NEAR(evaluate(law, k, h, 0).fn, law.kn * u + cn * 0.01, 1e-9);
  k.vn = 0.001;  // separating slowly: it subtracts
  EXPECT_NEAR(evaluate(law, k, h, 0).fn, law.kn * u - cn * 0.001, 1e-9);
}

TEST(ContactLaw, ClampKeepsNetAttractionAtMostVdw) {
  for (const auto& env : {kTerrestrial, kLunar}) {
    ContactLaw law = diskLaw(kTable1, env);
    ContactHistory h;
    auto k = still(1e-9);
    k.vn = 10.0;  // fast separation: the raw dashpot would pull hard
    const double fv = law.vdwForce(kR);
    EXPECT_DOUBLE_EQ(evaluate(law, k, h, 0).fn, -fv) << env.name;
    law.clamp = false;
    EXPECT_LT(evaluate(law, k, h, 0).fn, -fv - 1.0) << env.name;
  }
}

TEST(ContactLaw, TangentialSpringOpposesSlipAndIsCappedByOverlap) {
  for (const auto& env : {kTerrestrial, kLunar}) {
    const ContactLaw law = diskLaw(kTable1, env);
    const double u = 2e-8, dt = 1e-6;
    ContactHistory h;
    auto k = still(u);
    k.vt = 1e-4;  // j's contact point moves along +t relative to i
    const auto f1 = evaluate(law, k, h, dt);
    EXPECT_DOUBLE_EQ(h.fs, -law.ks * 1e-4 * dt);
    EXPECT_FALSE(f1.sliding);
    // The shear dashpot acts while sticking, in the same sense.
    EXPECT_NEAR(f1.fs, h.fs - 2 * 0.4 * std::sqrt(k.m_eff * law.ks) * k.vt, 1e-15);
    // Push far past the limit: the spring sits on mu kn u_n and the dashpot is off.
    k.vt = 10.0;
    const auto f2 = evaluate(law, k, h, dt);
    EXPECT_TRUE(f2.sliding);
    EXPECT_DOUBLE_EQ(f2.fs, -law.mu * law.kn * u);
    EXPECT_DOUBLE_EQ(h.fs, -law.mu * law.kn * u);
  }
}

TEST(ContactLaw, LimitsScaleWithTheTotalNormalForceInLammpsReading) {
  // limit_normal = total: the sliding and rolling limits scale with spring + dashpot after the
  // clamp (LAMMPS's Fncrit), so an approaching contact is stronger and a separating one weaker.
  for (const auto& env : {kTerrestrial, kLunar}) {
    Material m = kTable1;
    m.limit_normal = LimitNormal::Total;
    const ContactLaw law = diskLaw(m, env), elastic = diskLaw(kTable1, env);
    EXPECT_TRUE(law.limit_on_total_normal);
    EXPECT_FALSE(elastic.limit_on_total_normal);
    const double u = 2e-8, m_eff = 3e-3, dt = 1e-6;
    const double cn = 2 * 0.4 * std::sqrt(m_eff * law.kn);
    for (const double vn : {-0.01, 0.002}) {
      auto k = still(u, m_eff);
      k.vn = vn;
      k.vt = 10.0;   // far past the Coulomb limit
      k.dw = 1e4;    // far past the rolling limit
      const double total = law.kn * u - cn * vn;  // F_n + F_v, above 0 here
      ContactHistory h, he;
      const auto f = evaluate(law, k, h, dt);
      EXPECT_TRUE(f.sliding);
      EXPECT_NEAR(f.fs, -law.mu * total, 1e-12 * law.mu * total) << env.name << " vn " << vn;
      EXPECT_NEAR(f.mr, total * law.beta * kR / 6.0, 1e-12 * total * kR) << env.name;
      const auto fe = evaluate(elastic, k, he, dt);  // the default: kn u_n whatever the dashpot
      EXPECT_DOUBLE_EQ(fe.fs, -elastic.mu * elastic.kn * u);
      EXPECT_DOUBLE_EQ(fe.mr, elastic.kn * u * elastic.beta * kR / 6.0);
    }
    // Separating fast, the clamp holds F_n at -F_v: nothing is left to resist sliding.
    auto k = still(1e-9, m_eff);
    k.vn = 10.0;
    k.vt = 1.0;
    ContactHistory h;
    EXPECT_EQ(evaluate(law, k, h, dt).fs, 0.0) << env.name;
  }
}

TEST(ContactLaw, SpringAndDashpotTogetherSitOnTheLimitInLammpsReading) {
  // sliding_cap = spring_and_dashpot: |spring - c_s v_t| is capped at mu F, the spring set back
  // so that the sum sits there (LAMMPS's linear_history). The default caps the spring alone, so
  // a sticking contact whose dashpot pushes the sum past the limit carries more than mu F.
  Material m = kTable1;
  m.sliding_cap = SlidingCap::SpringAndDashpot;
  const ContactLaw law = diskLaw(m, kTerrestrial), spring = diskLaw(kTable1, kTerrestrial);
  const double u = 2e-8, m_eff = 3e-3, dt = 1e-7;
  const double cs = 2 * 0.4 * std::sqrt(m_eff * law.ks);
  const double limit = law.mu * law.kn * u;  // 1.5 N
  auto k = still(u, m_eff);
  k.vt = 0.5 * limit / cs;  // the dashpot alone is half the limit; the spring grows by ks vt dt
  ContactHistory h{-0.8 * limit, 0.0}, hs = h;
  // The default: the spring (-0.8 limit - ks vt dt) is under the limit, the sum is not.
  const auto fs = evaluate(spring, k, hs, dt);
  const double spring_now = -0.8 * limit - law.ks * k.vt * dt;
  EXPECT_FALSE(fs.sliding);
  EXPECT_DOUBLE_EQ(hs.fs, spring_now);
  EXPECT_DOUBLE_EQ(fs.fs, spring_now - cs * k.vt);
  EXPECT_GT(std::abs(fs.fs), 1.2 * limit);
  // LAMMPS's reading: the sum sits on the limit, the spring is what is left beside the dashpot.
  const auto fl = evaluate(law, k, h, dt);
  EXPECT_TRUE(fl.sliding);
  EXPECT_DOUBLE_EQ(fl.fs, -limit);
  EXPECT_DOUBLE_EQ(h.fs, -limit + cs * k.vt);
  // Under the limit both readings are the same spring and dashpot, to the bit.
  k.vt = 1e-3;
  ContactHistory a, b;
  const auto ga = evaluate(law, k, a, dt), gb = evaluate(spring, k, b, dt);
  EXPECT_FALSE(ga.sliding);
  EXPECT_EQ(ga.fs, gb.fs);
  EXPECT_EQ(a.fs, b.fs);
  // A spring at rest gives no sliding force (as LAMMPS's rescale of a zero history).
  k.vt = 1e3;
  ContactHistory rest;
  EXPECT_EQ(evaluate(law, k, rest, 0.0).fs, 0.0);
}

TEST(ContactLaw, ReadingsAreNamedAsTheManifestWritesThem) {
  for (const auto l : {LimitNormal::Elastic, LimitNormal::Total}) EXPECT_EQ(limitNormalByName(name(l)), l);
  for (const auto c : {SlidingCap::Spring, SlidingCap::SpringAndDashpot}) EXPECT_EQ(slidingCapByName(name(c)), c);
  EXPECT_THROW(limitNormalByName("spring"), std::invalid_argument);
  EXPECT_THROW(slidingCapByName("total"), std::invalid_argument);
  for (const auto a : {LeverArm::Radius, LeverArm::ContactPoint, LeverArm::LammpsGranular})
    EXPECT_EQ(leverArmByName(name(a)), a);
  for (const auto c : {CommonRadius::Harmonic, CommonRadius::Mean}) EXPECT_EQ(commonRadiusByName(name(c)), c);
  for (const auto r : {StiffnessReading::Contact, StiffnessReading::PerBall}) EXPECT_EQ(stiffnessReadingByName(name(r)), r);
  // The error names the key, the value and the choices.
  try {
    leverArmByName("rim");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown lever_arm 'rim' (radius | contact_point | lammps_granular)");
  }
  EXPECT_TRUE(diskLaw(kTable1, kLunar).simdReads());
  Material m = kTable1;
  m.sliding_cap = SlidingCap::SpringAndDashpot;
  EXPECT_FALSE(diskLaw(m, kLunar).simdReads());
  EXPECT_FALSE(wallLaw(m, kLunar, WallSurface{0.5, false, false}).simdReads());
  // Arms that differ for the velocity and the torque take the scalar law too.
  Material lammps = kTable1;
  lammps.lever_arm = LeverArm::LammpsGranular;
  EXPECT_FALSE(diskLaw(lammps, kLunar).simdReads());
  lammps.lever_arm = LeverArm::ContactPoint;
  EXPECT_TRUE(diskLaw(lammps, kLunar).simdReads());
}

TEST(ContactLaw, SlidingStrengthGrowsWithAdhesion) {
  // Under the same pressing force P, the vacuum contact resists mu (P + F_v), not mu P.
  const double p = 0.5;
  const ContactLaw lunar = diskLaw(kTable1, kLunar), terr = diskLaw(kTable1, kTerrestrial);
  const double fv = lunar.vdwForce(kR);
  ContactHistory hl, ht;
  auto kl = still((p + fv) / lunar.kn), kt = still(p / terr.kn);
  kl.vt = kt.vt = 100.0;
  EXPECT_NEAR(std::abs(evaluate(lunar, kl, hl, 1e-6).fs), 1.0 * (p + fv), 1e-12);
  EXPECT_NEAR(std::abs(evaluate(terr, kt, ht, 1e-6).fs), 1.0 * p, 1e-12);
}

TEST(ContactLaw, RollingMomentOpposesRelativeRotationAndCapsAtKnUB6) {
  for (const double kappa : {0.5, 1.0}) {
    Material m = kTable1;
    m.rolling_kappa = kappa;
    const ContactLaw law = diskLaw(m, kLunar);
    const double u = 3e-8, dt = 1e-6, dw = 0.2;
    ContactHistory h;
    auto k = still(u);
    k.dw = dw;  // i turns faster than j: i gets -mr < 0, j gets +mr > 0
    const auto f = evaluate(law, k, h, dt);
    const double kr = law.rollingStiffness(kR);
    EXPECT_DOUBLE_EQ(f.mr, kr * kappa * dw * dt);
    EXPECT_GT(f.mr, 0.0);
    k.dw = 1e4;  // far beyond the elastic range
    const auto g = evaluate(law, k, h, dt);
    EXPECT_DOUBLE_EQ(g.mr, law.kn * u * law.beta * kR / 6.0);
  }
}

TEST(ContactLaw, RollingDashpotIsOffByDefault) {
  Material m = kTable1;
  ContactHistory h1, h2;
  auto k = still(3e-8);
  k.dw = 0.1;
  const double plain = evaluate(diskLaw(m, kTerrestrial), k, h1, 0.0).mr;
  EXPECT_EQ(plain, 0.0);  // dt = 0: no spring increment, no dashpot
  m.rolling_damping = 0.3;
  EXPECT_GT(evaluate(diskLaw(m, kTerrestrial), k, h2, 0.0).mr, 0.0);
}

TEST(ContactLaw, WallLawTakesPerWallSwitches) {
  const ContactLaw w = wallLaw(kTable1, kLunar, {.friction = 0.5, .rolling = false, .vdw = false});
  EXPECT_EQ(w.mu, 0.5);
  EXPECT_FALSE(w.rolling);
  EXPECT_EQ(w.vdw_pressure, 0.0);
  const ContactLaw v = wallLaw(kTable1, kLunar, {.friction = 0.5, .rolling = true, .vdw = true});
  EXPECT_GT(v.vdw_pressure, 0.0);
  EXPECT_TRUE(v.rolling);
}

// The engine works these out once per contact; each must be docs/model.md's value.
TEST(ContactLaw, ContactConstantsAreTheDashpotsWidthAndRollingStiffness) {
  Material m = kTable1;
  m.rolling_damping = 0.3;
  const ContactLaw law = diskLaw(m, kTerrestrial);
  const double m_eff = 3e-3, rbar = kR;
  const ContactConstants c = contactConstants(law, rbar, m_eff);
  const double b = m.rolling_beta * rbar;
  const double kr = m.kn * b * b / 12.0;
  EXPECT_NEAR(c.cn, 2.0 * m.damping_ratio * std::sqrt(m.kn * m_eff), 1e-12 * c.cn);
  EXPECT_NEAR(c.cs, 2.0 * m.shear_damping_ratio * std::sqrt(m.ks * m_eff), 1e-12 * c.cs);
  EXPECT_NEAR(c.b, b, 1e-15);
  EXPECT_NEAR(c.kr_kappa, kr * m.rolling_kappa, 1e-12 * c.kr_kappa);
  EXPECT_NEAR(c.cr, 2.0 * 0.3 * std::sqrt(0.5 * m_eff * rbar * rbar * kr), 1e-12 * c.cr);
  // Evaluating with them is evaluating from rbar and m_eff, to the bit.
  ContactKinematics k{2e-7, rbar, m_eff, -1e-3, 2e-3, 0.5};
  ContactHistory h1{1e-3, 1e-7}, h2 = h1;
  const ContactForces a = evaluate(law, k, h1, 1e-6);
  const ContactForces d = evaluate(law, {k.overlap, 0.0, 0.0, k.vn, k.vt, k.dw}, c, h2, 1e-6);
  EXPECT_EQ(a.fn, d.fn);
  EXPECT_EQ(a.fs, d.fs);
  EXPECT_EQ(a.mr, d.mr);
  EXPECT_EQ(h1.fs, h2.fs);
  EXPECT_EQ(h1.mr, h2.mr);
}
