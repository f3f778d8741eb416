// `regolith figures` on the synthetic study: every expected PNG is written, at its size, and is
// a drawing (not blank); the per-index seed statistics behind the error bars.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "figures.hpp"
#include "fixture.hpp"
#include "image.hpp"
#include "study_data.hpp"

namespace fs = std::filesystem;
using namespace regolith;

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
  EXPECT_EQ(gravityLabel(0.1667), "1/6");
  EXPECT_EQ(gravityLabel(2), "2");
  fs::remove_all(out);
}

TEST(Figures, EveryFigureIsWrittenAtItsSizeAndIsNotBlank) {
  const std::string out = fixture::freshDir("figures");
  const StudyData s = loadStudy(fixture::writeStudy(out));
  FigureOptions o;
  o.panel_width = 400;
  o.panel_height = 260;
  o.tile_width = 380;
  o.tile_height = 170;
  const std::string dir = out + "/figures";
  const auto written = writeFigures(s, dir, o);
  // name -> expected size
  const std::map<std::string, std::pair<int, int>> expected{
      {"evolution_force.png", {800, 260}},
      {"evolution_moment.png", {800, 260}},
      {"evolution_moment_arm.png", {800, 260}},
      {"evolution_energy.png", {800, 260}},
      {"gravity_peak_force.png", {400, 260}},
      {"gravity_peak_moment.png", {400, 260}},
      {"gravity_energy.png", {400, 260}},
      {"coordination.png", {400, 260}},
      {"vdw_share.png", {900, 260}},
      {"initial_stress.png", {900, 325}},
      {"heap.png", {800, 260}},
      {"fields_displacement.png", {760, 510}},
      {"fields_void_ratio.png", {760, 510}},
      {"fields_velocity.png", {760, 510}}};
  EXPECT_EQ(written.size(), expected.size());
  for (const auto& [name, size] : expected) {
    SCOPED_TRACE(name);
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(fs::exists(path));
    const RgbImage im = readPng(path);
    EXPECT_EQ(im.width, size.first);
    EXPECT_EQ(im.height, size.second);
    const RegionStats st = regionStats(im, 0, 0, im.width, im.height);
    EXPECT_GT(st.non_white, 0.02);      // lines, text, disks
    EXPECT_LT(st.non_white, 0.98);      // not a black or failed frame
    EXPECT_GT(st.distinct_colours, 6);  // several series colours
    EXPECT_GT(st.saturated, 0.001);     // coloured, not only black text
  }
  EXPECT_EQ(listFigures(dir).size(), expected.size());
  fs::remove_all(out);
}
