// `regolith ladder`: rungs of one cutting experiment at several disk sizes, with known means,
// spreads and ratios, and the refusals that keep two different experiments out of one table.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/charts.hpp"
#include "analysis/image.hpp"
#include "analysis/ladder.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/analysis/fixture.hpp"
#include "tests/analysis/pixels.hpp"

namespace fs = std::filesystem;
using namespace regolith;

namespace {

// A rung: OUT/NAME, a cutting study at 1/6 g in both environments, one run per (environment,
// seed) whose terrestrial peak force is `peaks[i]` and lunar peak 2 x that, disks of d_min-d_max,
// and a vdW force share of shares[i] for seed i + 1.
std::string writeRung(const std::string& out, const std::string& name, double d_min, double d_max,
                      const std::vector<double>& peaks, const std::vector<double>& shares, double speed = 0.05,
                      double second_d_min = -1) {
  const fs::path study = fs::path(out) / name;
  fs::create_directories(study);
  tables::CsvWriter summary((study / "summary.csv").string(),
                            {"run_id", "scenario", "gravity", "environment", "seed", "n_particles",
                             "peak_force_N_per_m", "peak_displacement_m", "mean_force_N_per_m", "peak_moment_Nm_per_m",
                             "moment_arm_m", "energy_J_per_m", "peak_found"});
  int k = 0;
  for (const std::string env : {"terrestrial", "lunar"})
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      const double f = (env == "lunar" ? 2 : 1) * peaks[i];
      const std::string id = fmt::format("{}{:03d}", name, ++k);
      summary.row({id, "cutting", "0.1667", env, std::to_string(i + 1), "1000", tables::fmtNumber(f), "0.002",
                   tables::fmtNumber(0.5 * f), tables::fmtNumber(0.02 * f), "0.02", tables::fmtNumber(0.1 * f),
                   i == 0 ? "false" : "true"});
      fs::create_directories(study / id);
      const double dm = (second_d_min > 0 && k == 2) ? second_d_min : d_min;
      tables::writeTextAtomically(
          (study / id / "run.json").string(),
          fmt::format("{{\"run_id\": \"{}\", \"status\": \"done\", \"parameters\": {{\"specimen.d_min\": {}, "
                      "\"specimen.d_max\": {}, \"cutting.speed\": {}, \"cutting.travel\": 0.09, \"cutting.depth\": "
                      "0.07, \"cutting.energy_at\": 0.0825, \"cutting.mean_force_from\": 0.005, "
                      "\"cutting.mean_force_to\": 0.025, \"cutting.acceleration_time\": 0.1}}}}\n",
                      id, dm, d_max, speed));
    }
  summary.commit();
  tables::CsvWriter vdw((study / "vdw_fraction.csv").string(),
                        {"gravity", "seed", "force_fraction", "moment_fraction", "energy_fraction", "mean_force_fraction"});
  for (std::size_t i = 0; i < shares.size(); ++i) {
    const std::string v = tables::fmtNumber(shares[i]);
    vdw.row({"0.1667", std::to_string(i + 1), v, v, v, v});
  }
  vdw.row({"0.1667", "mean", "9", "9", "9", "9"});  // pooled rows are not seeds
  vdw.commit();
  return study.string();
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Ladder, EachRungIsItsSeedsMeanAndSpreadAndStandsOverTheFinest) {
  const std::string out = fixture::freshDir("ladder");
  const std::string coarse = writeRung(out, "coarse", 0.004, 0.005333, {90, 100, 110}, {0.5, 0.6, 0.7});
  const std::string fine = writeRung(out, "fine", 0.0015, 0.002, {80}, {0.4});
  fs::create_directories(fs::path(out) / "paper");
  tables::writeTextAtomically((fs::path(out) / "paper" / "paper_cutting.csv").string(),
                              "quantity,gravity,environment,value,unit,where in the paper,note\n"
                              "vdw_share_peak_force,0.1667,,0.214,-,Section 5.1,\n");

  // Given coarse first, the finest rung still leads and is the one the others stand over.
  const auto rungs = analysis::loadLadder({coarse, fine});
  ASSERT_EQ(rungs.size(), 2u);
  EXPECT_EQ(rungs[0].label, "1.5-2 mm");
  EXPECT_EQ(rungs[1].label, "4-5.33 mm");

  ASSERT_EQ(analysis::runLadder({coarse, fine}, out, (fs::path(out) / "paper").string()), 0);
  const std::string md = readText(fs::path(out) / "ladder.md");
  // One gravity: four panels a row (peak, mean force, W, shares) of 640 x 420.
  const analysis::RgbImage png = analysis::readPng((fs::path(out) / "ladder.png").string());
  EXPECT_EQ(png.width, 4 * 640);
  EXPECT_EQ(png.height, 420);
  EXPECT_GT(pixels::countNear(png, analysis::environmentColour("lunar"), 30), 50) << "the lunar line";
  EXPECT_NE(md.find("![ladder.png](ladder.png)"), std::string::npos);
  const auto panels = analysis::ladderPanels(analysis::loadLadder({coarse, fine}));
  ASSERT_EQ(panels.size(), 4u);
  // The peak panel's terrestrial line: finest first, 80 then 100 +/- 10 at 1.75 and 4.67 mm.
  const auto& t = panels[0].series.at(0);
  ASSERT_EQ(t.x.size(), 2u);
  EXPECT_NEAR(t.x[0], 1.75, 1e-12);
  EXPECT_NEAR(t.x[1], 4.6665, 1e-12);
  EXPECT_NEAR(t.y[1], 100.0, 1e-12);
  EXPECT_NEAR(t.yerr[1], 10.0, 1e-12);
  EXPECT_EQ(t.yerr[0], 0.0);
  // Terrestrial peaks 90, 100, 110: 100 +/- 10 over n = 3; seed 1 found no initial peak.
  EXPECT_NE(md.find("| 1/6 | terrestrial | 4-5.33 mm | 3 | 100.0 ± 10.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 of 3 |"), std::string::npos) << md;
  // The fine rung's one lunar run (2 x 80 N/m), shown without a spread.
  EXPECT_NE(md.find("| 1/6 | lunar | 1.5-2 mm | 1 | 160.0 |"), std::string::npos) << md;
  // Shares 0.5, 0.6, 0.7 seed by seed (the "mean" row left out), the paper's 0.214 below.
  EXPECT_NE(md.find("| 1/6 | 4-5.33 mm | 3 | 0.6000 ± 0.1000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1/6 | the paper | - | 0.214 | - | - | - |"), std::string::npos) << md;
  // Over the finest: peak 100 / 80, mean force 50 / 40, moment 2 / 1.6, energy 10 / 8.
  EXPECT_NE(md.find("| 1/6 | terrestrial | 4-5.33 mm | 1.250 | 1.250 | 1.250 | 1.250 |"), std::string::npos) << md;

  const tables::CsvTable csv = tables::readCsv((fs::path(out) / "ladder.csv").string());
  bool found = false;
  for (const auto& r : csv.rows)
    if (r[0] == "coarse" && r[4] == "vdw_share" && r[5] == "force_fraction") {
      EXPECT_EQ(r[6], "3");
      EXPECT_NEAR(std::stod(r[7]), 0.6, 1e-12);
      EXPECT_NEAR(std::stod(r[8]), 0.1, 1e-12);
      found = true;
    }
  EXPECT_TRUE(found);
  fs::remove_all(out);
}

TEST(Ladder, RefusesRungsThatAreNotOneExperimentAtSeveralSizes) {
  const std::string out = fixture::freshDir("ladder-refuse");
  const std::string fine = writeRung(out, "fine", 0.0015, 0.002, {80}, {0.4});
  const auto message = [](const std::vector<std::string>& dirs) {
    try {
      analysis::loadLadder(dirs);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string fast = writeRung(out, "fast", 0.004, 0.005333, {90}, {0.5}, 0.01);
  const std::string m1 = message({fine, fast});
  EXPECT_NE(m1.find("cutting.speed"), std::string::npos) << m1;
  EXPECT_NE(m1.find("fast"), std::string::npos) << m1;

  const std::string twin = writeRung(out, "twin", 0.0015, 0.002, {85}, {0.4});
  EXPECT_NE(message({fine, twin}).find("both of 1.5-2 mm disks"), std::string::npos);

  const std::string mixed = writeRung(out, "mixed", 0.004, 0.005333, {90, 100}, {0.5, 0.6}, 0.05, 0.003);
  EXPECT_NE(message({fine, mixed}).find("one rung is one disk size"), std::string::npos);

  EXPECT_EQ(analysis::runLadder({fine, fast}, out, ""), 2);
  EXPECT_FALSE(fs::exists(fs::path(out) / "ladder.md"));
  fs::remove_all(out);
}
