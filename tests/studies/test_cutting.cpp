// The cutting test: blade force against the contacts it touches, moments about two points,
// kinematics, W as the integral of the recorded F_x, resume bit identity, and the snapshots
// read back with VTK's own readers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "checkpoint.hpp"
#include "consolidation.hpp"
#include "cutting.hpp"
#include "manifest.hpp"
#include "results.hpp"
#include "test_lattice.hpp"

using namespace regolith;
using namespace regolith::test_support;
namespace fs = std::filesystem;


TEST(Blade, ForceOnPinnedDisksEqualsItsContactsAndTheSprings) {
  // No gravity: two disks at heights y1, y2, each held between the blade (x = 0, moving +x)
  // and a fixed wall at x = 2r. The blade advances by delta and stops; at rest each disk's two
  // contacts in series carry F = kn delta / 2, the blade's force is the sum of its contact
  // records (2 F), the fixed wall feels the opposite, and the moment about the tip is
  // F (y1 + y2). (A longer row would buckle: a compressed chain is unstable.)
  Material m;
  World w(m, builtinEnvironment("terrestrial"));
  w.setGravity({0, 0});
  const double r = 1e-3, y1 = 0.005, y2 = 0.015, delta = 2e-6;
  w.particles().add(1, r, y1, r, m.density);
  w.particles().add(2, r, y2, r, m.density);
  const double v = 0.01, ta = 0.0;
  const double t_stop = delta / v;
  const std::size_t blade = w.addWall({.name = "blade", .a = {0, 0}, .b = {0, 0.05}, .surface = {.friction = 0.5}},
                                      [&](const World&, std::size_t, double t) {
                                        return Vec2(t < t_stop ? bladeSpeed(v, ta, t) : 0.0, 0.0);
                                      });
  const std::size_t right = w.addWall({.name = "right", .a = {2 * r, 0}, .b = {2 * r, 0.05}, .surface = {}});
  w.setTimeStep(stableTimeStep(w.particles().minMass(), w.diskContactLaw().kn, 0.15));
  w.setSkin(0.1 * r);
  w.prepare();
  w.run(static_cast<std::int64_t>(std::llround(t_stop / w.timeStep())) + 20000);
  ASSERT_LT(w.energy().kinetic(), 1e-14);
  const double travel = w.wall(blade).a.x();
  ASSERT_NEAR(travel, delta, v * w.timeStep());
  const double expected = 2 * m.kn * travel / 2;
  EXPECT_NEAR(-w.wall(blade).force.x(), expected, 1e-6 * expected);
  EXPECT_NEAR(w.wall(right).force.x(), expected, 1e-6 * expected);
  Vec2 sum(0, 0);
  int contacts = 0;
  for (const auto& c : w.contacts())
    if (c.wall && c.j == blade) {
      sum += c.force_on_j;
      ++contacts;
    }
  EXPECT_EQ(contacts, 2);
  EXPECT_EQ(w.wall(blade).contacts, 2);
  EXPECT_NEAR(sum.x(), w.wall(blade).force.x(), 1e-12 * expected);
  EXPECT_NEAR(sum.y(), w.wall(blade).force.y(), 1e-12 * expected);
  // Pushes against the motion at heights y1, y2 above the tip: M_tip = F (y1 + y2) with F
  // = expected / 2 each (counter-clockwise positive), and about the top end (0.05 m up)
  // M = F (y1 + y2 - 2 * 0.05); the arm M_tip / F_x is their mean height.
  const Wall& b = w.wall(blade);
  EXPECT_NEAR(b.momentAbout(b.a), expected / 2 * (y1 + y2), 1e-6 * expected * y2);
  EXPECT_NEAR(b.momentAbout(b.b), expected / 2 * (y1 + y2 - 0.1), 1e-6 * expected * 0.05);
  EXPECT_NEAR(b.momentAbout(b.a) / -b.force.x(), (y1 + y2) / 2, 1e-6 * y2);
}

TEST(Blade, MomentsAboutTwoPointsDifferByForceTimesDistance) {
  Wall w;
  w.force = {-123.0, 45.0};
  w.moment_origin = 6.7;
  const Vec2 p(0.01, -0.07), q(0.03, 0.12);
  // M_p - M_q = (q - p) x F
  EXPECT_NEAR(w.momentAbout(p) - w.momentAbout(q), cross(q - p, w.force), 1e-12);
  EXPECT_NEAR(w.momentAbout(p), 6.7 - cross(p, w.force), 1e-12);
}

TEST(CuttingReductions, ArmsAboutTipAndJointAndTheMeanForceOverItsWindow) {
  // A series with one clear, symmetric peak (F = 100 N/m at s = 4 mm, back to 50 at 6 mm: the
  // centred smoothing leaves it in place) and moments in a
  // fixed ratio to the force: about the tip 0.03 m x F, about the joint (0.1 m higher) -0.07 m
  // x F. Both arms at the peak are those ratios; the mean force over 10-20 mm is the plateau.
  std::vector<SeriesRow> rows;
  for (int i = 0; i <= 300; ++i) {
    const double s = 1e-4 * i;
    const double f = s <= 4e-3 ? 25e3 * s : s <= 6e-3 ? 100 - 25e3 * (s - 4e-3) : 50 + (i % 2 ? 5 : -5);
    rows.push_back({.step = i, .displacement = s, .fx = f, .moment_tip = 0.03 * f, .moment_joint = -0.07 * f});
  }
  const CuttingReductions r =
      reduceSeries(rows, {.window = 1e-3, .drop = 0.1, .energy_at = 0.02, .mean_from = 0.01, .mean_to = 0.02});
  ASSERT_TRUE(r.peak_found);
  EXPECT_NEAR(r.peak_displacement, 4e-3, 1e-9);
  EXPECT_NEAR(r.moment_arm, 0.03, 1e-12);
  EXPECT_NEAR(r.moment_arm_joint, -0.07, 1e-12);
  EXPECT_NEAR(r.peak_moment_joint, -0.07 * r.peak_force, 1e-9);
  EXPECT_NEAR(r.mean_force, 50.0, 5.0 / 101);  // 101 rows alternating +-5 about 50
  EXPECT_NEAR(r.force_sd, 5.0, 0.05);
}

TEST(Blade, Kinematics) {
  // a = v / t_a: v(t) ramps to v at t_a; the travel of 0.1 m at v = 0.01, t_a = 0.5 takes
  // 0.5 s for the first 2.5 mm and 9.75 s more.
  EXPECT_DOUBLE_EQ(bladeSpeed(0.01, 0.5, 0.25), 0.005);
  EXPECT_DOUBLE_EQ(bladeSpeed(0.01, 0.5, 0.7), 0.01);
  EXPECT_DOUBLE_EQ(bladeSpeed(0.01, 0.5, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(bladeSpeed(0.01, 0.0, 0.1), 0.01);
  const Manifest m = parseManifest("schema = 1\n[study]\nname = \"k\"\nscenario = \"cutting\"\nroot_seed = 1\n", "k.toml");
  EXPECT_NEAR(cuttingDuration(expand(m)[0].params), 10.25, 1e-12);
}

namespace {

// A tiny consolidated ground, made once: ~120 disks in a 3 cm x 1.2 cm bin.
const char* kTiny = R"(schema = 1
[study]
name = "tiny-cut"
scenario = "cutting"
root_seed = 7
[specimen]
length = 0.03
height = 0.012
[consolidation]
max_time = 0.03
min_time = 0.0
wall_margin = 0.005
[cutting]
depth = 0.005
speed = 0.05
acceleration_time = 0.01
travel = 0.002
energy_at = 0.0015
snapshot_interval = 0.001
blade_above_surface = 0.01
smoothing_window = 2e-4
)";

ParamSet tinyParams(const std::string& extra = "") {
  return expand(parseManifest(std::string(kTiny) + extra, "tiny.toml"))[0].params;
}

class CuttingRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / fmt::format("regolith-cut-{}", ::getpid());
    fs::create_directories(root_ / "ground");
    const ParamSet p = tinyParams();
    // A loose lattice as the "specimen"; consolidation lets it settle under gravity.
    Material mat;
    World w(mat, builtinEnvironment("terrestrial"));
    const double length = 0.03;
    addLattice(w, {.rows = 8, .cols = 13, .x0 = 0.6, .shift = 0.2}, mat.density);
    addBin(w, length, 0.036, 1.0, 0.0);
    writeCheckpoint(w, (root_ / "specimen.h5").string());
    JobContext ctx;
    ctx.dir = (root_ / "ground").string();
    runConsolidation(p, (root_ / "specimen.h5").string(), ctx);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static std::string ground() { return (root_ / "ground" / "consolidated.h5").string(); }
  static JobContext context(const std::string& name) {
    JobContext ctx;
    ctx.dir = (root_ / name).string();
    fs::create_directories(ctx.dir);
    return ctx;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static std::vector<std::vector<double>> csv(const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream ss(line);
      std::string f;
      while (std::getline(ss, f, ',')) row.push_back(std::stod(f));
      rows.push_back(row);
    }
    return rows;
  }
  static inline fs::path root_;
};

}  // namespace

TEST_F(CuttingRun, EnergyIsTheIntegralOfTheRecordedForce) {
  // A row every step: W must be exactly the sum of F_x ds over the recorded rows.
  const ParamSet p = tinyParams("output_interval = 1e-12\n");
  const JobContext ctx = context("every-step");
  runCutting(p, ground(), ctx);
  const auto rows = csv(fs::path(ctx.dir) / "series.csv");  // step,time,s,fx,fy,mt,mj,W,ke,contacts,...
  ASSERT_GT(rows.size(), 1000u);
  double w = 0, max_fx = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], rows[i - 1][0] + 1) << "a row every step";
    w += rows[i][3] * (rows[i][2] - rows[i - 1][2]);
    max_fx = std::max(max_fx, rows[i][3]);
  }
  EXPECT_GT(max_fx, 0.1);  // the blade did push on the ground
  EXPECT_NEAR(rows.back()[7], w, 1e-12 * std::abs(w));
  EXPECT_GT(w, 0);
  // The travel is reached within a step.
  const double dt = rows[1][1] - rows[0][1];
  EXPECT_NEAR(rows.back()[2], 0.002, 0.05 * dt * 2);
  const JobResult res = readResult((fs::path(ctx.dir) / "result.json").string());
  for (const auto& c : cuttingColumns()) EXPECT_TRUE(res.columns.count(c)) << c;
  EXPECT_NEAR(std::stod(res.columns.at("final_displacement_m")), 0.002, 1e-6);
  EXPECT_FALSE(fs::exists(fs::path(ctx.dir) / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(fs::path(ctx.dir) / "series.partial.csv"));
}

TEST_F(CuttingRun, ResumedRunIsBitIdentical) {
  const ParamSet p = tinyParams();
  const JobContext straight = context("straight");
  runCutting(p, ground(), straight);

  JobContext broken = context("broken");
  int checks = 0;
  broken.stop_requested = [&] { return ++checks == 9; };  // mid-cut, after a snapshot or two
  EXPECT_THROW(runCutting(p, ground(), broken), Interrupted);
  ASSERT_TRUE(fs::exists(fs::path(broken.dir) / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(fs::path(broken.dir) / "result.json"));
  broken.stop_requested = [] { return false; };
  runCutting(p, ground(), broken);

  for (const char* f : {"series.csv", "heap.csv", "snapshots/particles.pvd", "snapshots/maps.pvd"})
    EXPECT_EQ(read(fs::path(straight.dir) / f), read(fs::path(broken.dir) / f)) << f;
  const auto a = readResult((fs::path(straight.dir) / "result.json").string());
  const auto b = readResult((fs::path(broken.dir) / "result.json").string());
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.particle_steps, b.particle_steps);
}

TEST_F(CuttingRun, SnapshotsOpenWithVtkReadersWithEveryArray) {
  const ParamSet p = tinyParams();
  const JobContext ctx = context("vtk");
  runCutting(p, ground(), ctx);
  const fs::path snaps = fs::path(ctx.dir) / "snapshots";
  // Snapshots at 0, 1 mm, 1.5 mm (energy_at) and the end. Debian's VTK 9.1 has no .pvd
  // reader (vtkXMLCollectionReader went to ParaView), so the collection is parsed with VTK's
  // XML parser and each data set opened with VTK's XML readers, as ParaView does.
  const auto collection = [](const fs::path& pvd) {
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(pvd.c_str());
    EXPECT_EQ(parser->Parse(), 1) << pvd;
    std::vector<std::pair<double, std::string>> sets;
    vtkXMLDataElement* root = parser->GetRootElement();
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* c = root->FindNestedElementWithName("Collection");
    for (int k = 0; c && k < c->GetNumberOfNestedElements(); ++k) {
      vtkXMLDataElement* d = c->GetNestedElement(k);
      sets.emplace_back(std::stod(d->GetAttribute("timestep")), (pvd.parent_path() / d->GetAttribute("file")).string());
    }
    return sets;
  };
  const auto parts = collection(snaps / "particles.pvd");
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].first, 0.0);
  EXPECT_NEAR(parts[1].first, 0.001, 1e-5);
  EXPECT_NEAR(parts[2].first, 0.0015, 1e-5);
  EXPECT_NEAR(parts[3].first, 0.002, 1e-5);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(parts[2].second.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_NE(poly, nullptr);
  const JobResult res = readResult((fs::path(ctx.dir) / "result.json").string());
  EXPECT_EQ(poly->GetNumberOfPoints(), std::stoll(res.columns.at("n_particles")));
  for (const auto& [name, comps] : std::vector<std::pair<std::string, int>>{{"id", 1},
                                                                           {"radius", 1},
                                                                           {"velocity", 3},
                                                                           {"velocity_ratio", 3},
                                                                           {"speed_ratio", 1},
                                                                           {"displacement", 3},
                                                                           {"displacement_magnitude", 1},
                                                                           {"rotation", 1},
                                                                           {"coordination", 1}}) {
    auto* a = poly->GetPointData()->GetArray(name.c_str());
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), comps) << name;
  }
  // The disks ahead of the blade moved: some displacement is non-zero by now.
  auto* u = poly->GetPointData()->GetArray("displacement_magnitude");
  double umax = 0;
  for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i) umax = std::max(umax, u->GetTuple1(i));
  EXPECT_GT(umax, 1e-5);
  EXPECT_NE(poly->GetFieldData()->GetArray("blade_displacement"), nullptr);

  const auto maps = collection(snaps / "maps.pvd");
  ASSERT_EQ(maps.size(), 4u);
  vtkNew<vtkXMLImageDataReader> map_reader;
  map_reader->SetFileName(maps[3].second.c_str());
  map_reader->Update();
  vtkImageData* img = map_reader->GetOutput();
  ASSERT_NE(img, nullptr);
  EXPECT_GT(img->GetNumberOfCells(), 4);
  for (const char* name : {"void_ratio", "speed", "solid_fraction"})
    EXPECT_NE(img->GetCellData()->GetArray(name), nullptr) << name;
}

// The repose angle fit on synthetic heaps of known slope.
#include "repose.hpp"
#include "table_diff.hpp"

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
  // The calibration's slumps are stopped and resumed across sessions: one stopped while the
  // gate rises (0.5 m/s), and again once it has cleared the heap, ends where the straight one
  // does, bit for bit.
  const std::string lines = "[repose]\nmax_time = 0.15\nlift_speed = 0.5\n";
  SmallSlump box(lines);
  const ParamSet p = box.params(lines);
  const fs::path straight = box.newRun();
  int all_checks = 0;  // one per 2,000 steps: the gate clears the 4 cm heap at check ~34
  box.slumpIn(straight, p, [&] { return ++all_checks < 0; });
  ASSERT_GT(all_checks, 50);
  const fs::path broken = box.newRun();
  for (const int stop_at : {10, 50}) {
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

// Biaxial compression: the Mohr-Coulomb fit on synthetic peak states, and the servo holding
// sigma_3 on a small sample.
#include "biaxial.hpp"
#include "study_tables.hpp"

#include <tuple>

TEST(Biaxial, MohrCoulombFitReturnsPhiAndCOfSyntheticPeaks) {
  for (const auto& [phi, c] : std::vector<std::pair<double, double>>{{38.8, 0.0}, {42.6, 0.2}}) {
    const double kp = std::pow(std::tan((45.0 + phi / 2) * std::numbers::pi / 180.0), 2);
    std::vector<double> s1, s3;
    for (double s : {10.0, 20.0, 40.0, 80.0}) {
      s3.push_back(s);
      s1.push_back(s * kp + 2 * c * std::sqrt(kp));  // the peak state on the envelope
    }
    const MohrCoulomb mc = fitMohrCoulomb(s1, s3);
    EXPECT_NEAR(mc.friction_angle_deg, phi, 1e-9);
    EXPECT_NEAR(mc.cohesion_kPa, c, 1e-9);
    EXPECT_NEAR(mc.r2, 1.0, 1e-12);
    EXPECT_EQ(mc.n, 4u);
    // With c held at 0 the line through the origin: sin(phi_0) = sum(s t) / sum(s^2), which for
    // points on t = s sin(phi) + c cos(phi) is sin(phi) + c cos(phi) sum(s) / sum(s^2).
    double sum_s = 0, sum_ss = 0;
    for (std::size_t i = 0; i < s1.size(); ++i) {
      const double s = 0.5 * (s1[i] + s3[i]);
      sum_s += s, sum_ss += s * s;
    }
    const double rad = std::numbers::pi / 180.0;
    const double sin0 = std::sin(phi * rad) + c * std::cos(phi * rad) * sum_s / sum_ss;
    EXPECT_NEAR(mc.cohesionless_angle_deg, std::asin(sin0) / rad, 1e-9);
    if (c == 0.0) EXPECT_NEAR(mc.cohesionless_angle_deg, phi, 1e-9);
    else EXPECT_GT(mc.cohesionless_angle_deg, phi);  // the intercept is taken up by the slope
  }
  EXPECT_TRUE(std::isnan(fitMohrCoulomb({}, {}).cohesionless_angle_deg));
}

TEST(Biaxial, MohrCoulombTableHasAnEnvelopePerEnvironmentWithAndWithoutCohesion) {
  // Terrestrial peaks on phi = 38.8, c = 0 and lunar on 42.6, 0.2 (the paper's), at 4 sigma_3.
  std::vector<ResultRow> rows;
  for (const auto& [env, phi, c] : std::vector<std::tuple<std::string, double, double>>{
           {"terrestrial", 38.8, 0.0}, {"lunar", 42.6, 0.2}}) {
    const double kp = std::pow(std::tan((45.0 + phi / 2) * std::numbers::pi / 180.0), 2);
    for (double s3 : {10.0, 20.0, 40.0, 80.0})
      rows.push_back({.gravity = "1", .environment = env, .seed = "1", .extra = {fmtNumber(s3)},
                      .columns = {{"confining_kPa", fmtNumber(s3)},
                                  {"peak_deviator_kPa", fmtNumber(s3 * kp + 2 * c * std::sqrt(kp) - s3)}}});
  }
  const fs::path path = fs::temp_directory_path() / fmt::format("regolith-mc-{}.csv", ::getpid());
  writeMohrCoulombTable(path.string(), {"biaxial.confining_kPa"}, rows);
  const CsvTable t = readCsv(path.string());
  fs::remove(path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"environment", "friction_angle_deg", "cohesion_kPa", "r2", "n",
                                                "friction_angle_c0_deg"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], "lunar");  // in key order
  EXPECT_NEAR(std::stod(t.rows[0][1]), 42.6, 1e-9);
  EXPECT_NEAR(std::stod(t.rows[0][2]), 0.2, 1e-9);
  EXPECT_GT(std::stod(t.rows[0][5]), 42.6);  // its cohesion, taken up by the slope
  EXPECT_EQ(t.rows[1][0], "terrestrial");
  EXPECT_NEAR(std::stod(t.rows[1][1]), 38.8, 1e-9);
  EXPECT_NEAR(std::stod(t.rows[1][5]), 38.8, 1e-9);  // cohesionless: the same line
  EXPECT_EQ(t.rows[1][4], "4");
}

// ~200 disks on a loose lattice in a 2 cm x 4 cm sample: the servo confines it to 20 kPa, then
// it is sheared to 2 % axial strain.
struct SmallBiaxial {
  fs::path dir = fs::temp_directory_path() / fmt::format("regolith-biaxial-{}", ::getpid());
  ParamSet params;
  SmallBiaxial() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    Material mat;
    World w(mat, builtinEnvironment("terrestrial"));
    addLattice(w, {.rows = 19, .cols = 9, .y0 = 0.5, .rise = 1.0}, mat.density);
    writeCheckpoint(w, (dir / "specimen.h5").string());
    params = expand(parseManifest(R"(schema = 1
[study]
name = "bx"
scenario = "biaxial"
root_seed = 1
[specimen]
length = 0.01845
height = 0.04
[biaxial]
confining_kPa = 20.0
max_strain = 0.02
isotropic_max_time = 1.0
)", "bx.toml"))[0].params;
  }
  ~SmallBiaxial() { fs::remove_all(dir); }
  // Runs (or resumes from its checkpoint) the test in dir/name, stopping where `stop` says.
  fs::path run(const std::string& name, std::function<bool()> stop = [] { return false; }) const {
    JobContext ctx;
    ctx.dir = (dir / name).string();
    ctx.stop_requested = std::move(stop);
    fs::create_directories(ctx.dir);
    runBiaxial(params, (dir / "specimen.h5").string(), ctx);
    return ctx.dir;
  }
};

TEST(Biaxial, ServoHoldsTheConfiningStressWhileShearing) {
  const SmallBiaxial sample;
  const JobResult r = readResult((sample.run("run") / "result.json").string());
  EXPECT_EQ(r.columns.at("isotropic_settled"), "true");
  EXPECT_LT(std::stod(r.columns.at("max_sigma3_error")), 0.02);
  EXPECT_GT(std::stod(r.columns.at("peak_deviator_kPa")), 5.0);  // a frictional sample resists
  for (const auto& c : biaxialColumns()) EXPECT_TRUE(r.columns.count(c)) << c;
}

TEST(Biaxial, AResumedTestIsBitIdentical) {
  // Stopped while the servo confines the sample, and again while it is sheared: the series
  // and the result are the straight run's, bit for bit.
  const SmallBiaxial sample;
  int all_checks = 0;
  const fs::path straight = sample.run("straight", [&] { return ++all_checks < 0; });
  // One check per 1,000 steps; the series starts with the shear (step 186,000 here): stopped
  // at check 100 the servo still confines, and 350 checks after that resume it shears.
  ASSERT_GT(std::stoll(readCsv((straight / "series.csv").string()).rows.at(0).at(0)), 100'000);
  ASSERT_GT(all_checks, 450);
  const fs::path broken = sample.dir / "broken";
  for (const int stop_at : {100, 350}) {
    int checks = 0;
    EXPECT_THROW(sample.run("broken", [&] { return ++checks == stop_at; }), Interrupted) << stop_at;
    ASSERT_TRUE(fs::exists(broken / "checkpoint.h5"));
    ASSERT_FALSE(fs::exists(broken / "result.json"));
  }
  sample.run("broken");
  EXPECT_EQ(readCsv((broken / "series.csv").string()).rows, readCsv((straight / "series.csv").string()).rows);
  const JobResult a = readResult((straight / "result.json").string()), b = readResult((broken / "result.json").string());
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.particle_steps, b.particle_steps);
}
