// Consolidation under gravity: the strip stress is the weight above, gravity applied gradually
// loads the floor without the overshoot of a sudden onset, and a run stopped in the middle of
// its ramp, or before its first step, resumes bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <random>

#include "core/checkpoint.hpp"
#include "studies/consolidation.hpp"
#include "studies/manifest.hpp"
#include "studies/measure.hpp"
#include "studies/specimen.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/studies/test_lattice.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;
using namespace regolith::test_support;
namespace fs = std::filesystem;

namespace {

// Consolidates `specimen` with `p` in its own folder dir/name, stopping when `stop` says so.
ConsolidationResult consolidateIn(const fs::path& dir, const std::string& name, const fs::path& specimen,
                                  const ParamSet& p, std::function<bool()> stop) {
  JobContext ctx;
  ctx.dir = (dir / name).string();
  ctx.stop_requested = std::move(stop);
  fs::create_directories(ctx.dir);
  return runConsolidation(p, specimen.string(), ctx);
}

// A 40 x 30 lattice of random radii (0.5-1 mm) as the specimen, written to `dir`, and the
// parameters of a consolidation run on it: `extra` is added to the manifest's
// [consolidation] table.
struct SmallGround {
  fs::path dir = fs::temp_directory_path() / fmt::format("regolith-consolidation-{}", ::getpid());
  Material mat;
  Lattice lattice{.rows = 30, .cols = 40, .shift = 0.2};
  double length = 40 * lattice.pitch + 0.2 * lattice.pitch;

  SmallGround() {
    fs::create_directories(dir);
    World w(mat, builtinEnvironment("terrestrial"));
    // Random radii, so that the settled packing is not layered like its lattice (a layered one
    // biases strip averages by where the strips cut the layers).
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> radius(0.5e-3, 1.0e-3);
    addLattice(w, lattice, mat.density, [&](int, int) { return radius(rng); });
    writeCheckpoint(w, (dir / "specimen.h5").string());
  }
  ~SmallGround() { fs::remove_all(dir); }

  ParamSet params(const std::string& extra) const {
    return expand(parseManifest(fmt::format(R"(schema = 1
[study]
name = "k0"
scenario = "consolidation"
root_seed = 1
[specimen]
length = {}
height = 0.065
[consolidation]
wall_margin = 0.0
strip_height = 0.008
{}
)", length, extra), "k0.toml"))[0].params;
  }

  ConsolidationResult run(const ParamSet& p, const std::string& name,
                          std::function<bool()> stop = [] { return false; }) const {
    return consolidateIn(dir, name, dir / "specimen.h5", p, std::move(stop));
  }
};

// A ground made the real way: the UCM specimen of the runner tests' 6 cm x 3 cm bin
// (tests/studies/data/small_consolidation.toml: three layers, ~600 disks of 1.5-2 mm,
// compacted frictionless), jammed at e = 0.22 like the paper's.
struct CompactedGround {
  fs::path dir = fs::temp_directory_path() / fmt::format("regolith-compacted-{}", ::getpid());
  std::string header = R"(schema = 1
[study]
name = "k0"
scenario = "consolidation"
root_seed = 20170101
[specimen]
length = 0.06
height = 0.03
layers = 3
compaction_friction = 0.0
compaction_speed = 0.2
[consolidation]
wall_margin = 0.01
strip_height = 0.005
min_time = 0.01
)";

  CompactedGround() {
    fs::create_directories(dir / "specimen");
    JobContext ctx;
    ctx.dir = (dir / "specimen").string();
    generateSpecimen(params(""), ctx);
  }
  ~CompactedGround() { fs::remove_all(dir); }

  ParamSet params(const std::string& extra) const {
    return expand(parseManifest(header + extra, "k0.toml"))[0].params;
  }
  ConsolidationResult run(const ParamSet& p, const std::string& name,
                          std::function<bool()> stop = [] { return false; }) const {
    return consolidateIn(dir, name, dir / "specimen" / "specimen.h5", p, std::move(stop));
  }
};

}  // namespace

TEST(Consolidation, AveragedStressIsTheWeightAbove) {
  // Frictionless side walls carry no weight, so across the full width the strip stress
  // sigma_v at a depth must equal the weight of the disks above it per unit length (the
  // paper-size ground needed consolidation.average_time for this: it still rang by ~2 %
  // at equilibrium; this small one does not, so the test checks the stress estimator).
  // The lattice is dropped at once, as this check of the estimator was made (the ramp's own
  // tests are below; a 1 s ramp on this loose lattice only makes it 9x slower).
  const SmallGround ground;
  const ConsolidationResult r = ground.run(ground.params("gravity_ramp_time = 0.0"), "run");
  ASSERT_TRUE(r.equilibrium);
  const Particles q = readCheckpointParticles((ground.dir / "run" / "consolidated.h5").string());
  std::vector<double> depth, weight;
  for (const auto& s : r.profile) {
    double above = 0;  // disks cut by the line count with their area above it
    for (std::size_t i = 0; i < q.size(); ++i)
      above += ground.mat.density * diskAreaInStrip(q.y[i], q.r[i], r.surface_m - s.depth, 1.0);
    depth.push_back(s.depth);
    weight.push_back(above * 9.8 / ground.length);
  }
  ASSERT_GE(r.profile.size(), 4u);
  for (std::size_t k = 0; k < r.profile.size(); ++k)
    EXPECT_NEAR(r.profile[k].sigma_v / weight[k], 1.0, 0.03) << "strip at " << depth[k] << " m";
  EXPECT_NEAR(r.sigma_v_kPa_per_m / (slopeThroughOrigin(depth, weight) / 1e3), 1.0, 0.01);
}

TEST(Consolidation, GravityIsOffWhileTheSpecimenRelaxesThenRisesLinearly) {
  const SmallGround ground;
  const ParamSet p = ground.params("relax_time = 0.1\ngravity_ramp_time = 0.4");
  EXPECT_EQ(consolidationGravityFactor(p, 0.0), 0.0);
  EXPECT_EQ(consolidationGravityFactor(p, 0.0999), 0.0);
  EXPECT_DOUBLE_EQ(consolidationGravityFactor(p, 0.2), 0.25);
  EXPECT_DOUBLE_EQ(consolidationGravityFactor(p, 0.3), 0.5);
  EXPECT_EQ(consolidationGravityFactor(p, 0.5), 1.0);
  EXPECT_EQ(consolidationGravityFactor(p, 7.0), 1.0);
  // Both at 0: the whole of g from the first step, as before either existed.
  const ParamSet at_once = ground.params("gravity_ramp_time = 0.0");
  EXPECT_EQ(consolidationGravityFactor(at_once, 0.0), 1.0);
}

TEST(Consolidation, GravityAtOnceOvershootsTheWeightAndARampDoesNot) {
  // A column loaded at once by its own weight falls onto its floor and, like a damped spring
  // under a step load, carries more than its weight before it settles; loaded over many of
  // its periods it never does. Both settle to the weight (the frictionless sides carry none).
  const CompactedGround ground;
  const ConsolidationResult at_once = ground.run(ground.params("gravity_ramp_time = 0.0"), "at_once");
  const ConsolidationResult ramped = ground.run(ground.params("gravity_ramp_time = 0.05"), "ramped");
  ASSERT_TRUE(at_once.equilibrium);
  ASSERT_TRUE(ramped.equilibrium);
  EXPECT_GT(at_once.peak_floor_load, 1.2);  // 1.51 measured
  EXPECT_LT(ramped.peak_floor_load, 1.03);  // 1.003 measured
  EXPECT_GT(ramped.peak_floor_load, 0.97);
  EXPECT_GE(ramped.settle_time_s, 0.05);  // equilibrium is not declared before g is whole
}

TEST(Consolidation, AResumedRampIsBitIdentical) {
  // Stopped twice while gravity still rises (a check every 2,000 steps of 1.17 us, 2.3 ms:
  // stops at 19 ms and 47 ms of the 5 ms pause and 60 ms ramp): the result and the profile are
  // the straight run's.
  const CompactedGround ground;
  const ParamSet p = ground.params("gravity_ramp_time = 0.06\nrelax_time = 0.005");
  int all_checks = 0;
  const ConsolidationResult straight = ground.run(p, "straight", [&] { return ++all_checks < 0; });
  ASSERT_GT(all_checks, 25);  // the ramp ends at check 28
  for (const int stop_at : {8, 12}) {
    int checks = 0;
    EXPECT_THROW(ground.run(p, "broken", [&] { return ++checks == stop_at; }), Interrupted) << stop_at;
    ASSERT_TRUE(fs::exists(ground.dir / "broken" / "checkpoint.h5"));
  }
  ground.run(p, "broken");
  const JobResult a = readResult((ground.dir / "straight" / "result.json").string());
  const JobResult b = readResult((ground.dir / "broken" / "result.json").string());
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(readCsv((ground.dir / "straight" / "profile.csv").string()).rows,
            readCsv((ground.dir / "broken" / "profile.csv").string()).rows);
  EXPECT_EQ(straight.peak_floor_load, std::stod(b.columns.at("peak_floor_load")));
}

TEST(Consolidation, StoppedBeforeItsFirstStepItResumesBitIdentical) {
  // A Ctrl-C that lands while the job starts (before its first step) checkpoints step 0; the
  // resumed run's first step must take the gravity the straight run's took (the onset's, 0
  // here), not that of the step after.
  const CompactedGround ground;
  for (const char* extra : {"gravity_ramp_time = 0.06", "gravity_ramp_time = 0.06\nrelax_time = 0.005"}) {
    const ParamSet p = ground.params(extra);
    fs::remove_all(ground.dir / "straight");
    fs::remove_all(ground.dir / "broken");
    const ConsolidationResult straight = ground.run(p, "straight");
    EXPECT_THROW(ground.run(p, "broken", [] { return true; }), Interrupted) << extra;
    ASSERT_TRUE(fs::exists(ground.dir / "broken" / "checkpoint.h5"));
    ground.run(p, "broken");
    const JobResult a = readResult((ground.dir / "straight" / "result.json").string());
    const JobResult b = readResult((ground.dir / "broken" / "result.json").string());
    EXPECT_EQ(a.columns, b.columns) << extra;
    EXPECT_EQ(straight.peak_floor_load, std::stod(b.columns.at("peak_floor_load"))) << extra;
  }
}
