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

#include "core/checkpoint.hpp"
#include "studies/consolidation.hpp"
#include "studies/cutting.hpp"
#include "studies/manifest.hpp"
#include "studies/peer.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/studies/test_lattice.hpp"
#include "tests/studies/tiny_cut.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;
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
  EXPECT_DOUBLE_EQ(r.max_force, r.peak_force);  // the peak is the largest smoothed force
}

TEST(CuttingReductions, MaxForceIsNotTheLastRawSample) {
  // The run stops on a spike: the last sample is 10x the level. The smoothed series is raw
  // there (its centred window shrinks to the point), so max F_x leaves the last half window
  // (0.525 mm) out, and no whole window left in reaches the spike.
  std::vector<SeriesRow> rows;
  for (int i = 0; i <= 300; ++i) rows.push_back({.step = i, .displacement = 1e-4 * i, .fx = i == 300 ? 500.0 : 50.0});
  const CuttingReductions r =
      reduceSeries(rows, {.window = 1.05e-3, .drop = 0.1, .energy_at = 0.02, .mean_from = 0.01, .mean_to = 0.02});
  EXPECT_EQ(r.fx_smooth.back(), 500.0);
  EXPECT_DOUBLE_EQ(r.max_force, 50.0);
  // No initial peak (a flat series): the peak columns are read where max F_x is, not at the spike.
  ASSERT_FALSE(r.peak_found);
  EXPECT_DOUBLE_EQ(r.peak_force, 50.0);
  EXPECT_LT(r.peak_displacement, 0.03 - 0.5e-3);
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

ParamSet tinyParams(const std::string& extra = "") { return tinyCutParams(extra); }

class CuttingRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / fmt::format("regolith-cut-{}", ::getpid());
    ground_ = makeTinyGround(root_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static std::string ground() { return ground_; }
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
  static inline std::string ground_;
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
  // Before the first step (a Ctrl-C while the job starts), then mid-cut, after a snapshot or two.
  for (const int stop_at : {1, 9}) {
    int checks = 0;
    broken.stop_requested = [&] { return ++checks == stop_at; };
    EXPECT_THROW(runCutting(p, ground(), broken), Interrupted) << stop_at;
    ASSERT_TRUE(fs::exists(fs::path(broken.dir) / "checkpoint.h5"));
    EXPECT_FALSE(fs::exists(fs::path(broken.dir) / "result.json"));
  }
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

TEST_F(CuttingRun, ReducedAgainFromItsSeriesARecordGetsBackWhatTheRunWrote) {
  // A finished cut's result.json with max F_x as an older reading wrote it: reduced again from
  // series.csv, exactly that column comes back to what the run itself wrote, and nothing else
  // is touched; a second pass changes nothing; a series whose smoothed force this reading
  // would not give is refused, naming the line.
  const ParamSet p = tinyParams();
  const JobContext ctx = context("reduce-again");
  runCutting(p, ground(), ctx);
  const fs::path dir(ctx.dir);
  const std::string as_run = read(dir / "result.json");
  JobResult old = readResult((dir / "result.json").string());
  old.columns["max_force_N_per_m"] = "12345";
  writeResult((dir / "result.json").string(), old.columns, old.particle_steps, old.wall_seconds);
  EXPECT_EQ(reduceRecordedSeriesAgain(p, ctx.dir), std::vector<std::string>{"max_force_N_per_m"});
  EXPECT_EQ(read(dir / "result.json"), as_run);
  EXPECT_TRUE(reduceRecordedSeriesAgain(p, ctx.dir).empty());

  // Row 1 (line 2), field 10: fx_smooth_N_per_m, after the ten recorded columns.
  std::string series = read(dir / "series.csv");
  const auto line2 = series.find('\n') + 1;
  auto field = line2;
  for (int k = 0; k < 10; ++k) field = series.find(',', field) + 1;
  series.replace(field, series.find(',', field) - field, "999");
  std::ofstream(dir / "series.csv") << series;
  try {
    reduceRecordedSeriesAgain(p, ctx.dir);
    FAIL() << "a changed smoothing was reduced again";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("series.csv:2:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir / "result.json"), as_run);
}

TEST(AnalyticCut, ASmoothVerticalBladeInTheTerrestrialGroundIsRankinesPassiveThrustInTheSummary) {
  // The columns summary.csv gets beside a cut, from its parameters: with a vertical blade
  // (attack 0) and no blade friction, the equation's minimum is Rankine's passive wedge,
  // P = gamma d^2 Kp / 2 with Kp = tan^2(45 + phi/2), gamma = rho g / (1 + e); the terrestrial
  // envelope is calibrated with a negative intercept, so it is read through the origin (c = 0)
  // with its c = 0 angle: P is the weight part alone and scales with g.
  const Manifest m = parseManifest("schema = 1\n[study]\nname = \"a\"\nscenario = \"cutting\"\nroot_seed = 1\n"
                                   "[sweep]\ngravity = [1.0, 5.0]\nenvironment = [\"terrestrial\", \"lunar\"]\n"
                                   "[cutting]\nattack_angle = 0.0\n[walls]\nblade_friction = 0.0\n",
                                   "a.toml");
  const auto runs = expand(m);
  ASSERT_EQ(runs.size(), 4u);
  const CsvTable calibrated = readCsv(std::string(REGOLITH_SOURCE_DIR) + "/data/records/biaxial/mohr_coulomb.csv");
  std::map<std::string, std::vector<std::string>> row;
  for (const auto& r : calibrated.rows) row[r.at(0)] = r;
  ASSERT_LT(std::stod(row.at("terrestrial").at(2)), 0.0);  // the calibration this test reads
  ASSERT_GT(std::stod(row.at("lunar").at(2)), 0.0);
  std::map<std::pair<std::string, double>, std::map<std::string, std::string>> got;
  for (const auto& r : runs) {
    const auto cols = analyticCut(r.params, {{"peak_force_N_per_m", "100"}});
    for (const auto& c : analyticCutColumns()) EXPECT_TRUE(cols.count(c)) << c;
    got[{getString(r.params, "run.environment"), getReal(r.params, "run.gravity")}] = cols;
  }
  const auto num = [](const std::map<std::string, std::string>& c, const char* k) { return std::stod(c.at(k)); };
  const auto& t1 = got.at({"terrestrial", 1.0});
  const double phi = std::stod(row.at("terrestrial").at(5)), kDeg = std::numbers::pi / 180;
  const double gamma = 2600 * 9.8 / (1 + 0.22), d = getReal(runs[0].params, "cutting.depth");
  EXPECT_DOUBLE_EQ(num(t1, "analytic_friction_angle_deg"), phi);
  EXPECT_EQ(num(t1, "analytic_cohesion_kPa"), 0.0);
  EXPECT_NEAR(num(t1, "analytic_force_N_per_m"), 0.5 * gamma * d * d * std::pow(std::tan((45 + phi / 2) * kDeg), 2),
              1e-6 * num(t1, "analytic_force_N_per_m"));
  EXPECT_EQ(num(t1, "analytic_cohesion_part_N_per_m"), 0.0);
  EXPECT_NEAR(num(got.at({"terrestrial", 5.0}), "analytic_force_N_per_m"), 5 * num(t1, "analytic_force_N_per_m"),
              1e-9 * num(t1, "analytic_force_N_per_m"));
  EXPECT_NEAR(num(t1, "peak_over_analytic"), 100 / num(t1, "analytic_force_N_per_m"), 1e-12);
  // Lunar: the calibrated cohesion, and Rankine's cohesion term 2 c d sqrt(Kp) beside the weight.
  const auto& l1 = got.at({"lunar", 1.0});
  const double phi_l = std::stod(row.at("lunar").at(1)), c_l = 1e3 * std::stod(row.at("lunar").at(2));
  const double kp = std::pow(std::tan((45 + phi_l / 2) * kDeg), 2);
  EXPECT_DOUBLE_EQ(num(l1, "analytic_cohesion_kPa"), c_l / 1e3);
  EXPECT_NEAR(num(l1, "analytic_force_N_per_m"), 0.5 * gamma * d * d * kp + 2 * c_l * d * std::sqrt(kp),
              1e-6 * num(l1, "analytic_force_N_per_m"));
  EXPECT_NEAR(num(l1, "analytic_weight_part_N_per_m") + num(l1, "analytic_cohesion_part_N_per_m"),
              num(l1, "analytic_force_N_per_m"), 1e-9 * num(l1, "analytic_force_N_per_m"));
}

TEST_F(CuttingRun, APeerCutIsReducedAgainWithItsOwnOverrides) {
  // A peer cut's reading is the source run's parameters with the cut's peer.json overrides: with
  // none the finished cut reduces to what it wrote; an override of the smoothing window there
  // is applied, so the recorded smoothing no longer matches and the cut is refused, not rewritten.
  const ParamSet p = tinyParams();
  const JobContext ctx = context("peer-reduce");
  runCutting(p, ground(), ctx);
  const CuttingRunRecord run{.dir = ctx.dir, .run_id = "tiny", .params = p, .consolidated_h5 = ground()};
  EXPECT_TRUE(reducePeerCutAgain(run, ctx.dir).empty());
  const std::string before = read(fs::path(ctx.dir) / "result.json");
  std::ofstream(fs::path(ctx.dir) / "peer.json") << R"({"overrides": {"cutting.smoothing_window": 0.0005}})";
  EXPECT_THROW(reducePeerCutAgain(run, ctx.dir), std::runtime_error);
  EXPECT_EQ(read(fs::path(ctx.dir) / "result.json"), before);
}

TEST_F(CuttingRun, AnInclinedBladeIsSetInPlaceWithNothingBehindOrUnderItAndItsCutResumesBitForBit) {
  // Tip leading (+25 deg) the tip is ahead, where the blade meets the surface at x = 0; top
  // forward (-25 deg) it starts from the tip at x = 0. Either way no disk is left touching
  // it or behind it above the tip, and the left wall ends below the tip. Vertical: nothing is
  // taken out and the blade stands where the left wall was.
  for (const double attack : {25.0, -25.0, 0.0}) {
    const ParamSet p = tinyParams(fmt::format("attack_angle = {}\n", attack));
    CuttingSetup s;
    const World w = cuttingWorld(p, ground(), 1, s);
    const auto& q = w.particles();
    const Vec2 along = (s.top0 - s.tip0).normalized(), forward(along.y(), -along.x());
    const double lead = 0.005 * std::tan(attack * std::numbers::pi / 180);
    EXPECT_NEAR(s.tip0.x(), std::max(0.0, lead), 1e-15);
    if (attack > 0) {
      EXPECT_LT(s.top0.x(), s.tip0.x());  // the top leans back
    }
    if (attack < 0) {
      EXPECT_GT(s.top0.x(), s.tip0.x());
    }
    EXPECT_EQ(w.wall(w.wallIndex("left")).b, Vec2(0.0, s.tip0.y()));
    if (attack == 0.0) {
      EXPECT_EQ(s.removed, 0u);
      EXPECT_EQ(s.tip0.x(), 0.0);
      continue;
    }
    EXPECT_GT(s.removed, 0u) << attack;
    std::size_t touching = 0, behind = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec2 d = Vec2(q.x[i], q.y[i]) - s.tip0;
      const double t = std::clamp(d.dot(along), 0.0, (s.top0 - s.tip0).norm());
      touching += (d - t * along).norm() < q.r[i];
      behind += q.y[i] >= s.tip0.y() && d.dot(forward) < 0.0;
    }
    EXPECT_EQ(touching, 0u) << attack;
    EXPECT_EQ(behind, 0u) << attack;
  }
  // The cut runs, and stopped and resumed it gives the same bits.
  const ParamSet p = tinyParams("attack_angle = 25.0\n");
  const JobContext straight = context("inclined-straight");
  runCutting(p, ground(), straight);
  JobContext broken = context("inclined-broken");
  int checks = 0;
  broken.stop_requested = [&] { return ++checks == 9; };
  EXPECT_THROW(runCutting(p, ground(), broken), Interrupted);
  broken.stop_requested = [] { return false; };
  runCutting(p, ground(), broken);
  EXPECT_EQ(read(fs::path(straight.dir) / "series.csv"), read(fs::path(broken.dir) / "series.csv"));
  const auto a = readResult((fs::path(straight.dir) / "result.json").string());
  EXPECT_EQ(a.columns, readResult((fs::path(broken.dir) / "result.json").string()).columns);
  EXPECT_LT(std::stoi(a.columns.at("n_particles")), 104);  // the lattice's disks, less those taken out
}
