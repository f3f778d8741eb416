// `regolith figures` on the synthetic studies: every expected PNG is written, at its size, and is
// a drawing (not blank), with the colours of its series; the per-index seed statistics behind the
// error bars.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/charts.hpp"
#include "analysis/figures.hpp"
#include "analysis/image.hpp"
#include "analysis/paper_reference.hpp"
#include "analysis/study_data.hpp"
#include "tables/reductions.hpp"
#include "tables/run_filter.hpp"
#include "tests/analysis/fixture.hpp"
#include "tests/analysis/pixels.hpp"

namespace fs = std::filesystem;
using namespace regolith::tables;
using namespace regolith::analysis;
namespace fixture = regolith::fixture;
namespace pixels = regolith::pixels;
using pixels::countNear;

namespace {

// The PNG exists at its size and is a drawing: lines and text in colour, not a blank or black
// frame. Returns it (blank when missing, so that colour checks fail too).
RgbImage expectDrawing(const std::string& path, int width, int height) {
  SCOPED_TRACE(path);
  EXPECT_TRUE(fs::exists(path));
  if (!fs::exists(path)) return blankImage(width, height);
  const RgbImage im = readPng(path);
  EXPECT_EQ(im.width, width);
  EXPECT_EQ(im.height, height);
  const RegionStats st = regionStats(im, 0, 0, im.width, im.height);
  EXPECT_GT(st.non_white, 0.02);      // lines, text, disks
  EXPECT_LT(st.non_white, 0.98);      // not a black or failed frame
  EXPECT_GT(st.distinct_colours, 6);  // several series colours
  EXPECT_GT(st.saturated, 0.001);     // coloured, not only black text
  return im;
}

// Small panels keep the tests quick.
FigureOptions smallPanels() {
  FigureOptions o;
  o.panel_width = 400;
  o.panel_height = 260;
  o.tile_width = 380;
  o.tile_height = 170;
  return o;
}

std::vector<std::string> names(const std::vector<FigureFile>& files) {
  std::vector<std::string> n;
  for (const auto& f : files) n.push_back(f.name);
  return n;
}

// A line or a few markers of this colour are drawn (not only a stray antialiased pixel).
constexpr int kDrawn = 15;

// A synthetic study written by `write` into a fresh folder and drawn (small panels) into its
// figures/ folder; the folder is removed with it.
struct DrawnStudy {
  DrawnStudy(const std::string& tag, const std::function<std::string(const std::string&)>& write)
      : out(fixture::freshDir(tag)), study(loadStudy(write(out))), dir(out + "/figures") {
    written = names(writeFigures(study, dir, smallPanels()));
  }
  ~DrawnStudy() { fs::remove_all(out); }
  RgbImage expect(const std::string& name, int width, int height) const {
    return expectDrawing(dir + "/" + name, width, height);
  }
  std::string out;
  StudyData study;
  std::string dir;
  std::vector<std::string> written;
};

}  // namespace

TEST(Figures, MeanOverSeriesPerIndex) {
  std::vector<double> m, sd;
  meanOverSeries({{1, 2, NAN}, {3, 4, 5}}, m, sd);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_DOUBLE_EQ(m[0], 2);
  EXPECT_DOUBLE_EQ(m[1], 3);
  EXPECT_DOUBLE_EQ(m[2], 5);  // NaN left out
  EXPECT_NEAR(sd[0], std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(sd[2], 0);
}

TEST(Figures, FieldMapsTakeTheFirstSeedWhoseTwinsKeptTheirSnapshots) {
  // Seed 1 came from the records (no VTK files), seed 2 kept both, seed 3 only its lunar run:
  // the maps draw seed 2's pair; without seed 2, each environment's first run that kept them.
  const fs::path dir = fs::temp_directory_path() / fmt::format("regolith-fieldruns-{}", ::getpid());
  StudyData s;
  s.environments = {"terrestrial", "lunar"};
  s.seeds = {"1", "2", "3"};
  s.gravities = {0.1667};
  const auto add = [&](const std::string& env, const std::string& seed, bool kept) {
    StudyRun r;
    r.id = env + seed, r.environment = env, r.seed = seed, r.gravity = 0.1667;
    r.dir = (dir / (env + seed)).string();
    fs::create_directories(fs::path(r.dir) / "snapshots");
    if (kept) std::ofstream(fs::path(r.dir) / "snapshots" / "particles.pvd") << "<VTKFile/>";
    s.runs.push_back(r);
  };
  add("terrestrial", "1", false), add("lunar", "1", false);
  add("terrestrial", "2", true), add("lunar", "2", true);
  add("terrestrial", "3", false), add("lunar", "3", true);
  const auto ids = [](const std::vector<const StudyRun*>& runs) {
    std::vector<std::string> out;
    for (const StudyRun* r : runs) out.push_back(r->id);
    return out;
  };
  EXPECT_EQ(ids(fieldMapRuns(s, 0.1667)), (std::vector<std::string>{"terrestrial2", "lunar2"}));
  s.runs.erase(s.runs.begin() + 2, s.runs.begin() + 4);  // no seed 2
  EXPECT_EQ(ids(fieldMapRuns(s, 0.1667)), (std::vector<std::string>{"lunar3"}));
  EXPECT_TRUE(fieldMapRuns(s, 5.0).empty());
  fs::remove_all(dir);
}

TEST(Figures, StudyLoadsAxesSeedsAndStats) {
  const std::string out = fixture::freshDir("study");
  const StudyData s = loadStudy(fixture::writeStudy(out));
  EXPECT_EQ(s.name, "fixture");
  EXPECT_EQ(s.scenario, "cutting");
  ASSERT_EQ(s.gravities.size(), 3u);
  EXPECT_DOUBLE_EQ(s.gravities.front(), 0.1667);
  ASSERT_EQ(s.environments.size(), 2u);
  EXPECT_EQ(s.environments.front(), "terrestrial");
  EXPECT_EQ(s.seeds.size(), 2u);
  EXPECT_EQ(s.select("lunar", 5.0).size(), 2u);
  const Stat st = seedStat(s, "terrestrial", 1.0, "peak_force_N_per_m");
  EXPECT_EQ(st.n, 2u);
  EXPECT_NEAR(st.mean, 115.0, 1e-9);  // the seeds are 115 (1 -/+ 3 %)
  EXPECT_NEAR(st.sd, 115.0 * 0.03 * std::sqrt(2.0), 1e-9);
  // lunar - terrestrial seed by seed: (40 + 110 g - 115 g) (1 -/+ 3 %).
  const MeanSpread added = meanSpread(pairedIncrements(s, 1.0, "peak_force_N_per_m"));
  EXPECT_EQ(added.n, 2u);
  EXPECT_NEAR(added.mean, 35.0, 1e-9);
  EXPECT_NEAR(added.sd, 35.0 * 0.03 * std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(pairedIncrements(s, 3.0, "peak_force_N_per_m").empty());  // no such gravity
  EXPECT_EQ(gravityLabel(0.1667), "1/6");
  EXPECT_EQ(gravityLabel(2), "2");
  fs::remove_all(out);
}

TEST(Figures, EveryFigureIsWrittenAtItsSizeAndIsNotBlank) {
  const std::string out = fixture::freshDir("figures");
  const StudyData s = loadStudy(fixture::writeStudy(out));
  const std::string dir = out + "/figures";
  const auto written = writeFigures(s, dir, smallPanels());
  // name -> expected size
  const std::map<std::string, std::pair<int, int>> expected{
      {"evolution_force.png", {800, 260}},
      {"evolution_moment.png", {800, 260}},
      {"evolution_moment_arm.png", {800, 260}},
      {"evolution_energy.png", {800, 260}},
      {"gravity_peak_force.png", {400, 260}},
      {"gravity_peak_moment.png", {400, 260}},
      {"gravity_energy.png", {400, 260}},
      {"gravity_analytic.png", {400, 260}},
      {"coordination.png", {400, 260}},
      {"affected_zone.png", {900, 260}},
      {"vdw_share.png", {900, 260}},
      {"vdw_increment.png", {900, 260}},
      {"initial_stress.png", {900, 325}},
      {"heap.png", {800, 260}},
      {"fields_displacement.png", {760, 510}},
      {"fields_void_ratio.png", {760, 510}},
      {"fields_velocity.png", {760, 510}}};
  EXPECT_EQ(written.size(), expected.size());
  for (const auto& [name, size] : expected)
    expectDrawing(dir + "/" + name, size.first, size.second);
  EXPECT_EQ(listFigures(dir).size(), expected.size());
  // The vdW increment: three panels (force, moment, energy), the DEM's points in lunar colour in
  // each, the force's panel with the equation's two lines too.
  const RgbImage inc = readPng(dir + "/vdw_increment.png");
  int in_panel[3];
  for (int k = 0; k < 3; ++k) {
    in_panel[k] = countNear(inc, environmentColour("lunar"), 300 * k, 0, 300 * (k + 1), 260);
    EXPECT_GT(in_panel[k], kDrawn) << k;
  }
  EXPECT_GT(in_panel[0], in_panel[1]);
  fs::remove_all(out);
}

TEST(CalibrationFigures, BiaxialStressStrainAndEnvelope) {
  const DrawnStudy d("biaxial",
                     [](const std::string& out) { return fixture::writeBiaxialStudy(out); });
  ASSERT_EQ(d.study.scenario, "biaxial");
  EXPECT_EQ(d.written,
            (std::vector<std::string>{"biaxial_stress_strain.png", "biaxial_envelope.png"}));
  EXPECT_EQ(names(listFigures(d.dir)), d.written);
  EXPECT_FALSE(fs::exists(d.dir + "/evolution_force.png"));  // no cutting figures

  // A column per environment, deviator above volumetric strain.
  const RgbImage curves = d.expect("biaxial_stress_strain.png", 800, 520);
  for (int column = 0; column < 2; ++column)
    for (int row = 0; row < 2; ++row)
      for (int k = 0; k < 2; ++k) {  // both confining stresses in every panel
        SCOPED_TRACE(fmt::format("panel ({}, {}), sigma_3 #{}", column, row, k));
        EXPECT_GT(countNear(curves, seriesColour(k, 2), 400 * column, 260 * row, 400 * (column + 1),
                            260 * (row + 1)),
                  kDrawn);
      }

  const RgbImage envelope = d.expect("biaxial_envelope.png", 400, 260);
  for (const std::string env : {"terrestrial", "lunar"}) {
    SCOPED_TRACE(env);
    EXPECT_GT(countNear(envelope, environmentColour(env)), kDrawn);  // peaks and fit
    EXPECT_GT(countNear(envelope, paperColour(env)), kDrawn);        // the paper's dashed line
  }
}

TEST(CalibrationFigures, BiaxialOtherSweptAxisIsDrawnApart) {
  const DrawnStudy d("biaxial-axis",
                     [](const std::string& out) { return fixture::writeBiaxialStudy(out, true); });
  // environment x stiffness_is: four columns, not two averaged ones.
  d.expect("biaxial_stress_strain.png", 1600, 520);
  const RgbImage envelope = d.expect("biaxial_envelope.png", 400, 260);
  for (int i = 0; i < 4; ++i) EXPECT_GT(countNear(envelope, seriesColour(i, 4)), kDrawn) << i;
}

TEST(CalibrationFigures, ReposeAgainstDamping) {
  const DrawnStudy d("repose", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.2, 0.4, 0.6});
  });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_damping.png"});
  const RgbImage im = d.expect("repose_damping.png", 400, 260);
  for (int gi = 0; gi < 2; ++gi) EXPECT_GT(countNear(im, seriesColour(gi, 2)), kDrawn) << gi;
  EXPECT_GT(countNear(im, paperColour("terrestrial")), kDrawn);  // the paper's 31.25 deg
}

TEST(CalibrationFigures, ReposeAgainstGravityWhenDampingIsNotSwept) {
  const DrawnStudy d("repose-gravity",
                     [](const std::string& out) { return fixture::writeReposeStudy(out, {0.4}); });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_gravity.png"});
  const RgbImage im = d.expect("repose_gravity.png", 400, 260);
  EXPECT_GT(countNear(im, environmentColour("terrestrial")), kDrawn);
  EXPECT_GT(countNear(im, paperColour("terrestrial")), kDrawn);
}

// The thin, undashed lines of a repose panel: one per seed.
std::vector<const PlotSeries*> seedLinesOf(const ChartPanel& p) {
  std::vector<const PlotSeries*> out;
  for (const auto& ps : p.series)
    if (ps.line && !ps.dashed && !ps.markers && ps.width == 1.0) out.push_back(&ps);
  return out;
}

TEST(CalibrationFigures, ReposePanelDrawsEachSeedUnderItsMean) {
  const std::string out = fixture::freshDir("repose-seeds");
  const StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.2, 0.4, 0.6}));
  const ChartPanel p = reposePanel(s, reposeAxis(s), PaperCalibration{});
  EXPECT_EQ(reposeAxis(s).file, "repose_damping.png");
  // Two gravities x two seeds. The fixture's angle is 24 + 15 xi, seed 1 0.5 deg low and seed 2
  // 0.5 high, 0.8 higher at 1/6 g; seed 2's run at 1 g and xi 0.6 has not settled.
  const auto lines = seedLinesOf(p);
  ASSERT_EQ(lines.size(), 4u);
  std::vector<std::size_t> points;
  for (const PlotSeries* l : lines) {
    points.push_back(l->x.size());
    for (std::size_t i = 0; i < l->x.size(); ++i) {
      const double off = l->y[i] - (24 + 15 * l->x[i]);
      EXPECT_TRUE(std::abs(off - 0.3) < 1e-9 || std::abs(off - 1.3) < 1e-9 ||
                  std::abs(off + 0.5) < 1e-9 || std::abs(off - 0.5) < 1e-9)
          << l->x[i] << " " << l->y[i];
    }
  }
  EXPECT_EQ(points, (std::vector<std::size_t>{3, 3, 3, 2}));
  EXPECT_EQ(lines.front()->label, "one seed (one packing)");  // one legend entry for them all
  EXPECT_TRUE(lines.back()->label.empty());
  // A line's colour is its group's, half way to white.
  for (const PlotSeries* l : lines)
    for (double c : l->colour) EXPECT_GE(c, 0.5);
  // The means sit between their seeds: 24 + 15 xi at 1 g, where both seeds settled.
  const auto mean = std::find_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) {
    return ps.label == "terrestrial, g = 1";
  });
  ASSERT_NE(mean, p.series.end());
  ASSERT_EQ(mean->x.size(), 3u);
  EXPECT_NEAR(mean->y[0], 27, 1e-9);
  EXPECT_NEAR(mean->y[2], 24 + 15 * 0.6 - 0.5, 1e-9);  // seed 1 alone
  fs::remove_all(out);
}

TEST(CalibrationFigures, ReposePanelOfOneSeedHasNoSeedLines) {
  // One seed per x: at a single gravity and damping the study has nothing to pair.
  const std::string out = fixture::freshDir("repose-one-x");
  const StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.4, 0.6}));
  StudyData one = s;
  one.runs.erase(std::remove_if(one.runs.begin(), one.runs.end(),
                                [](const StudyRun& r) { return r.seed != "1"; }),
                 one.runs.end());
  one.seeds = {"1"};
  EXPECT_TRUE(seedLinesOf(reposePanel(one, reposeAxis(one), PaperCalibration{})).empty());
  fs::remove_all(out);
}

TEST(StudySlices, OnlyKeepsTheMatchingRunsAndTheirAxes) {
  const std::string out = fixture::freshDir("repose-only");
  const StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.2, 0.4, 0.6}));
  ASSERT_EQ(s.runs.size(), 12u);  // 2 gravities x 3 dampings x 2 seeds
  const StudyData one_g = onlyRuns(s, "gravity=1.0,material.damping_ratio=0.4");
  ASSERT_EQ(one_g.runs.size(), 2u);
  EXPECT_EQ(one_g.summary.rows.size(), 2u);
  EXPECT_EQ(one_g.gravities, std::vector<double>{1.0});
  EXPECT_EQ(one_g.seeds, (std::vector<std::string>{"1", "2"}));
  for (const StudyRun& r : one_g.runs) {
    EXPECT_EQ(r.gravity, 1.0);
    EXPECT_EQ(r.number("material.damping_ratio"), 0.4);
  }
  const StudyData seed2 = onlyRuns(s, "seed=2");
  EXPECT_EQ(seed2.runs.size(), 6u);
  EXPECT_EQ(seed2.seeds, std::vector<std::string>{"2"});
  EXPECT_EQ(seed2.gravities, (std::vector<double>{0.1667, 1.0}));
  const StudyData by_id = onlyRuns(s, s.runs[3].id);
  ASSERT_EQ(by_id.runs.size(), 1u);
  EXPECT_EQ(by_id.runs[0].id, s.runs[3].id);
  EXPECT_EQ(onlyRuns(s, "").runs.size(), 12u);
  EXPECT_TRUE(onlyRuns(s, "gravity=5").runs.empty());
  EXPECT_THROW(onlyRuns(s, "repose.lift_froude=0.018"), OnlyFilterError);  // not a column here
  fs::remove_all(out);
}

TEST(StudySlices, EachRunNamesTheBinaryThatMadeIt) {
  const std::string out = fixture::freshDir("repose-binaries");
  const StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.2, 0.4}));
  using Count = std::vector<std::pair<std::string, int>>;
  EXPECT_EQ(runBinaries(s), (Count{{fixture::kFixtureBinary, 4}, {fixture::kFixtureSecondBinary, 4}}));
  EXPECT_EQ(runBinaries(onlyRuns(s, "seed=2")), (Count{{fixture::kFixtureSecondBinary, 4}}));
  fs::remove_all(out);
}

TEST(StudySlices, PooledTablesKeepTheirRowsOrAreLeftOut) {
  const std::string out = fixture::freshDir("repose-only-pooled");
  StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.4}));
  s.fits = CsvTable{"fits.csv", {"environment", "gravity", "slope"},
                    {{"terrestrial", "0.1667", "1"}, {"terrestrial", "1", "2"}}};
  const StudyData one_g = onlyRuns(s, "gravity=1");
  ASSERT_TRUE(one_g.fits.has_value());
  ASSERT_EQ(one_g.fits->rows.size(), 1u);
  EXPECT_EQ(one_g.fits->rows[0][2], "2");
  EXPECT_FALSE(onlyRuns(s, "seed=1").fits.has_value());           // fits.csv pools the seeds
  EXPECT_FALSE(onlyRuns(s, s.runs[0].id).fits.has_value());       // and the runs
  fs::remove_all(out);
}

TEST(StudySlices, FiguresOfASliceDrawOnlyItsRuns) {
  const std::string out = fixture::freshDir("repose-only-figures");
  const std::string dir = fixture::writeReposeStudy(out, {0.2, 0.4, 0.6});
  FigureOptions o;
  o.only = "gravity=0.1667";
  const std::string figs = (fs::path(out) / "slice").string();
  ASSERT_EQ(runFigures(dir, figs, o), 0);
  EXPECT_TRUE(fs::exists(fs::path(figs) / "repose_damping.png"));
  o.only = "gravity=3";
  EXPECT_THROW(runFigures(dir, figs, o), std::runtime_error);
  fs::remove_all(out);
}

TEST(CalibrationFigures, ReposeAgainstAModelChoiceAtOneGravityAndDamping) {
  // repose_choices.toml's shape: one gravity, one damping, kappa swept.
  const DrawnStudy d("repose-choices", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.5, 1.0}, false, "material.rolling_kappa", "terrestrial", {5.0});
  });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_choices.png"});
  d.expect("repose_choices.png", 400, 260);
  const ReposeAxis axis = reposeAxis(d.study);
  EXPECT_EQ(axis.kind, ReposeAxis::Kind::choice);
  EXPECT_EQ(axis.column, "material.rolling_kappa");
  const ChartPanel p = reposePanel(d.study, axis, PaperCalibration{});
  EXPECT_EQ(p.xlabel, "material.rolling_kappa");
  const auto mean = std::find_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) {
    return ps.label == "terrestrial, g = 5";
  });
  ASSERT_NE(mean, p.series.end());
  EXPECT_EQ(mean->x, (std::vector<double>{0.5, 1.0}));
  EXPECT_NEAR(mean->y[0], 24 + 15 * 0.5, 1e-9);
  EXPECT_NEAR(mean->y[1], 24 + 15 * 1.0, 1e-9);
  EXPECT_EQ(seedLinesOf(p).size(), 2u);  // each seed's packing at both kappas
  const auto paper = std::find_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) {
    return ps.label.rfind("paper", 0) == 0;
  });
  ASSERT_NE(paper, p.series.end());
  EXPECT_EQ(paper->label, "paper: 31.25 deg at xi = 0.4");  // at the study's damping; no caveat
  // The axis spans the choice's values with a tenth of their range either side, not from 0.
  EXPECT_TRUE(p.fixed_x);
  EXPECT_NEAR(p.x_min, 0.45, 1e-12);
  EXPECT_NEAR(p.x_max, 1.05, 1e-12);
  EXPECT_EQ(paper->x, (std::vector<double>{p.x_min, p.x_max}));
}

TEST(CalibrationFigures, ReposeDataLieBelowTheLegend) {
  // The legend fills the top-left corner, 4.5 % of the height an entry: every point and bar
  // stays under the room it takes.
  const std::string out = fixture::freshDir("repose-legend-room");
  const StudyData s = loadStudy(fixture::writeReposeStudy(out, {0.2, 0.4, 0.6}));
  const ChartPanel p = reposePanel(s, reposeAxis(s), PaperCalibration{});
  ASSERT_TRUE(p.fixed_y);
  const auto entries = std::count_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) { return !ps.label.empty(); });
  const double top = p.y_max - (0.03 + 0.045 * static_cast<double>(entries)) * (p.y_max - p.y_min);
  for (const auto& ps : p.series)
    for (std::size_t i = 0; i < ps.y.size(); ++i)
      EXPECT_LE(ps.y[i] + (i < ps.yerr.size() ? ps.yerr[i] : 0.0), top + 1e-9) << ps.label;
  fs::remove_all(out);
}

TEST(CalibrationFigures, ARunWhoseFaceStoodIsASquareOnTheFloorAndInNoMean) {
  // repose-lunar at 1/6 g: the face stood, no slope, no angle. Its run is drawn on the plot's
  // floor at its x, and the mean there is the other seed's angle alone; so too for an older
  // record that carries an angle fitted to the top's edge (seed 3's 4.5 deg): the run-out decides.
  for (const std::string edge_angle : {"nan", "4.5"}) {
  SCOPED_TRACE(edge_angle);
  const std::string out = fixture::freshDir("repose-stood");
  const std::string dir = fixture::writeReposeStudy(out, {0.2, 0.4});
  fixture::makeFaceStand(dir, "r00000000001", edge_angle);  // 1/6 g, xi 0.2, seed 1
  const StudyData s = loadStudy(dir);
  const ChartPanel p = reposePanel(s, reposeAxis(s), PaperCalibration{});
  std::vector<const PlotSeries*> stood;
  for (const auto& ps : p.series)
    if (ps.label.find("face stood") != std::string::npos) stood.push_back(&ps);
  ASSERT_EQ(stood.size(), 1u);
  EXPECT_EQ(stood[0]->label, "terrestrial, g = 1/6: face stood, no slope (on the floor)");
  ASSERT_EQ(stood[0]->x, std::vector<double>{0.2});
  EXPECT_DOUBLE_EQ(stood[0]->y.at(0), p.y_min + 0.03 * (p.y_max - p.y_min));
  EXPECT_GT(p.y_min, 4.5);  // the floor is the other runs' range, not the edge's angle
  const auto mean = std::find_if(p.series.begin(), p.series.end(),
                                 [](const PlotSeries& ps) { return ps.label == "terrestrial, g = 1/6"; });
  ASSERT_NE(mean, p.series.end());
  ASSERT_EQ(mean->x.at(0), 0.2);
  EXPECT_DOUBLE_EQ(mean->y.at(0), 24 + 15 * 0.2 + 0.5 + 0.8);  // seed 2's
  for (const auto& ps : p.series) {  // nor in a seed line: seed 1 has one angle left at 1/6 g
    if (&ps == stood[0]) continue;
    for (double y : ps.y) EXPECT_NE(y, 4.5) << ps.label;
  }
  EXPECT_EQ(writeFigures(s, out + "/figures", smallPanels()).size(), 1u);
  fs::remove_all(out);
  }
}

TEST(CalibrationFigures, ReposeAgainstAWordValuedModelChoice) {
  // repose_lever.toml's shape: one gravity and damping, material.lever_arm swept by name.
  const DrawnStudy d("repose-lever", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.0, 1.0}, false, "material.lever_arm", "terrestrial", {5.0},
                                     {"radius", "contact_point"});
  });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_choices.png"});
  d.expect("repose_choices.png", 400, 260);
  const ReposeAxis axis = reposeAxis(d.study);
  EXPECT_EQ(axis.kind, ReposeAxis::Kind::choice);
  EXPECT_EQ(axis.words, (std::vector<std::string>{"radius", "contact_point"}));
  const ChartPanel p = reposePanel(d.study, axis, PaperCalibration{});
  // The words sit at 0 and 1, named on the axis, with half a step either side.
  EXPECT_EQ(p.ticks, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(p.tick_labels, (std::vector<std::string>{"radius", "contact_point"}));
  EXPECT_TRUE(p.fixed_x);
  EXPECT_DOUBLE_EQ(p.x_min, -0.5);
  EXPECT_DOUBLE_EQ(p.x_max, 1.5);
  const auto mean = std::find_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) {
    return ps.label == "terrestrial, g = 5";
  });
  ASSERT_NE(mean, p.series.end());
  EXPECT_EQ(mean->x, (std::vector<double>{0.0, 1.0}));
  EXPECT_NEAR(mean->y[0], 24.0, 1e-9);       // the fixture's 24 + 15 x 0, seeds -0.5 and +0.5
  EXPECT_NEAR(mean->y[1], 24 + 15.0, 1e-9);
  const auto lines = seedLinesOf(p);
  ASSERT_EQ(lines.size(), 2u);  // each seed at both levers
  EXPECT_EQ(lines.front()->label, "one seed");  // two specimens of a seed: not "one packing"
}

TEST(CalibrationFigures, ReposeAgainstGravityAtOneGravityWhenNoModelChoiceIsSwept) {
  // One gravity, one damping and nothing else swept: along gravity, one point a series.
  const DrawnStudy d("repose-one-g", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.4}, false, "material.damping_ratio", "terrestrial", {5.0});
  });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_gravity.png"});
  EXPECT_EQ(reposeAxis(d.study).kind, ReposeAxis::Kind::gravity);
}

TEST(Charts, ALonePointOfALineSeriesIsDrawnAsAMarker) {
  // VTK draws no line through one point; the chart draws the point instead.
  ChartPanel p;
  PlotSeries one;
  one.colour = {0.9, 0.1, 0.1};
  one.x = {1.0};
  one.y = {2.0};
  p.series = {one};
  p.fixed_x = p.fixed_y = true;
  p.x_min = p.y_min = 0;
  p.x_max = p.y_max = 4;
  EXPECT_GT(countNear(drawCharts({p}, 400, 260, 1), one.colour), kDrawn);
}

TEST(CalibrationFigures, ReposeAgainstTheGatesFroudeNumber) {
  const DrawnStudy d("repose-froude", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.036, 0.018, 0.009}, false, "repose.lift_froude");
  });
  EXPECT_EQ(d.written, std::vector<std::string>{"repose_froude.png"});
  d.expect("repose_froude.png", 400, 260);
  const ChartPanel p = reposePanel(d.study, reposeAxis(d.study), PaperCalibration{});
  EXPECT_NE(p.xlabel.find("Froude"), std::string::npos);
  const auto mean = std::find_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) {
    return ps.label == "terrestrial, g = 1";
  });
  ASSERT_NE(mean, p.series.end());
  EXPECT_EQ(mean->x, (std::vector<double>{0.009, 0.018, 0.036}));
  EXPECT_NEAR(mean->y[1], 24 + 15 * 0.018, 1e-9);
}

TEST(CalibrationFigures, UnsettledReposeRunsAreStillDrawn) {
  const DrawnStudy d("repose-unsettled", [](const std::string& out) {
    return fixture::writeReposeStudy(out, {0.2, 0.4, 0.6}, true);
  });
  // No means at all: every series colour comes from the crosses of the unsettled runs.
  const RgbImage im = d.expect("repose_damping.png", 400, 260);
  for (int gi = 0; gi < 2; ++gi) EXPECT_GT(countNear(im, seriesColour(gi, 2)), kDrawn) << gi;
}

TEST(CalibrationFigures, RunFiguresSucceedsForCalibrationStudies) {
  const std::string out = fixture::freshDir("run-figures");
  for (const std::string& study :
       {fixture::writeBiaxialStudy(out), fixture::writeReposeStudy(out, {0.2, 0.4})}) {
    SCOPED_TRACE(study);
    EXPECT_EQ(runFigures(study, "", smallPanels()), 0);
    EXPECT_FALSE(listFigures(study + "/figures").empty());
  }
  fs::remove_all(out);
}
