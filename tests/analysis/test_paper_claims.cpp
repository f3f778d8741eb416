// The rules that set the paper's cutting results beside a study's, on outcomes made up so that
// each rule's answer is known.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "analysis/paper_claims.hpp"
#include "analysis/study_data.hpp"

using namespace regolith::tables;
using namespace regolith::analysis;

namespace {

const std::vector<double> kG{0.1667, 1.0, 5.0};

// A study whose lunar - terrestrial peak force grows with g, with three seeds at 1/6 g.
CuttingOutcomes outcomes() {
  CuttingOutcomes o;
  o.gravities = kG;
  auto& force = o.column["peak_force_N_per_m"];
  force["terrestrial"] = {{0.1667, {100, 110, 90}}, {1.0, {600}}, {5.0, {3000}}};
  force["lunar"] = {{0.1667, {130, 140, 120}}, {1.0, {680}}, {5.0, {3200}}};
  // The early window's mean (the dip after the peak) and the second half of the travel's.
  auto& mean = o.column["mean_force_N_per_m"];
  mean["terrestrial"] = {{0.1667, {50}}, {5.0, {2000}}};
  mean["lunar"] = {{0.1667, {60}}, {5.0, {2100}}};
  auto& later = o.column["later_force_N_per_m"];
  later["terrestrial"] = {{0.1667, {70}}, {5.0, {3300}}};
  later["lunar"] = {{0.1667, {90}}, {5.0, {3500}}};
  auto& arm = o.column["moment_arm_m"];
  arm["terrestrial"] = {{0.1667, {0.030}}, {1.0, {0.025}}, {5.0, {0.024}}};
  arm["lunar"] = {{0.1667, {0.032}}, {1.0, {0.026}}, {5.0, {0.025}}};
  o.share["force"] = {{0.1667, {0.22, 0.20, 0.24}}, {5.0, {0.30}}};
  return o;
}

CsvTable paperRows(std::vector<std::vector<std::string>> rows) {
  return {"paper_cutting.csv", {"quantity", "gravity", "environment", "value", "unit", "where in the paper", "note"},
          std::move(rows)};
}

}  // namespace

TEST(PaperClaims, AShareAgreesWithinTwoSdOrAQuarterAndNotBeyond) {
  const auto rows = judgePaperCutting(
      outcomes(), paperRows({{"vdw_share_peak_force", "0.1667", "", "0.214", "-", "5.1", ""},
                             {"vdw_share_peak_force", "5", "", "0.068", "-", "5.1", ""},
                             {"vdw_share_energy", "0.1667", "", "0.168", "-", "5.3", ""}}));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].verdict, Verdict::Holds) << rows[0].ours;  // 0.22 +- 0.02 (n = 3)
  EXPECT_NE(rows[0].ours.find("n = 3"), std::string::npos);
  EXPECT_EQ(rows[1].verdict, Verdict::DoesNotHold) << rows[1].ours;  // 0.30 against 0.068
  EXPECT_EQ(rows[2].verdict, Verdict::NotMeasured);                  // no energy shares
}

TEST(PaperClaims, TrendsFollowTheSignOfTheSlope) {
  const auto rows = judgePaperCutting(
      outcomes(), paperRows({{"additional_force_vs_gravity", "", "", "increases with gravity", "-", "", ""},
                             {"additional_energy_vs_gravity", "", "", "decreases with gravity", "-", "", ""},
                             {"peak_force_vs_gravity", "", "both", "linear with a non-zero intercept at 0 g", "-", "", ""},
                             {"moment_arm_environment", "", "", "lunar slightly larger", "-", "", ""}}));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].verdict, Verdict::Holds) << rows[0].ours;  // 30, 80, 200 N/m
  EXPECT_EQ(rows[1].verdict, Verdict::NotMeasured);            // no energies
  // Linear in g with an intercept near 0 (100 at 1/6 g, 3000 at 5 g): not "non-zero".
  EXPECT_EQ(rows[2].verdict, Verdict::DoesNotHold) << rows[2].ours;
  EXPECT_EQ(rows[3].verdict, Verdict::Holds) << rows[3].ours;  // lunar above at 3 of 3
}

TEST(PaperClaims, TheInitialPeakAgainstTheMeanForceAndTheArmDifference) {
  const auto rows = judgePaperCutting(
      outcomes(), paperRows({{"initial_peak_vs_later", "5", "both", "initial peak below the later values", "-", "", ""},
                             {"initial_peak_vs_later", "0.1667", "both", "initial peak much above the later values", "-", "", ""},
                             {"moment_arm_difference", "0.1667 vs 2", "", "0.007", "m", "", ""},
                             {"moment_arm_difference", "0.1667 vs 5", "", "0.007", "m", "", ""},
                             {"terrestrial_apparent_cohesion", "", "terrestrial", "0.86", "kPa", "", ""}}));
  ASSERT_EQ(rows.size(), 5u);
  // Against the later force: 3000 / 3300, 3200 / 3500 (the early window's 1.5 would not hold).
  EXPECT_EQ(rows[0].verdict, Verdict::Holds) << rows[0].ours;
  EXPECT_NE(rows[0].ours.find("terrestrial 0.909"), std::string::npos) << rows[0].ours;
  EXPECT_NE(rows[0].ours.find("mean-force window: terrestrial 1.5"), std::string::npos) << rows[0].ours;
  EXPECT_EQ(rows[1].verdict, Verdict::Holds) << rows[1].ours;  // 100 / 70, 130 / 90
  EXPECT_EQ(rows[2].verdict, Verdict::NotMeasured);            // no 2 g runs
  EXPECT_EQ(rows[3].verdict, Verdict::Holds) << rows[3].ours;  // 0.006 and 0.007 m
  EXPECT_EQ(rows[4].verdict, Verdict::NotMeasured);
  EXPECT_EQ(rows[4].paper, "0.86 kPa");
}

TEST(PaperClaims, OutcomesTakeTheSeedsRowsOfTheSharesTableNotItsMeanAndSd) {
  StudyData s;
  s.gravities = {0.1667, 5.0};
  s.vdw = CsvTable{"vdw_fraction.csv",
                   {"gravity", "seed", "force_fraction", "moment_fraction", "energy_fraction", "mean_force_fraction"},
                   {{"0.1667", "1", "0.2", "0.3", "0.1", "0.4"},
                    {"0.1667", "2", "0.4", "0.3", "0.1", "0.4"},
                    {"0.1667", "mean", "0.3", "0.3", "0.1", "0.4"},
                    {"0.1667", "sd", "0.14", "0", "0", "0"},
                    {"5", "1", "0.05", "0.06", "0.02", "0.03"}}};
  const CuttingOutcomes o = cuttingOutcomes(s);
  EXPECT_EQ(o.share.at("force").at(0.1667), (std::vector<double>{0.2, 0.4}));
  EXPECT_EQ(o.share.at("energy").at(5.0), (std::vector<double>{0.02}));
}

TEST(PaperClaims, TheLaterForceIsTheMeanOverTheSecondHalfOfTheTravel) {
  // A series whose F_x is 10 N/m up to 40 mm of an 80 mm travel and 30 N/m from there: the
  // second half's mean is 30; a run without a series has none.
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("regolith-later-{}", ::getpid());
  std::filesystem::create_directories(dir / "cut");
  {
    std::ofstream f(dir / "cut" / "series.csv");
    f << "step,displacement_m,fx_N_per_m\n";
    for (int k = 0; k <= 80; ++k) f << k << "," << 1e-3 * k << "," << (k < 40 ? 10 : 30) << "\n";
  }
  StudyData s;
  s.gravities = {1.0};
  StudyRun with, without;
  with.id = "a", with.environment = "terrestrial", with.seed = "1", with.gravity = 1.0;
  with.dir = (dir / "cut").string();
  without.id = "b", without.environment = "lunar", without.seed = "1", without.gravity = 1.0;
  without.dir = (dir / "none").string();
  EXPECT_DOUBLE_EQ(laterForce(with), 30.0);
  EXPECT_TRUE(std::isnan(laterForce(without)));
  s.runs = {with, without};
  const CuttingOutcomes o = cuttingOutcomes(s);
  EXPECT_EQ(o.column.at("later_force_N_per_m").at("terrestrial").at(1.0), (std::vector<double>{30.0}));
  EXPECT_FALSE(o.column.at("later_force_N_per_m").count("lunar"));
  std::filesystem::remove_all(dir);
}
