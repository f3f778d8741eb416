// The regolith-LAMMPS comparison's reductions (analysis/peer_report), on cuts with known values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/image.hpp"
#include "analysis/peer_report.hpp"
#include "tables/results.hpp"
#include "tests/analysis/pixels.hpp"

namespace fs = std::filesystem;

using namespace regolith::tables;
using namespace regolith::analysis;
namespace pixels = regolith::pixels;

namespace {
PeerCut cut(double g, const std::string& name, const std::string& code, double w) {
  return {.gravity = g, .case_name = name, .code = code, .dir = "", .description = "", .values = {{"energy_J_per_m", w}}};
}
}  // namespace

TEST(PeerReport, RatioIsRegolithOverLammpsOfOneCase) {
  const std::vector<PeerCut> cuts = {cut(1, "same", "regolith", 6.0), cut(1, "same", "lammps", 5.0),
                                     cut(5, "same", "regolith", 9.0)};
  EXPECT_DOUBLE_EQ(peerRatio(cuts, 1, "same", "energy_J_per_m"), 1.2);
  EXPECT_TRUE(std::isnan(peerRatio(cuts, 5, "same", "energy_J_per_m")));  // no LAMMPS cut
  EXPECT_TRUE(std::isnan(peerRatio(cuts, 1, "same", "max_force_N_per_m")));  // no such value
}

// regolith's own spread: "same" and the nudged cuts of one gravity (not other cases, codes or
// gravities), their mean, sample sd and range, and LAMMPS's "same" against it.
TEST(PeerReport, SpreadIsRegolithsSameAndNudgedCutsBesideLammps) {
  const std::vector<PeerCut> cuts = {
      cut(1, "same", "regolith", 6.0),    cut(1, "nudge-1", "regolith", 5.0), cut(1, "nudge-2", "regolith", 7.0),
      cut(1, "pour", "regolith", 100.0),  cut(5, "nudge-1", "regolith", 50.0), cut(1, "same", "lammps", 6.5),
      cut(1, "nudge-1", "lammps", 99.0)};
  const PeerSpread s = peerSpread(cuts, 1, "energy_J_per_m");
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 6.0);
  EXPECT_DOUBLE_EQ(s.sd, 1.0);
  EXPECT_DOUBLE_EQ(s.min, 5.0);
  EXPECT_DOUBLE_EQ(s.max, 7.0);
  EXPECT_DOUBLE_EQ(s.lammps, 6.5);
  EXPECT_TRUE(s.lammpsInside());
  const PeerSpread far = peerSpread({cut(1, "same", "regolith", 6.0), cut(1, "nudge-1", "regolith", 6.2),
                                     cut(1, "same", "lammps", 7.0)},
                                    1, "energy_J_per_m");
  EXPECT_FALSE(far.lammpsInside());
  EXPECT_EQ(peerSpread(cuts, 2, "energy_J_per_m").n, 0u);
}

// Another reading's spread takes that reading's cut and its own nudges only; the default's
// takes none of them.
TEST(PeerReport, AReadingsSpreadIsItsOwnCutAndItsNudges) {
  const std::vector<PeerCut> cuts = {
      cut(1, "same", "regolith", 6.0),          cut(1, "nudge-1", "regolith", 8.0),
      cut(1, "lammps-exact", "regolith", 4.0),  cut(1, "lammps-exact-nudge-1", "regolith", 5.0),
      cut(1, "lammps-exact-nudge-2", "regolith", 6.0), cut(1, "same", "lammps", 5.5)};
  const PeerSpread exact = peerSpread(cuts, 1, "energy_J_per_m", "lammps-exact");
  EXPECT_EQ(exact.n, 3u);
  EXPECT_DOUBLE_EQ(exact.mean, 5.0);
  EXPECT_DOUBLE_EQ(exact.min, 4.0);
  EXPECT_DOUBLE_EQ(exact.max, 6.0);
  EXPECT_DOUBLE_EQ(exact.lammps, 5.5);
  const PeerSpread own = peerSpread(cuts, 1, "energy_J_per_m");
  EXPECT_EQ(own.n, 2u);
  EXPECT_DOUBLE_EQ(own.mean, 7.0);
  EXPECT_EQ(own.lammps_n, 1u);  // LAMMPS's "same" alone
}

// LAMMPS against itself: its "same" cut and its nudged ones, not regolith's nor another case's.
TEST(PeerReport, LammpsSpreadIsItsSameAndNudgedCuts) {
  const std::vector<PeerCut> cuts = {cut(1, "same", "lammps", 5.0),          cut(1, "lammps-nudge-1", "lammps", 7.0),
                                     cut(1, "lammps-nudge-2", "lammps", 9.0), cut(1, "lammps-nudge-1", "regolith", 1.0),
                                     cut(1, "pour", "lammps", 50.0),          cut(1, "same", "regolith", 6.0)};
  const PeerSpread s = peerSpread(cuts, 1, "energy_J_per_m");
  EXPECT_EQ(s.lammps_n, 3u);
  EXPECT_DOUBLE_EQ(s.lammps_mean, 7.0);
  EXPECT_DOUBLE_EQ(s.lammps_sd, 2.0);
  EXPECT_DOUBLE_EQ(s.lammps, 5.0);
  EXPECT_EQ(s.n, 1u);  // regolith's nudged cut of a LAMMPS nudge case is not one of regolith's nudges
  EXPECT_TRUE(std::isnan(s.gapInStandardErrors()));  // one regolith cut: no spread to weigh the gap by
}

// The gap in standard errors (Welch's t): regolith 4, 5, 6 (mean 5, sd 1), LAMMPS 5, 7, 9 (mean
// 7, sd 2): 2 / sqrt(1/3 + 4/3).
TEST(PeerReport, GapInStandardErrorsIsWelchsT) {
  const std::vector<PeerCut> cuts = {cut(1, "same", "regolith", 4.0),      cut(1, "nudge-1", "regolith", 5.0),
                                     cut(1, "nudge-2", "regolith", 6.0),   cut(1, "same", "lammps", 5.0),
                                     cut(1, "lammps-nudge-1", "lammps", 7.0), cut(1, "lammps-nudge-2", "lammps", 9.0)};
  EXPECT_NEAR(peerSpread(cuts, 1, "energy_J_per_m").gapInStandardErrors(), 2.0 / std::sqrt(5.0 / 3.0), 1e-12);
}

// The report from a folder of two cuts: its tables, and a figure with both codes' curves drawn
// (a colour on a white panel that no curve drawn in it would leave blank).
TEST(PeerReport, TheFigureDrawsBothCodesCurves) {
  const fs::path dir = fs::temp_directory_path() / "regolith-peer-report-test";
  fs::remove_all(dir);
  for (const char* code : {"regolith", "lammps"}) {
    const fs::path d = dir / "g1" / "same" / code;
    fs::create_directories(d);
    const double scale = std::string(code) == "regolith" ? 1.0 : 1.1;
    writeResult((d / "result.json").string(),
                {{"peak_force_N_per_m", fmtNumber(100 * scale)}, {"max_force_N_per_m", fmtNumber(120 * scale)},
                 {"mean_force_N_per_m", fmtNumber(80 * scale)}, {"energy_J_per_m", fmtNumber(7 * scale)},
                 {"peak_moment_Nm_per_m", fmtNumber(2 * scale)}},
                1, 1);
    CsvWriter series((d / "series.csv").string(), {"displacement_m", "fx_smooth_N_per_m", "energy_J_per_m"});
    for (int i = 0; i <= 90; ++i) {
      const double s = 1e-3 * i, f = scale * (80 + 20 * std::sin(i / 5.0));
      series.row({fmtNumber(s), fmtNumber(f), fmtNumber(scale * 80 * s)});
    }
    series.commit();
  }
  CsvWriter cases((dir / "cases.csv").string(), {"gravity", "case", "code", "dir", "description"});
  cases.row({"1", "same", "regolith", "g1/same/regolith", "both on one ground"});
  cases.row({"1", "same", "lammps", "g1/same/lammps", "both on one ground"});
  cases.commit();
  writePeerReport(dir.string(), (dir / "report").string());
  for (const char* code : {"regolith", "lammps"}) {  // colours in [0, 1], far from the white panel
    const Rgb c = peerCodeColour(code);
    EXPECT_TRUE(std::all_of(c.begin(), c.end(), [](double v) { return v >= 0 && v <= 1; })) << code;
    EXPECT_LT(*std::min_element(c.begin(), c.end()), 0.7) << code;
  }
  const RgbImage im = readPng((dir / "report" / "peer_cutting.png").string());
  EXPECT_GT(pixels::countNear(im, peerCodeColour("regolith"), 40), 200);
  EXPECT_GT(pixels::countNear(im, peerCodeColour("lammps"), 40), 200);
  std::ifstream md(dir / "report" / "peer_cutting.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| 1 g | same | 0.909 | 0.909 | 0.909 | 0.909 | 0.909 |"), std::string::npos) << text;
  fs::remove_all(dir);
}
