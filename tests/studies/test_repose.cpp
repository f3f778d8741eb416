// The angle of repose: the fit on synthetic heaps of known slope, the gate's speed and the
// slump's progress, and slumps of a small ground (a face that stands, resume, damping).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <tuple>

#include "core/checkpoint.hpp"
#include "studies/consolidation.hpp"
#include "studies/manifest.hpp"
#include "studies/repose.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/studies/test_lattice.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;
using namespace regolith::test_support;
namespace fs = std::filesystem;

TEST(Repose, FitReturnsTheSlopeOfASyntheticHeap) {
  // A plateau at 0.2 m up to x = 0.05, a straight slope of 31.25 degrees down to the floor, a
  // flat run-out; bins of 3.5 mm with a +-0.5 mm roughness.
  const double theta = 31.25 * std::numbers::pi / 180.0, top = 0.2, x_crest = 0.05;
  std::vector<SurfacePoint> profile;
  for (int i = 0; i < 300; ++i) {
    const double x = 0.00175 + 0.0035 * i;
    const double y = std::max(0.0, x < x_crest ? top : top - (x - x_crest) * std::tan(theta));
    profile.push_back({x, y + (y > 0 ? 0.0005 * ((i % 3) - 1) : 0.0)});
  }
  const ReposeFit f = fitReposeAngle(profile, 0.00175, 0.15);
  EXPECT_NEAR(f.angle_deg, 31.25, 0.3);
  EXPECT_GT(f.r2, 0.999);
  EXPECT_GT(f.points, 40);
  // The crest and toe are left out: the fitted stretch lies strictly inside the slope.
  const double x_toe = x_crest + top / std::tan(theta);
  EXPECT_GT(f.x0, x_crest + 0.1 * (x_toe - x_crest));
  EXPECT_LT(f.x1, x_toe - 0.1 * (x_toe - x_crest));
  // Another angle, no roughness: exact.
  std::vector<SurfacePoint> steep;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.001 * i;
    steep.push_back({x, std::max(0.0, 0.1 - x * std::tan(50 * std::numbers::pi / 180.0))});
  }
  EXPECT_NEAR(fitReposeAngle(steep, 0.001, 0.15).angle_deg, 50.0, 1e-9);
  // Too few points: no angle.
  EXPECT_TRUE(std::isnan(fitReposeAngle({{0, 1}, {1, 0}}, 0.1, 0.15).angle_deg));
}

TEST(Repose, GateSpeedFollowsTheFroudeNumberAtEveryGravity) {
  auto params = [](const std::string& repose) {
    return expand(parseManifest("schema = 1\n[study]\nname = \"r\"\nscenario = \"repose\"\nroot_seed = 1\n"
                                "[specimen]\nheight = 0.2\n[repose]\n" + repose, "r.toml"))[0].params;
  };
  // A set speed is the speed at every g.
  EXPECT_DOUBLE_EQ(gateLiftSpeed(params("lift_speed = 0.05\n"), 9.8 / 6), 0.05);
  // Fr = v / sqrt(g H): 0.05 m/s at 1 g in a 0.2 m box is Fr = 0.0357; at 5 g the same Fr
  // lifts sqrt(5) times faster, and lift_froude overrides lift_speed.
  const double fr = 0.05 / std::sqrt(9.8 * 0.2);
  const ParamSet p = params(fmt::format("lift_speed = 1.0\nlift_froude = {:.17g}\n", fr));
  EXPECT_NEAR(gateLiftSpeed(p, 9.8), 0.05, 1e-15);
  EXPECT_NEAR(gateLiftSpeed(p, 5 * 9.8), 0.05 * std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(gateLiftSpeed(p, 9.8 / 6), 0.05 / std::sqrt(6.0), 1e-15);
}

TEST(Repose, SlumpProgressFollowsTheGateOverTheFallingHeap) {
  // Early on the heap still fills the box: the gate's height over it is the clock's share.
  EXPECT_DOUBLE_EQ(slumpProgress(0.10, 0.02, 0.20), 0.10);
  // The heap has drained to 0.12 m while the gate rose 0.09 m of its 0.20 m lift: 3/4 done, not
  // the clock's 0.45 (the slump ends when the gate clears the top, not when it has risen H).
  EXPECT_DOUBLE_EQ(slumpProgress(0.45, 0.09, 0.12), 0.75);
  // Cleared and settling, or past the expected time: 0.99 until the run says it is done.
  EXPECT_DOUBLE_EQ(slumpProgress(0.60, 0.13, 0.12), 0.99);
  EXPECT_DOUBLE_EQ(slumpProgress(1.30, 0.05, 0.12), 0.99);
  // A gate removed at once: the clock alone.
  EXPECT_DOUBLE_EQ(slumpProgress(0.30, 0.0, 0.0), 0.30);
}

TEST(Repose, AFaceStoodWhenNoDiskLeftTheBox) {
  // repose-lunar at 1/6 g: the disks 1.1, 4.1 and 0.5 um past the gate (seed 3's fit found 3
  // points on the top's edge, which the run-out alone does not mistake for a slope).
  EXPECT_TRUE(reposeFaceStood(1.06e-6, 1.5e-3));
  EXPECT_TRUE(reposeFaceStood(0.5e-6, 1.5e-3));
  // Disks ran out past the gate by a diameter or more: a slump, fitted or not.
  EXPECT_FALSE(reposeFaceStood(2.0e-3, 1.5e-3));
  EXPECT_FALSE(reposeFaceStood(1.5e-3, 1.5e-3));
  EXPECT_FALSE(reposeFaceStood(std::nan(""), 1.5e-3));  // a record without a run-out
}

TEST(Repose, SlumpDampingIsTheSweptValueElseTheMaterials) {
  EXPECT_EQ(slumpDampingRatio(0.2, 0.4), 0.2);
  EXPECT_EQ(slumpDampingRatio(0.0, 0.4), 0.0);  // undamped is a value, not "unset"
  EXPECT_EQ(slumpDampingRatio(-1.0, 0.4), 0.4);  // the default: the material's
}

TEST(Repose, SlumpIsExpectedToLastUntilTheGateHasRisenTheBoxHeight) {
  auto params = [](const std::string& run, const std::string& repose) {
    return expand(parseManifest("schema = 1\n[study]\nname = \"r\"\nscenario = \"repose\"\nroot_seed = 1\n"
                                "[sweep]\ngravity = [" + run + "]\n[specimen]\nheight = 0.2\n[repose]\n" + repose,
                                "r.toml"))[0].params;
  };
  // Fr 0.018 in a 0.2 m box: v = 0.018 sqrt(9.8 x 0.2) at 1 g, sqrt(5) times that at 5 g.
  const std::string fr = "lift_froude = 0.018\nmax_time = 30.0\n";
  const double v1 = 0.018 * std::sqrt(9.8 * 0.2);
  EXPECT_NEAR(slumpDuration(params("1.0", fr)), 0.2 / v1, 1e-12);  // 7.94 s; its runs settled at 5.9-6.1 s
  EXPECT_NEAR(slumpDuration(params("5.0", fr)), 0.2 / (v1 * std::sqrt(5.0)), 1e-12);
  // Bounded by max_time (a gate too slow for it) and min_time (one too fast); a gate removed at
  // once is counted to max_time.
  EXPECT_DOUBLE_EQ(slumpDuration(params("1.0", "lift_speed = 0.001\nmax_time = 30.0\n")), 30.0);
  EXPECT_DOUBLE_EQ(slumpDuration(params("1.0", "lift_speed = 100.0\nmin_time = 0.5\n")), 0.5);
  EXPECT_DOUBLE_EQ(slumpDuration(params("1.0", "lift_speed = 0.0\nmax_time = 12.0\n")), 12.0);
  // The work estimate follows it: at one Froude number a 5 g slump is sqrt(5) times shorter.
  const double w1 = estimateJobWork(params("1.0", fr), "repose").run;
  const double w5 = estimateJobWork(params("5.0", fr), "repose").run;
  EXPECT_NEAR(w1 / w5, std::sqrt(5.0), 1e-9);
}

namespace {

// ~170 disks on a lattice in a 2 cm x 4 cm box, consolidated at 5 g under the given manifest
// lines, in a fresh temporary folder; each slump() runs a repose job on that one ground.
struct SmallSlump {
  fs::path dir = fs::temp_directory_path() / fmt::format("regolith-repose-{}", ::getpid());
  double length = 0;
  std::string header;
  int jobs = 0;

  explicit SmallSlump(const std::string& repose_lines) {
    fs::remove_all(dir);
    fs::create_directories(dir / "ground");
    Material mat;
    World w(mat, builtinEnvironment("terrestrial"));
    const Lattice lattice{.rows = 19, .cols = 9};
    length = 9 * lattice.pitch + 0.1 * lattice.pitch;
    addLattice(w, lattice, mat.density);
    addBin(w, length, 0.05, 1.0, 0.0);
    writeCheckpoint(w, (dir / "specimen.h5").string());
    header = fmt::format(R"(schema = 1
[study]
name = "slump"
scenario = "repose"
root_seed = 1
[sweep]
gravity = [5.0]
[specimen]
length = {}
height = 0.04
[consolidation]
wall_margin = 0.0
)", length);
    JobContext ground;
    ground.dir = (dir / "ground").string();
    runConsolidation(params(repose_lines), (dir / "specimen.h5").string(), ground);
  }
  ~SmallSlump() { fs::remove_all(dir); }

  ParamSet params(const std::string& lines) const {
    return expand(parseManifest(header + lines, "slump.toml"))[0].params;
  }
  // Runs the slump in its own folder; returns that folder.
  fs::path slump(const ParamSet& p) {
    const fs::path run = newRun();
    slumpIn(run, p);
    return run;
  }
  fs::path newRun() { return dir / fmt::format("run{}", jobs++); }
  // Runs (or resumes from its checkpoint) the slump in `run`, stopping where `stop` says.
  void slumpIn(const fs::path& run, const ParamSet& p, std::function<bool()> stop = [] { return false; }) const {
    JobContext ctx;
    ctx.dir = run.string();
    ctx.stop_requested = std::move(stop);
    fs::create_directories(ctx.dir);
    runRepose(p, (dir / "ground" / "consolidated.h5").string(), ctx);
  }
};

// Positions and spins of a slump's final state, bit for bit.
std::vector<double> finalState(const fs::path& run) {
  const Particles q = readCheckpointParticles((run / "final.h5").string());
  std::vector<double> s;
  for (std::size_t i = 0; i < q.size(); ++i) s.insert(s.end(), {q.x[i], q.y[i], q.theta[i]});
  return s;
}

}  // namespace

TEST(Repose, LiftedGateSettlesOnlyOnceItHasClearedTheHeap) {
  // At 5 g the gate lifted at 0.1 m/s: the drain under the gate is slow enough to pass the
  // kinetic limit while the gate still holds the heap; the slump may only end once the
  // gate's lower end is above the top disk.
  const double lift = 0.1;
  const std::string lines = fmt::format("[repose]\nlift_speed = {}\nmin_time = 0.0\n", lift);
  SmallSlump box(lines);
  const fs::path run = box.slump(box.params(lines));
  const JobResult r = readResult((run / "result.json").string());
  ASSERT_EQ(r.columns.at("settled"), "true");
  const Particles q = readCheckpointParticles((run / "final.h5").string());
  double top = 0;
  for (std::size_t i = 0; i < q.size(); ++i) top = std::max(top, q.y[i] + q.r[i]);
  // The gate's lower end started on the floor.
  EXPECT_GT(lift * std::stod(r.columns.at("settle_time_s")), top);
  EXPECT_GT(std::stod(r.columns.at("repose_angle_deg")), 5.0);
  EXPECT_LT(std::stod(r.columns.at("repose_angle_deg")), 60.0);
}

TEST(Repose, AJobWhoseFaceStoodWritesNoAngle) {
  // Stopped 0.1 ms after the gate went, before any disk has left the box: the face stands, so
  // the job gives no angle and no fitted point, whatever the top's edge would fit to.
  const std::string lines = "[repose]\nmin_time = 0.0\nmax_time = 1e-4\n";
  SmallSlump box(lines);
  const fs::path run = box.slump(box.params(lines));
  const JobResult r = readResult((run / "result.json").string());
  ASSERT_LT(std::stod(r.columns.at("runout_m")), 1.5e-3);
  EXPECT_EQ(r.columns.at("repose_angle_deg"), "nan");
  EXPECT_EQ(r.columns.at("fit_points"), "0");
  const CsvTable surface = readCsv((run / "surface.csv").string());
  ASSERT_FALSE(surface.rows.empty());
  for (const auto& row : surface.rows) EXPECT_EQ(row.back(), "0");
}

TEST(Repose, AResumedSlumpIsBitIdentical) {
  // The calibration's slumps are stopped and resumed across sessions: one stopped before its
  // first step, again while the gate rises (0.5 m/s), and again once it has cleared the heap,
  // ends where the straight one does, bit for bit.
  const std::string lines = "[repose]\nmax_time = 0.15\nlift_speed = 0.5\n";
  SmallSlump box(lines);
  const ParamSet p = box.params(lines);
  const fs::path straight = box.newRun();
  int all_checks = 0;  // one per 2,000 steps: the gate clears the 4 cm heap at check ~34
  box.slumpIn(straight, p, [&] { return ++all_checks < 0; });
  ASSERT_GT(all_checks, 50);
  const fs::path broken = box.newRun();
  for (const int stop_at : {1, 10, 40}) {  // checks 1, 10 and 49 of the straight run
    int checks = 0;
    EXPECT_THROW(box.slumpIn(broken, p, [&] { return ++checks == stop_at; }), Interrupted) << stop_at;
    ASSERT_TRUE(fs::exists(broken / "checkpoint.h5"));
    ASSERT_FALSE(fs::exists(broken / "result.json"));
  }
  box.slumpIn(broken, p);
  EXPECT_EQ(finalState(broken), finalState(straight));
  EXPECT_EQ(readCsv((broken / "surface.csv").string()).rows, readCsv((straight / "surface.csv").string()).rows);
  const JobResult a = readResult((straight / "result.json").string()), b = readResult((broken / "result.json").string());
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.particle_steps, b.particle_steps);
}

TEST(Repose, SlumpDampingActsOnTheSlumpAloneOnOnePacking) {
  // The first 0.15 s of a slump, gate removed at once, on one ground made with xi_n = 0.4.
  const std::string slump = "[repose]\nmax_time = 0.15\n";
  SmallSlump box(slump);
  const ParamSet material = box.params(slump);
  const ParamSet same = box.params(slump + "damping_ratio = 0.4\n");
  const ParamSet low = box.params(slump + "damping_ratio = 0.05\n");
  const ParamSet low_material = box.params("[material]\ndamping_ratio = 0.05\n" + slump);
  // The slump's own ratio leaves the packing alone; the material's makes another.
  EXPECT_EQ(stageKey(low, Stage::Consolidation), stageKey(material, Stage::Consolidation));
  EXPECT_NE(stageKey(low_material, Stage::Consolidation), stageKey(material, Stage::Consolidation));
  const auto base = finalState(box.slump(material));
  // At the material's value: the same slump, bit for bit.
  EXPECT_EQ(finalState(box.slump(same)), base);
  // Lower: another slump, and the very one a material of that ratio slumps on this ground.
  const auto lowered = finalState(box.slump(low));
  EXPECT_NE(lowered, base);
  EXPECT_EQ(finalState(box.slump(low_material)), lowered);
}

TEST(Repose, DampingScopeNormalAndShearSetsBothDashpotsOfTheSlumpAlone) {
  // Table 1 has one viscous damping ratio for both dashpots: with repose.damping_scope =
  // "normal_and_shear" the slump's ratio replaces xi_s as well as xi_n, still on the ground
  // made with the material's. The first 0.15 s of a slump, as above.
  const std::string slump = "[repose]\nmax_time = 0.15\n";
  const std::string both = "damping_scope = \"normal_and_shear\"\n";
  SmallSlump box(slump);
  const ParamSet material = box.params(slump);
  const ParamSet low = box.params(slump + "damping_ratio = 0.05\n");
  const ParamSet low_both = box.params(slump + "damping_ratio = 0.05\n" + both);
  EXPECT_EQ(getReal(slumpParameters(low), "material.shear_damping_ratio"), 0.4);
  EXPECT_EQ(getReal(slumpParameters(low_both), "material.damping_ratio"), 0.05);
  EXPECT_EQ(getReal(slumpParameters(low_both), "material.shear_damping_ratio"), 0.05);
  EXPECT_EQ(getReal(slumpParameters(box.params(slump + both)), "material.shear_damping_ratio"), 0.4);
  // The packing is the material's whatever the scope; the run is another.
  EXPECT_EQ(stageKey(low_both, Stage::Consolidation), stageKey(material, Stage::Consolidation));
  EXPECT_NE(expand(parseManifest(box.header + slump + "damping_ratio = 0.05\n" + both, "s.toml"))[0].id,
            expand(parseManifest(box.header + slump + "damping_ratio = 0.05\n", "s.toml"))[0].id);
  // At the material's ratio (0.4 for both): the same slump, bit for bit.
  const auto base = finalState(box.slump(material));
  EXPECT_EQ(finalState(box.slump(box.params(slump + "damping_ratio = 0.4\n" + both))), base);
  // Lower: another slump than the normal dashpot's alone, and the very one that a material with
  // both ratios lowered slumps on this ground.
  const auto lowered_both = finalState(box.slump(low_both));
  EXPECT_NE(lowered_both, finalState(box.slump(low)));
  const ParamSet low_material =
      box.params("[material]\ndamping_ratio = 0.05\nshear_damping_ratio = 0.05\n" + slump);
  EXPECT_EQ(finalState(box.slump(low_material)), lowered_both);
}
