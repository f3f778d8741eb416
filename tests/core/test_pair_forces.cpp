// The SIMD disk–disk kernel against the scalar reference, lane for lane and bit for bit, on
// random contacts that reach every branch of the law, on every instruction set this machine
// runs (the engine with either kernel: test_determinism.cpp).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "core/pair_forces.hpp"

using namespace regolith::core;

namespace {

// Slots of disjoint disk pairs, each drawn into one of the law's cases.
struct Slots {
  std::vector<double> x, y, r, vx, vy, w;
  std::vector<std::uint32_t> first, second;
  PairConstants constants;
  std::vector<double> h_fs, h_mr;
  std::vector<SlotForces> out;
  std::vector<std::uint8_t> touch;

  PairSlotsView view() {
    return {x.data(), y.data(), r.data(), vx.data(), vy.data(), w.data(), first.data(), second.data(),
            constants.cn.data(), constants.cs.data(), constants.b.data(), constants.kr_kappa.data(),
            constants.cr.data(), h_fs.data(), h_mr.data(), out.data(), touch.data()};
  }
};

Slots randomSlots(const ContactLaw& law, const Material& m, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Slots s;
  s.constants.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double ri = 1.5e-3 + 0.5e-3 * u(rng), rj = 1.5e-3 + 0.5e-3 * u(rng);
    const double angle = 2 * std::numbers::pi * u(rng);
    // A fifth apart (up to 5 % of r_i + r_j), the rest overlapping by up to 1 %.
    const double gap = u(rng) < 0.2 ? 0.05 * u(rng) : -0.01 * u(rng);
    const double dist = (ri + rj) * (1.0 + gap);
    const double xi = 0.5 * u(rng), yi = 0.15 * u(rng);
    s.x.insert(s.x.end(), {xi, xi + dist * std::cos(angle)});
    s.y.insert(s.y.end(), {yi, yi + dist * std::sin(angle)});
    s.r.insert(s.r.end(), {ri, rj});
    // Up to 0.5 m/s, and a tenth of the pairs flying apart at 5 m/s: the dashpot then pulls
    // harder than adhesion and the clamp acts.
    const double burst = u(rng) < 0.1 ? 5.0 : 0.0;
    s.vx.insert(s.vx.end(), {u(rng) - 0.5, u(rng) - 0.5 + burst * std::cos(angle)});
    s.vy.insert(s.vy.end(), {u(rng) - 0.5, u(rng) - 0.5 + burst * std::sin(angle)});
    s.w.insert(s.w.end(), {200 * (u(rng) - 0.5), 200 * (u(rng) - 0.5)});
    s.first.push_back(static_cast<std::uint32_t>(2 * k));
    s.second.push_back(static_cast<std::uint32_t>(2 * k + 1));
    const double mi = m.density * std::numbers::pi * ri * ri, mj = m.density * std::numbers::pi * rj * rj;
    const double rbar = law.commonRadius(ri, rj);
    s.constants.set(k, contactConstants(law, rbar, mi * mj / (mi + mj)));
    // Histories up to twice their caps at 1 % overlap: about half the contacts slide or roll
    // plastically this step.
    const double overlap = 0.01 * (ri + rj);
    s.h_fs.push_back(2.0 * (u(rng) - 0.5) * 2.0 * law.mu * law.kn * overlap);
    s.h_mr.push_back(2.0 * (u(rng) - 0.5) * 2.0 * law.kn * overlap * law.beta * rbar / 6.0);
  }
  s.out.assign(n, SlotForces{-1.0, -1.0, -1.0, -1.0});  // not a kernel's output
  s.touch.assign(n, 7);
  return s;
}

std::vector<std::uint64_t> bits(const Slots& s) {
  std::vector<std::uint64_t> b;
  for (std::size_t k = 0; k < s.h_fs.size(); ++k) {
    for (double v : {s.h_fs[k], s.h_mr[k], s.out[k].fx, s.out[k].fy, s.out[k].ti, s.out[k].tj})
      b.push_back(std::bit_cast<std::uint64_t>(v));
    b.push_back(s.touch[k]);
  }
  return b;
}

// How many slots of a scalar result fall in each case of the law.
struct Cases {
  int apart = 0, sticking = 0, sliding = 0, rolling_plastic = 0, clamped = 0;
};

Cases casesOf(const ContactLaw& law, const Slots& before, const Slots& after) {
  Cases c;
  for (std::size_t k = 0; k < after.touch.size(); ++k) {
    if (!after.touch[k]) {
      ++c.apart;
      continue;
    }
    const std::uint32_t i = before.first[k], j = before.second[k];
    const double dx = before.x[j] - before.x[i], dy = before.y[j] - before.y[i];
    const double dist = std::hypot(dx, dy), overlap = before.r[i] + before.r[j] - dist;
    const double f_elastic = law.kn * overlap, b = before.constants.b[k];
    const bool sliding = std::abs(std::abs(after.h_fs[k]) - law.mu * f_elastic) <= 1e-12 * f_elastic;
    ++(sliding ? c.sliding : c.sticking);
    if (law.rolling && std::abs(std::abs(after.h_mr[k]) - f_elastic * b / 6.0) <= 1e-12 * f_elastic * b) ++c.rolling_plastic;
    const double vn = ((before.vx[j] - before.vx[i]) * dx + (before.vy[j] - before.vy[i]) * dy) / dist;
    const double f_vdw = law.vdw_pressure * b;
    if (f_elastic - f_vdw - before.constants.cn[k] * vn < -f_vdw) ++c.clamped;
  }
  return c;
}

struct LawCase {
  std::string label;
  Material material;
  std::string environment;
  bool rolling = true;
};

std::vector<LawCase> lawCases() {
  std::vector<LawCase> cases;
  for (const char* env : {"terrestrial", "lunar"}) {
    cases.push_back({std::string("Table 1, ") + env, Material{}, env});
    Material damped;
    damped.rolling_damping = 0.3;
    damped.lever_arm = LeverArm::ContactPoint;
    cases.push_back({std::string("rolling dashpot, contact-point arms, ") + env, damped, env});
    Material unclamped;
    unclamped.damping_clamp = false;
    unclamped.common_radius = CommonRadius::Mean;
    cases.push_back({std::string("no clamp, mean radius, ") + env, unclamped, env});
    cases.push_back({std::string("no rolling, ") + env, Material{}, env, false});
  }
  return cases;
}

struct KernelRun {
  const ContactLaw* law;
  Slots* slots;
  double dt;
  std::size_t begin, end;
};

}  // namespace

TEST(PairForces, SimdLanesEqualTheScalarLawBitForBitOnEveryTarget) {
  const std::vector<std::string> targets = simdTargetsAvailable();
  ASSERT_FALSE(targets.empty()) << "the x86-64-v3 build carries at least an AVX2 path";
  constexpr std::size_t kSlots = 4001;  // not a multiple of any vector width: the tail too
  for (const LawCase& lc : lawCases()) {
    ContactLaw law = diskLaw(lc.material, builtinEnvironment(lc.environment));
    law.rolling = lc.rolling;
    for (const double dt : {1e-6, 0.0}) {  // a step, and a read of forces that keeps history
      const Slots start = randomSlots(law, lc.material, kSlots, 42);
      // An unaligned, partial range: slots outside it must stay as they were.
      const std::size_t begin = 3, end = kSlots - 2;
      Slots reference = start;
      PairSlotsView rv = reference.view();
      pairForcesScalar(law, rv, dt, begin, end);

      if (dt > 0) {
        const Cases c = casesOf(law, start, reference);
        EXPECT_GT(c.apart, 400) << lc.label;
        EXPECT_GT(c.sticking, 400) << lc.label;
        EXPECT_GT(c.sliding, 400) << lc.label;
        if (lc.rolling) {
          EXPECT_GT(c.rolling_plastic, 400) << lc.label;
        }
        if (lc.material.damping_clamp) {
          EXPECT_GT(c.clamped, 20) << lc.label;
        }
      }
      EXPECT_EQ(reference.touch[0], 7) << "outside the range";
      EXPECT_EQ(reference.touch[kSlots - 1], 7) << "outside the range";

      for (const std::string& target : targets) {
        Slots lanes = start;
        KernelRun run{&law, &lanes, dt, begin, end};
        withSimdTarget(
            target,
            [](void* p) {
              auto* r = static_cast<KernelRun*>(p);
              PairSlotsView v = r->slots->view();
              pairForcesSimd(*r->law, v, r->dt, r->begin, r->end);
            },
            &run);
        EXPECT_TRUE(bits(lanes) == bits(reference)) << lc.label << ", dt " << dt << ", " << target;
      }
    }
  }
}

TEST(PairForces, ReadingsTheSimdPathDoesNotCarryTakeTheScalarLaw) {
  // LAMMPS's readings (limit_normal = total, sliding_cap = spring_and_dashpot) are not in the
  // SIMD path: asked for SIMD, the loop runs the scalar law, and the reading does act there.
  Material total, both;
  total.limit_normal = LimitNormal::Total;
  both.limit_normal = LimitNormal::Total;
  both.sliding_cap = SlidingCap::SpringAndDashpot;
  for (const Material& m : {total, both}) {
    for (const char* env : {"terrestrial", "lunar"}) {
      const ContactLaw law = diskLaw(m, builtinEnvironment(env));
      const ContactLaw jiang = diskLaw(Material{}, builtinEnvironment(env));
      ASSERT_FALSE(law.simdReads());
      const Slots start = randomSlots(law, m, 1001, 7);
      Slots scalar = start, asked_simd = start, default_law = start;
      PairSlotsView sv = scalar.view(), av = asked_simd.view(), dv = default_law.view();
      pairForcesScalar(law, sv, 1e-6, 0, 1001);
      pairForces(PairKernel::Simd, law, av, 1e-6, 0, 1001);
      pairForces(PairKernel::Simd, jiang, dv, 1e-6, 0, 1001);
      EXPECT_TRUE(bits(asked_simd) == bits(scalar)) << env;
      EXPECT_FALSE(bits(default_law) == bits(scalar)) << env << ": the reading changed nothing";
    }
  }
}

TEST(PairForces, KernelNamesRoundTrip) {
  EXPECT_EQ(pairKernelByName("simd"), PairKernel::Simd);
  EXPECT_EQ(pairKernelByName("scalar"), PairKernel::Scalar);
  EXPECT_EQ(name(PairKernel::Simd), "simd");
  EXPECT_THROW(pairKernelByName("avx"), std::invalid_argument);
  EXPECT_GE(simdLanes(), 4u) << "at least AVX2's four doubles";
  EXPECT_FALSE(simdTarget().empty());
}
