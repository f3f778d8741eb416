// Bit identity: any thread count, straight run against checkpoint-restart, and history that
// survives list rebuilds and re-sorting.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "core/checkpoint.hpp"
#include "core/engine_fingerprint.hpp"
#include "core/state_hash.hpp"
#include "core/world.hpp"
#include "tests/core/fixtures.hpp"

using namespace regolith::core;

namespace {

// A lively scene: 1500 disks thrown about in a box, a compaction plate coming down, re-sorts
// every 700 steps and many list rebuilds.
World scene(const Environment& env) {
  World w = regolith::testing::pouredBox(1500, 0.05, 11, env);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> v(-0.3, 0.3);
  auto& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = v(rng);
    p.vy[i] = v(rng);
    p.w[i] = 100 * v(rng);
  }
  double top = 0;
  for (double y : p.y) top = std::max(top, y);
  w.addWall({.name = "plate", .a = {0, top + 2e-3}, .b = {0.05, top + 2e-3}, .surface = {.friction = 0.5}},
            [](const World&, std::size_t, double t) { return Vec2(0.0, -2.0 * std::min(1.0, t / 2e-3)); });
  w.setSortInterval(700);
  return w;
}

struct Fingerprint {
  std::string hash;
  std::vector<double> wall_values;
  bool operator==(const Fingerprint&) const = default;
};

Fingerprint fingerprint(const World& w) {
  Fingerprint f{hexHash(stateHash(w.particles())), {}};
  for (std::size_t k = 0; k < w.numWalls(); ++k) {
    const Wall& wall = w.wall(k);
    for (double v : {wall.force.x(), wall.force.y(), wall.moment_origin, wall.a.y()}) f.wall_values.push_back(v);
  }
  return f;
}

constexpr std::int64_t kSteps = 5000;

}  // namespace

TEST(Determinism, BitIdenticalForOneTwoThreeAndFourThreads) {
  for (const char* env : {"terrestrial", "lunar"}) {
    std::vector<Fingerprint> prints;
    for (const int threads : {1, 2, 3, 4}) {
      World w = scene(builtinEnvironment(env));
      w.setThreads(threads);
      w.run(kSteps);
      EXPECT_GT(w.rebuildCount(), 10) << "the scene must exercise list rebuilds";
      EXPECT_GT(w.touchingPairs(), 100u);
      prints.push_back(fingerprint(w));
    }
    EXPECT_EQ(prints[0], prints[1]) << env;
    EXPECT_EQ(prints[0], prints[2]) << env;
    EXPECT_EQ(prints[0], prints[3]) << env;
  }
}

// The SIMD disk–disk kernel (the default) and the scalar reference, over rebuilds, re-sorts,
// walls and a moving plate: the same state and wall forces to the bit.
TEST(Determinism, SimdAndScalarKernelsGiveTheSameBits) {
  for (const char* env : {"terrestrial", "lunar"}) {
    std::vector<Fingerprint> prints;
    for (const PairKernel kernel : {PairKernel::Scalar, PairKernel::Simd}) {
      World w = scene(builtinEnvironment(env));
      w.setPairKernel(kernel);
      w.setThreads(2);
      w.run(kSteps);
      EXPECT_GT(w.touchingPairs(), 100u);
      prints.push_back(fingerprint(w));
    }
    EXPECT_EQ(prints[0], prints[1]) << env;
  }
}

TEST(Determinism, CheckpointRestartContinuesBitIdentically) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_test_checkpoint_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "state.h5").string();
  for (const char* env : {"terrestrial", "lunar"}) {
    World straight = scene(builtinEnvironment(env));
    straight.run(kSteps);

    World first = scene(builtinEnvironment(env));
    first.run(2345);  // not a multiple of the re-sort interval
    writeCheckpoint(first, path, {{"run", "test"}});
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

    World resumed = scene(builtinEnvironment(env));
    resumed.setThreads(2);  // and on another thread count
    readCheckpoint(resumed, path);
    EXPECT_EQ(resumed.stepCount(), 2345);
    EXPECT_EQ(readCheckpointAttributes(path).at("run"), "test");
    resumed.run(kSteps - 2345);
    EXPECT_EQ(fingerprint(resumed), fingerprint(straight)) << env;
    EXPECT_EQ(resumed.time(), straight.time());
  }
  std::filesystem::remove_all(dir);
}

TEST(Determinism, CheckpointOfAnotherSceneIsRefused) {
  const auto path = (std::filesystem::temp_directory_path() / ("regolith_test_walls_" + std::to_string(::getpid()) + ".h5")).string();
  World w = scene(builtinEnvironment("terrestrial"));
  w.run(10);
  writeCheckpoint(w, path);
  World other(Material{}, builtinEnvironment("terrestrial"));
  EXPECT_THROW(readCheckpoint(other, path), std::runtime_error);
  EXPECT_THROW(readCheckpoint(other, path + ".missing"), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(Determinism, RollingHistorySurvivesReSortingThatSwapsThePair) {
  // Id 1 on the right is index 0; a spatial re-sort puts id 2 (left) first, so the pair's
  // bodies swap roles mid-run. The rolling spring must carry on regardless.
  const double r = 0.875e-3, omega = 0.02;
  World w(Material{}, builtinEnvironment("lunar"));
  w.particles().add(1, 2 * r - 1e-8, 0.0, r, 2600);
  w.particles().add(2, 0.0, 0.0, r, 2600);
  // A bystander far below sets the grid origin so that a cell boundary falls between the two.
  w.particles().add(3, -0.88e-3, -0.01, r, 2600);
  for (std::size_t i : {0, 1, 2}) {
    w.particles().fixTranslation(i);
    w.particles().fixRotation(i);
  }
  w.particles().w[0] = omega;
  w.particles().w[1] = -omega;
  w.setGravity({0, 0});
  w.setSortInterval(0);
  w.setSkin(1e-5);
  w.setTimeStep(1e-6);
  w.run(50);
  const double after50 = w.particles().tq[0];
  ASSERT_NE(after50, 0.0);
  w.setSortInterval(1);  // re-sort (and rebuild) every step from now on
  w.run(50);
  const auto& p = w.particles();
  const auto index = [&](std::uint32_t id) {
    return static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), id) - p.id.begin());
  };
  ASSERT_LT(index(2), index(1)) << "the re-sort should have swapped the pair's bodies";
  EXPECT_NEAR(p.tq[index(1)], 2.0 * after50, 1e-9 * std::abs(after50));
  EXPECT_NEAR(p.tq[index(2)], -2.0 * after50, 1e-9 * std::abs(after50));
}

TEST(Determinism, ObserversRunAtTheirIntervals) {
  World w = regolith::testing::pouredBox(50, 0.02, 3, builtinEnvironment("terrestrial"));
  std::vector<std::int64_t> seen;
  w.addObserver(7, [&](const World& ww) { seen.push_back(ww.stepCount()); });
  w.run(30);
  EXPECT_EQ(seen, (std::vector<std::int64_t>{7, 14, 21, 28}));
}

// The fingerprint of the binaries that made every committed record (calibration and long runs):
// a change to the stepping's arithmetic, however small (an operation reordered, a contraction, a
// new kernel), fails here. Change it only with the physics, and say so where the records are.
TEST(EngineFingerprint, IsTheOneEveryCommittedRecordWasMadeWith) {
  EXPECT_EQ(hexHash(engineFingerprint()), "7a77342cc49e6708");
}

TEST(EngineFingerprint, IsFixedAndMovesWithEveryPartOfTheLawItStepsThrough) {
  const std::uint64_t f = engineFingerprint();
  EXPECT_EQ(engineFingerprint(), f);  // a pure function of the engine
  // Each of these changes the fingerprint only if the workload reaches the branch it acts in:
  // the sliding cap, the normal dashpot, its clamp against the vdW pull, the rolling spring's
  // increment and its width, the shear spring, the reading of the stiffness, the lever arm, and LAMMPS's readings of the limits.
  const auto with = [](auto set) {
    Material m;
    set(m);
    return m;
  };
  const std::vector<std::pair<const char*, Material>> changed = {
      {"friction", with([](Material& m) { m.friction = 0.9; })},
      {"damping_ratio", with([](Material& m) { m.damping_ratio = 0.3; })},
      {"damping_clamp", with([](Material& m) { m.damping_clamp = false; })},
      {"rolling_kappa", with([](Material& m) { m.rolling_kappa = 1.0; })},
      {"rolling_beta", with([](Material& m) { m.rolling_beta = 1.2; })},
      {"ks", with([](Material& m) { m.ks = 4.0e7; })},
      {"stiffness_is", with([](Material& m) { m.stiffness_is = StiffnessReading::PerBall; })},
      {"lever_arm", with([](Material& m) { m.lever_arm = LeverArm::ContactPoint; })},
      {"lever_arm lammps", with([](Material& m) { m.lever_arm = LeverArm::LammpsGranular; })},
      {"limit_normal", with([](Material& m) { m.limit_normal = LimitNormal::Total; })},
      {"sliding_cap", with([](Material& m) { m.sliding_cap = SlidingCap::SpringAndDashpot; })},
  };
  for (const auto& [what, material] : changed) EXPECT_NE(engineFingerprint(material), f) << what;
}

// A run's own fingerprint: its material in its one environment, so a change to the vdW constants
// of a manifest's environment moves it, and the terrestrial one is not the lunar one.
TEST(EngineFingerprint, OfOneEnvironmentMovesWithItsConstants) {
  const Material m;
  const Environment terrestrial = builtinEnvironment("terrestrial"), lunar = builtinEnvironment("lunar");
  const std::uint64_t t = engineFingerprint(m, terrestrial), l = engineFingerprint(m, lunar);
  EXPECT_EQ(engineFingerprint(m, lunar), l);
  EXPECT_NE(t, l);
  Environment stronger = lunar;
  stronger.hamaker *= 1.1;
  EXPECT_NE(engineFingerprint(m, stronger), l);
  Environment thicker = lunar;
  thicker.layer_thickness *= 1.1;
  EXPECT_NE(engineFingerprint(m, thicker), l);
  Material kappa1;
  kappa1.rolling_kappa = 1.0;
  EXPECT_NE(engineFingerprint(kappa1, terrestrial), t);
  EXPECT_NE(engineFingerprint(m, terrestrial), engineFingerprint(m));  // not the two-environment one
}

// A stiffer or lighter material than Table 1's is stepped at a tenth of its own critical step, so
// its workload stays stable. The disks' kinetic energy comes from the overlaps they start with,
// whose elastic energy is in proportion to K_n: measured, 54 J at Table 1's 7.5e7 N/m, 6.9e3 J
// at 1e10 and 6.9e4 J at 1e11. At Table 1's step of 1 us, 1e10 gave 3.9e4 J and 1e11 1.7e9 J.
TEST(EngineFingerprint, AStiffOrLightMaterialsWorkloadStaysStable) {
  const auto with = [](auto set) {
    Material m;
    set(m);
    return m;
  };
  const std::vector<std::pair<const char*, Material>> materials = {
      {"K_n 1e10", with([](Material& m) { m.kn = 1e10, m.ks = 2.0 / 3.0 * 1e10; })},
      {"K_n 1e11", with([](Material& m) { m.kn = 1e11, m.ks = 2.0 / 3.0 * 1e11; })},
      {"density 10", with([](Material& m) { m.density = 10.0; })},
  };
  for (const char* env : {"terrestrial", "lunar"}) {
    const Environment e = builtinEnvironment(env);
    const double table1 = fingerprintWorkload(Material{}, e).energy().kinetic();
    for (const auto& [what, m] : materials) {
      const double stiffer = m.kn / Material{}.kn;
      EXPECT_LT(fingerprintWorkload(m, e).energy().kinetic(), 1.5 * stiffer * table1) << what << ", " << env;
    }
  }
}
