// The specimen (docs/procedures.md §1): the disks drawn for the target void ratio, and the
// multi-layer under-compaction reaching it layer by layer; and the stepping loop every stage
// runs in, as far as its progress reports go.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/world.hpp"
#include "studies/manifest.hpp"
#include "studies/scenario.hpp"
#include "studies/specimen.hpp"

using namespace regolith::core;
using namespace regolith::studies;
namespace fs = std::filesystem;

namespace {

ParamSet specimenParams(const std::string& extra = "", int seed = 1) {
  const std::string text = fmt::format(
      "schema = 1\n[study]\nname = \"specimen\"\nscenario = \"consolidation\"\nroot_seed = 20170101\n"
      "[sweep]\nseed = [{}]\n{}",
      seed, extra);
  return expand(parseManifest(text, "specimen.toml"))[0].params;
}

}  // namespace

TEST(Specimen, DrawsTheDisksOfTheTargetSolidArea) {
  // docs/model.md §6: the paper's bin, 0.5 m x 0.15 m at e = 0.22 with d uniform in [1.5, 2] mm,
  // holds about 25,400 disks: A_s = L H / (1 + e) over the mean disk area pi E[d^2] / 4, with
  // E[d^2] = (a^2 + a b + b^2) / 3.
  const ParamSet p = specimenParams();
  const auto d = drawDiameters(p);
  const double a = 1.5e-3, b = 2.0e-3;
  const double solid = 0.5 * 0.15 / 1.22;
  const double expected_n = solid / (std::numbers::pi / 4 * (a * a + a * b + b * b) / 3);
  EXPECT_NEAR(expected_n, 25386, 1);
  // The count's sd is about CV(d^2) sqrt(N) ~ 16 disks.
  EXPECT_NEAR(static_cast<double>(d.size()), expected_n, 60);
  double area = 0, sum = 0;
  for (double x : d) {
    EXPECT_GE(x, a);
    EXPECT_LE(x, b);
    area += std::numbers::pi / 4 * x * x;
    sum += x;
  }
  // Drawn until the area is reached, and no further.
  EXPECT_GE(area, solid);
  EXPECT_LT(area - std::numbers::pi / 4 * d.back() * d.back(), solid);
  // Uniform: mean 1.75 mm, sd of the mean 0.144 mm / sqrt(N) ~ 1e-6 m.
  EXPECT_NEAR(sum / static_cast<double>(d.size()), 1.75e-3, 4e-6);
  // The replicate's seed alone decides them.
  EXPECT_EQ(drawDiameters(specimenParams()), d);
  EXPECT_NE(drawDiameters(specimenParams("", 2)), d);
}

TEST(Specimen, UnderCompactionTakesEachLayerToItsTargetAndTheWholeToE) {
  // docs/procedures.md §1 on the tests' 6 cm x 3 cm ground (tests/studies/data/small_consolidation.toml:
  // 3 layers, frictionless compaction, since a bin this small jams above e = 0.22 with
  // friction). Layer k is compacted until layers 1..k reach e_k = e (1 + U_k), U_k = U_1
  // ((N - k) / (N - 1))^p: with U_1 = 0.15, p = 1, 0.253, 0.2365, then e = 0.22 itself.
  const ParamSet p = specimenParams(
      "[specimen]\nlength = 0.06\nheight = 0.03\nlayers = 3\ncompaction_friction = 0.0\ncompaction_speed = 0.2\n");
  const fs::path dir = fs::temp_directory_path() / fmt::format("regolith-specimen-{}", ::getpid());
  fs::create_directories(dir);
  JobContext ctx;
  ctx.dir = dir.string();
  const SpecimenReport rep = generateSpecimen(p, ctx);
  fs::remove_all(dir);
  ASSERT_EQ(rep.layer_target.size(), 3u);
  EXPECT_NEAR(rep.layer_target[0], 0.22 * 1.15, 1e-12);
  EXPECT_NEAR(rep.layer_target[1], 0.22 * 1.075, 1e-12);
  EXPECT_NEAR(rep.layer_target[2], 0.22, 1e-12);
  EXPECT_EQ(rep.layers_unsettled, 0);
  EXPECT_EQ(rep.n_particles, static_cast<int>(drawDiameters(p).size()));
  EXPECT_NEAR(rep.void_ratio, 0.22, 1e-4);  // the plate stops at the last layer's height
  // Each strip of the final ground is reported, not held to the +/-0.01 goal: at this size the
  // floor and the plate dominate, and at full size the goal is not met yet (README).
  ASSERT_EQ(rep.layer_void_ratios.size(), 3u);
  for (double e : rep.layer_void_ratios) EXPECT_TRUE(e > 0.15 && e < 0.4) << e;
}

TEST(SteppingLoop, AResumedJobsRateCountsOnlyThisProcesssSteps) {
  // The segments before a resume ran elsewhere, at other loads: 1e15 particle-steps in 1 s
  // there must not read as this process's rate, while the job's total keeps them.
  World w(Material{}, builtinEnvironment("terrestrial"));
  w.particles().add(1, 0.0, 0.0, 1e-3, 2600.0);
  w.particles().add(2, 0.01, 0.0, 1e-3, 2600.0);
  w.setGravity({0, 0});
  w.setTimeStep(1e-6);
  JobContext ctx;
  std::vector<Progress> reports;
  ctx.report = [&](const Progress& p) { reports.push_back(p); };
  SteppingLoop loop(ctx, 100);
  loop.resume({{"loop.particle_steps", "1e15"}, {"loop.wall_seconds", "1"}});
  loop.run(w, 0, 300, false, [](const World&) { return false; }, {}, [](const World&) { return Progress{}; });
  ASSERT_EQ(reports.size(), 3u);
  EXPECT_EQ(reports.back().particle_steps, 1e15 + 2 * 300);
  EXPECT_GT(reports.back().rate, 0.0);
  EXPECT_LT(reports.back().rate, 1e12);  // 600 particle-steps take far longer than 600 ps
  EXPECT_EQ(loop.particleSteps(), 1e15 + 600);
}
