// The calibration scores that choose the model's defaults: peak strengths against the paper's
// Mohr-Coulomb envelope, repose angles against its 31.25 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/calibration.hpp"
#include "analysis/report.hpp"
#include "analysis/run_groups.hpp"

using namespace regolith::tables;
using namespace regolith::analysis;

namespace {

StudyRun run(const std::string& env, const std::map<std::string, std::string>& summary,
             const std::map<std::string, double>& parameters = {}) {
  static int count = 0;
  StudyRun r{.id = fmt::format("run{}", ++count), .environment = env, .seed = std::string(1, '1'),
             .gravity = 1, .dir = {}, .consolidated = {}, .summary = summary, .parameters = parameters, .binary = {}};
  return r;
}

// A repose run of a damping trend: its angle at slump damping xi, seed and gravity.
StudyRun reposeRun(const std::string& env, const std::string& seed, double g, double xi, double angle,
                   bool settled = true) {
  StudyRun r = run(env,
                   {{"repose_angle_deg", fmt::format("{:.17g}", angle)},
                    {"settled", settled ? "true" : "false"},
                    {"repose.damping_ratio", fmt::format("{:g}", xi)}},
                   {{"repose.damping_ratio", xi}});
  r.seed = seed;
  r.gravity = g;
  return r;
}

}  // namespace

TEST(Calibration, AnAxisValueIsNamedWithItsAxisUnlessItIsAWord) {
  EXPECT_EQ(axisLabel("material.rolling_kappa", "1"), "kappa 1");
  EXPECT_EQ(axisLabel("material.stiffness_is", "per_ball"), "per_ball");
  // "false" alone would not say what is switched off.
  EXPECT_EQ(axisLabel("material.damping_clamp", "false"), "damping_clamp false");
  EXPECT_EQ(axisLabel("material.damping_clamp", "true"), "damping_clamp true");
}

TEST(Calibration, EnvelopeDeviatorIsMohrCoulombsPeak) {
  // phi = 30 deg: N = tan^2(60 deg) = 3, so sigma_1 = 3 sigma_3 + 2 c sqrt(3).
  EXPECT_NEAR(envelopeDeviator(30, 0, 10), 20, 1e-9);
  EXPECT_NEAR(envelopeDeviator(30, 1, 10), 20 + 2 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(envelopeDeviator(0, 5, 10), 10, 1e-9);  // phi = 0: q = 2 c
}

TEST(Calibration, BiaxialScoreIsThePeakStrengthsErrorAgainstThePaper) {
  const PaperCalibration paper;  // 38.8 deg, c = 0 terrestrial; 42.6 deg, 0.2 kPa lunar
  StudyData s;
  s.scenario = "biaxial";
  s.environments = {"terrestrial", "lunar"};
  s.extra_axes = {"biaxial.confining_kPa", "material.stiffness_is"};
  // "contact" sits on the paper's envelopes; "per_ball" is 10 % strong terrestrial, 20 % weak lunar.
  for (const std::string env : {"terrestrial", "lunar"})
    for (double s3 : {10.0, 40.0})
      for (const std::string choice : {"contact", "per_ball"}) {
        const double qp = envelopeDeviator(paper.frictionAngle(env), paper.cohesion(env), s3);
        const double q = choice == "contact" ? qp : qp * (env == "lunar" ? 0.8 : 1.1);
        s.runs.push_back(run(env, {{"confining_kPa", std::to_string(s3)},
                                   {"peak_deviator_kPa", fmt::format("{:.17g}", q)},
                                   {"biaxial.confining_kPa", std::to_string(s3)},
                                   {"material.stiffness_is", choice}}));
      }
  const auto scores = scoreBiaxial(s, paper);
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[0].label, "contact");
  EXPECT_EQ(scores[1].label, "per_ball");
  EXPECT_EQ(scores[1].n, 4u);
  EXPECT_NEAR(scores[0].rms, 0, 1e-12);
  EXPECT_NEAR(scores[1].rms_by_environment.at("terrestrial"), 0.1, 1e-9);
  EXPECT_NEAR(scores[1].rms_by_environment.at("lunar"), 0.2, 1e-9);
  EXPECT_NEAR(scores[1].rms, std::sqrt((2 * 0.01 + 2 * 0.04) / 4), 1e-9);
  EXPECT_EQ(closestChoice(scores, false, paper), 0);
}

TEST(Calibration, ReposeScoreIsTheSettledTerrestrialAngleAtThePapersDamping) {
  const PaperCalibration paper;  // 31.25 deg at xi = 0.4
  StudyData s;
  s.scenario = "repose";
  s.environments = {"terrestrial", "lunar"};
  s.extra_axes = {"material.damping_ratio", "material.rolling_kappa"};
  auto add = [&](const std::string& env, double xi, const std::string& kappa, double angle, bool settled) {
    s.runs.push_back(run(env,
                         {{"repose_angle_deg", std::to_string(angle)},
                          {"settled", settled ? "true" : "false"},
                          {"material.damping_ratio", std::to_string(xi)},
                          {"material.rolling_kappa", kappa}},
                         {{"material.damping_ratio", xi}}));
  };
  add("terrestrial", 0.4, "0.5", 24, true);
  add("terrestrial", 0.4, "1", 30, true);
  add("terrestrial", 0.4, "1", 34, true);
  add("terrestrial", 0.4, "1", 10, false);  // not settled: left out
  add("lunar", 0.4, "1", 60, true);         // the paper's angle is terrestrial
  add("terrestrial", 0.1, "1", 28, true);   // in the range, not in the angle at xi = 0.4
  const auto scores = scoreRepose(s, paper);
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[1].label, "kappa 1");
  EXPECT_EQ(scores[1].n, 2u);
  EXPECT_NEAR(scores[1].angle_deg, 32, 1e-9);
  EXPECT_NEAR(scores[1].angle_sd, std::sqrt(8.0), 1e-9);
  EXPECT_NEAR(scores[1].min_deg, 28, 1e-9);
  EXPECT_NEAR(scores[1].max_deg, 34, 1e-9);
  EXPECT_NEAR(scores[0].angle_deg, 24, 1e-9);
  EXPECT_EQ(closestChoice(scores, true, paper), 1);
}

TEST(Calibration, TheClosestChoiceIsNamedWithItsRunnerUpOrAsLevelWithIt) {
  const PaperCalibration paper;  // 31.25 deg at xi = 0.4
  const auto at = [](double angle, std::size_t n = 3) { return ChoiceScore{.angle_deg = angle, .n = n}; };
  // 27.7 is 3.55 off, 34 is 2.75 off, 28 is 3.25 off; a choice without runs is never named.
  ClosestChoices c = closestChoices({at(27.7), at(34), at(28), at(31.25, 0)}, true, paper);
  EXPECT_EQ(c.best, 1);
  EXPECT_EQ(c.next, 2);
  EXPECT_FALSE(c.level);
  // Two choices that act only where the score does not look (the same runs at xi = 0.4): level.
  c = closestChoices({at(27.7), at(27.7)}, true, paper);
  EXPECT_EQ(c.best, 0);
  EXPECT_EQ(c.next, 1);
  EXPECT_TRUE(c.level);
  // The runner-up ahead of the best in the list is still named by its place there.
  c = closestChoices({at(28), at(30)}, true, paper);
  EXPECT_EQ(c.best, 1);
  EXPECT_EQ(c.next, 0);
  EXPECT_FALSE(c.level);
  c = closestChoices({at(28)}, true, paper);
  EXPECT_EQ(c.best, 0);
  EXPECT_EQ(c.next, -1);
  EXPECT_EQ(closestChoices({}, true, paper).best, -1);
}

TEST(Calibration, DampingTrendIsEachSeedsSlopeWeighedAgainstTheScatterBetweenSeeds) {
  StudyData s;
  s.scenario = "repose";
  s.environments = {"terrestrial", "lunar"};
  s.gravities = {1};
  s.seeds = {"1", "2", "3"};
  s.extra_axes = {"repose.damping_ratio"};
  auto add = [&](const std::string& env, const std::string& seed, double xi, double angle, bool settled = true) {
    s.runs.push_back(reposeRun(env, seed, 1, xi, angle, settled));
  };
  // Terrestrial: every seed rises by 10 deg per unit damping from its own level.
  for (const std::string seed : {"1", "2", "3"})
    for (double xi : {0.1, 0.4, 0.7}) add("terrestrial", seed, xi, 20 + 2 * std::stoi(seed) + 10 * xi);
  add("terrestrial", "1", 0.5, 5, false);  // not settled: left out
  // Lunar: slopes +10, -10 and 0 deg per unit damping; seed 3 has two dampings, too few to fit.
  for (double xi : {0.1, 0.4, 0.7}) {
    add("lunar", "1", xi, 30 + 10 * xi);
    add("lunar", "2", xi, 30 - 10 * xi);
  }
  add("lunar", "3", 0.1, 31);
  add("lunar", "3", 0.7, 29);

  const auto trends = dampingTrends(s);
  ASSERT_EQ(trends.size(), 2u);
  const DampingTrend& t = trends[0];
  EXPECT_EQ(t.label, "terrestrial, g = 1");
  EXPECT_EQ(t.dampings, (std::vector<double>{0.1, 0.4, 0.7}));
  ASSERT_EQ(t.seeds.size(), 3u);
  EXPECT_EQ(t.seeds[0].angle_by_damping.size(), 3u);
  EXPECT_NEAR(t.seeds[0].angle.mean, 26, 1e-9);  // 22 + 10 x 0.4; the unsettled run is left out
  EXPECT_NEAR(t.seeds[0].angle.sd, 3, 1e-9);
  for (const auto& st : t.seeds) {
    ASSERT_TRUE(st.has_fit());
    EXPECT_NEAR(st.fit.slope, 10, 1e-9);
    EXPECT_NEAR(st.fit.r2, 1, 1e-12);
  }
  EXPECT_EQ(t.slope.n, 3u);
  EXPECT_NEAR(t.slope.mean, 10, 1e-9);
  EXPECT_NEAR(t.angle_by_damping.at(0.4).mean, 28, 1e-9);  // 20 + 2 x (1 + 2 + 3) / 3 + 4
  EXPECT_NEAR(t.angle_by_damping.at(0.4).sd, 2, 1e-9);
  EXPECT_TRUE(t.rises());

  const DampingTrend& l = trends[1];
  EXPECT_EQ(l.label, "lunar, g = 1");
  ASSERT_EQ(l.seeds.size(), 3u);
  EXPECT_FALSE(l.seeds[2].has_fit());
  EXPECT_NEAR(l.seeds[2].angle.mean, 30, 1e-9);  // (31 + 29) / 2, unfitted but still shown
  EXPECT_NEAR(l.seeds[2].angle.sd, std::sqrt(2.0), 1e-9);
  EXPECT_EQ(l.slope.n, 2u);
  EXPECT_NEAR(l.slope.mean, 0, 1e-9);
  EXPECT_NEAR(l.slope.sd, std::sqrt(200.0), 1e-9);
  EXPECT_EQ(l.angle_by_damping.at(0.1).n, 3u);
  EXPECT_FALSE(l.rises());

  // The report shows both, in degrees per 0.1 of damping.
  std::string md = toMarkdown(dampingTrendSection(s));
  EXPECT_NE(md.find("### terrestrial, g = 1"), std::string::npos) << md;
  EXPECT_NE(md.find("| seed | xi 0.1 | xi 0.4 | xi 0.7 | mean +/- sd over dampings |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 23.0 | 26.0 | 29.0 | 26.0 +/- 3.0 | +1.00 | 1.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Mean slope +1.00 +/- 0.00 deg per 0.1 of damping over 3 seeds"), std::string::npos) << md;
  EXPECT_NE(md.find("it rises with damping"), std::string::npos) << md;
  EXPECT_NE(md.find("(standard error 0.00; t = inf against 2.92): it rises with damping"), std::string::npos) << md;
  EXPECT_NE(md.find("(standard error 1.00; t = 0.00 against 6.31): no rise at 95 % confidence"), std::string::npos) << md;

  // One damping per group: nothing to show.
  StudyData one = s;
  one.runs.erase(std::remove_if(one.runs.begin(), one.runs.end(),
                                [](const StudyRun& r) { return r.parameters.at("repose.damping_ratio") != 0.1; }),
                 one.runs.end());
  EXPECT_TRUE(dampingTrendSection(one).empty());
}

TEST(Calibration, ARiseNeedsTheMeanSlopeAboveZeroAtOneSided95PercentConfidence) {
  // Student's t, 95th percentile (tables): 6.314 for 1 degree of freedom, 2.920 for 2, 2.132 for 4.
  EXPECT_NEAR(slopeTCritical(2), 6.313752, 1e-6);
  EXPECT_NEAR(slopeTCritical(3), 2.919986, 1e-6);
  EXPECT_NEAR(slopeTCritical(5), 2.131847, 1e-6);
  EXPECT_TRUE(std::isinf(slopeTCritical(1)));
  DampingTrend d;
  // Three seeds, mean slope 10, sd 7: t = 10 sqrt(3) / 7 = 2.47, over twice the standard
  // error but short of 2.92, so no rise established.
  d.slope = {.mean = 10, .sd = 7, .n = 3};
  EXPECT_NEAR(d.slopeT(), 10 * std::sqrt(3.0) / 7, 1e-12);
  EXPECT_FALSE(d.rises());
  d.slope.sd = 5.9;  // t = 2.94
  EXPECT_TRUE(d.rises());
  d.slope = {.mean = -10, .sd = 1, .n = 3};  // a clear fall is no rise
  EXPECT_FALSE(d.rises());
  d.slope = {.mean = 10, .sd = 0, .n = 1};  // one seed: no scatter to weigh it against
  EXPECT_FALSE(d.rises());
}

TEST(Calibration, PooledDampingTrendAveragesEachSeedsSlopesOverItsGravitiesThenWeighsTheSeeds) {
  StudyData s;
  s.scenario = "repose";
  s.environments = {"terrestrial", "lunar"};
  s.gravities = {1, 5};
  s.seeds = {"1", "2", "3"};
  s.extra_axes = {"repose.damping_ratio"};
  auto line = [&](const std::string& env, const std::string& seed, double g, double slope,
                  std::vector<double> xis = {0.1, 0.4, 0.7}) {
    for (double xi : xis) s.runs.push_back(reposeRun(env, seed, g, xi, 25 + slope * xi));
  };
  // Slopes per unit damping: at 1 g 10, 20, 30; at 5 g 10, 0 and, for seed 3, two dampings (no
  // fit). The seeds' means: 10, 10, 30.
  line("terrestrial", "1", 1, 10);
  line("terrestrial", "2", 1, 20);
  line("terrestrial", "3", 1, 30);
  line("terrestrial", "1", 5, 10);
  line("terrestrial", "2", 5, 0);
  line("terrestrial", "3", 5, -50, {0.1, 0.7});
  line("lunar", "1", 1, 10);  // one gravity: nothing to pool
  line("lunar", "2", 1, 20);

  const auto pooled = pooledDampingTrends(s);
  ASSERT_EQ(pooled.size(), 1u);
  const PooledDampingTrend& t = pooled[0];
  EXPECT_EQ(t.label, "terrestrial");
  EXPECT_EQ(t.gravities, (std::vector<double>{1, 5}));
  EXPECT_EQ(t.series, 5u);
  ASSERT_EQ(t.seeds.size(), 3u);
  EXPECT_NEAR(t.seeds[1].slope_by_gravity.at(1), 20, 1e-9);
  EXPECT_NEAR(t.seeds[1].slope_by_gravity.at(5), 0, 1e-9);
  EXPECT_NEAR(t.seeds[1].mean, 10, 1e-9);
  EXPECT_FALSE(t.seeds[2].slope_by_gravity.contains(5));
  EXPECT_NEAR(t.seeds[2].mean, 30, 1e-9);
  EXPECT_EQ(t.slope.n, 3u);
  EXPECT_NEAR(t.slope.mean, 50.0 / 3, 1e-9);
  EXPECT_NEAR(t.slope.sd, std::sqrt(400.0 / 3), 1e-9);
  // t = (50 / 3) / (sqrt(400 / 3) / sqrt(3)) = 2.5, short of 2.92 (2 degrees of freedom).
  EXPECT_NEAR(t.slopeT(), 2.5, 1e-9);
  EXPECT_FALSE(t.rises());
  // What is ruled out: mean + 2.919986 x standard error (20 / 3).
  EXPECT_NEAR(slopeUpperBound(t.slope), 50.0 / 3 + 2.919986 * 20.0 / 3, 1e-5);
  EXPECT_TRUE(std::isinf(slopeUpperBound({.mean = 1, .sd = 0, .n = 1})));

  const std::string md = toMarkdown(dampingTrendSection(s));
  EXPECT_NE(md.find("### terrestrial, every gravity together"), std::string::npos) << md;
  EXPECT_EQ(md.find("### lunar, every gravity together"), std::string::npos) << md;
  EXPECT_NE(md.find("| seed | slope at g = 1 | slope at g = 5 | mean slope per 0.1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | +3.00 |  | +3.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Mean slope +1.67 +/- 1.15 deg per 0.1 of damping over 3 seeds (standard error 0.67; t = 2.50 "
                    "against 2.92): no rise at 95 % confidence; a rise steeper than +3.61 deg per 0.1 is ruled out"),
            std::string::npos)
      << md;
  // Each gravity's own verdict carries its bound too: at 1 g, 2 +/- 1 per 0.1 over 3 seeds.
  EXPECT_NE(md.find("t = 3.46 against 2.92): it rises with damping."), std::string::npos) << md;

  // Seed 3 at slope 10 at both gravities: the seeds' means are 10, 10, 10, no scatter: a rise.
  StudyData same = s;
  same.runs.erase(std::remove_if(same.runs.begin(), same.runs.end(),
                                 [](const StudyRun& r) { return r.seed == "3"; }),
                  same.runs.end());
  for (double g : {1.0, 5.0})
    for (double xi : {0.1, 0.4, 0.7}) same.runs.push_back(reposeRun("terrestrial", "3", g, xi, 25 + 10 * xi + g));
  const auto rising = pooledDampingTrends(same);
  ASSERT_EQ(rising.size(), 1u);
  EXPECT_NEAR(rising[0].slope.sd, 0, 1e-9);
  EXPECT_TRUE(rising[0].rises());
}

TEST(Calibration, GravityTrendIsEachSeedsSlopeAgainstLogGOnTheDampingsItHasEverywhere) {
  StudyData s;
  s.scenario = "repose";
  s.environments = {"terrestrial", "lunar"};
  s.gravities = {0.1, 1, 10};  // log10 g = -1, 0, 1
  s.seeds = {"1", "2", "3", "4"};
  s.extra_axes = {"repose.damping_ratio"};
  auto add = [&](const std::string& env, const std::string& seed, double g, double xi, double angle,
                 bool settled = true) { s.runs.push_back(reposeRun(env, seed, g, xi, angle, settled)); };
  // Terrestrial: every seed gains 2 deg per decade of g from its own level; the damping adds
  // 10 deg per unit. Seed 1 lacks xi = 0.7 at 10 g, so its means are over 0.1 and 0.4 alone.
  for (const std::string seed : {"1", "2", "3"})
    for (double g : {0.1, 1.0, 10.0})
      for (double xi : {0.1, 0.4, 0.7})
        if (!(seed == "1" && g == 10.0 && xi == 0.7))
          add("terrestrial", seed, g, xi, 20 + std::stoi(seed) + 2 * std::log10(g) + 10 * xi);
  add("terrestrial", "2", 1.0, 0.2, 5, false);  // not settled: left out
  add("terrestrial", "4", 1.0, 0.4, 40);        // one gravity only: no trend, left out
  // Lunar: slopes +1, -1 and 0 deg per decade of g; no dependence.
  for (double g : {0.1, 1.0, 10.0}) {
    add("lunar", "1", g, 0.4, 30 + std::log10(g));
    add("lunar", "2", g, 0.4, 30 - std::log10(g));
    add("lunar", "3", g, 0.4, 30);
  }

  const auto trends = gravityTrends(s);
  ASSERT_EQ(trends.size(), 2u);
  const GravityTrend& t = trends[0];
  EXPECT_EQ(t.label, "terrestrial");
  EXPECT_EQ(t.gravities, (std::vector<double>{0.1, 1, 10}));
  ASSERT_EQ(t.seeds.size(), 3u);
  EXPECT_EQ(t.seeds[0].dampings, (std::vector<double>{0.1, 0.4}));
  EXPECT_EQ(t.seeds[1].dampings, (std::vector<double>{0.1, 0.4, 0.7}));
  EXPECT_NEAR(t.seeds[0].angle_by_gravity.at(10), 21 + 2 + 2.5, 1e-9);  // 21 + 2 log10 10 + 10 x 0.25
  EXPECT_NEAR(t.seeds[1].angle_by_gravity.at(1), 22 + 4, 1e-9);         // 22 + 10 x 0.4
  for (const auto& st : t.seeds) {
    EXPECT_NEAR(st.fit.slope, 2, 1e-9) << st.seed;
    EXPECT_NEAR(st.fit.r2, 1, 1e-12);
  }
  EXPECT_EQ(t.slope.n, 3u);
  EXPECT_NEAR(t.slope.mean, 2, 1e-9);
  EXPECT_NEAR(t.angle_by_gravity.at(0.1).mean, (21.5 + 24 + 25) / 3, 1e-9);  // 21 + 2 x -1 + 10 x 0.25 for seed 1
  EXPECT_TRUE(t.depends());

  const GravityTrend& l = trends[1];
  EXPECT_EQ(l.label, "lunar");
  EXPECT_EQ(l.slope.n, 3u);
  EXPECT_NEAR(l.slope.mean, 0, 1e-9);
  EXPECT_NEAR(l.slope.sd, 1, 1e-9);
  EXPECT_FALSE(l.depends());
  // Two-sided: a fall counts as much as a rise. Three seeds of mean -2, sd 1: |t| = 3.46 over
  // 4.30 (t's 97.5th percentile, 2 degrees of freedom) is no dependence; sd 0.5 (|t| = 6.9) is.
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.302653, 1e-6);
  GravityTrend fall;
  fall.slope = {.mean = -2, .sd = 1, .n = 3};
  EXPECT_FALSE(fall.depends());
  fall.slope.sd = 0.5;
  EXPECT_TRUE(fall.depends());

  const std::string md = toMarkdown(gravityTrendSection(s));
  EXPECT_NE(md.find("| seed | g = 0.1 | g = 1 | g = 10 | dampings averaged | slope per decade of g |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 21.5 | 23.5 | 25.5 | 0.1, 0.4 | +2.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("over 3 seeds (standard error 0.00; |t| = inf against 4.30): the angle depends on gravity."),
            std::string::npos) << md;
  EXPECT_NE(md.find("(standard error 0.58; |t| = 0.00 against 4.30): no dependence on gravity at 95 % confidence."),
            std::string::npos) << md;
}

TEST(Calibration, ChoiceEffectPairsEachRunWithItsPartnerAtTheAxissFirstValue) {
  StudyData s;
  s.scenario = "repose";
  s.environments = {"terrestrial"};
  s.gravities = {5};
  s.seeds = {"1", "2", "3"};
  s.extra_axes = {"material.rolling_kappa", "material.stiffness_is"};
  // kappa 1 adds 1.0, 1.5 and 2.0 deg on seeds 1-3 in both readings (a clear effect); per ball
  // takes 3 deg off seeds 1 and 2 but adds 3 to seed 3 (a scatter that hides its mean).
  // Seed 3 at kappa 1 per ball has not settled, so it pairs with nothing.
  const std::map<std::string, double> level{{"1", 26}, {"2", 27}, {"3", 25}}, kappa_gain{{"1", 1}, {"2", 1.5}, {"3", 2}};
  for (const std::string kappa : {"0.5", "1"})
    for (const std::string stiffness : {"contact", "per_ball"})
      for (const std::string seed : {"1", "2", "3"}) {
        const double angle = level.at(seed) + (kappa == "1" ? kappa_gain.at(seed) : 0) +
                             (stiffness == "per_ball" ? (seed == "3" ? 3 : -3) : 0);
        StudyRun r = reposeRun("terrestrial", seed, 5, 0.4, angle, !(kappa == "1" && stiffness == "per_ball" && seed == "3"));
        r.summary["material.rolling_kappa"] = kappa;
        r.summary["material.stiffness_is"] = stiffness;
        s.runs.push_back(r);
      }

  const auto effects = choiceEffects(s);
  ASSERT_EQ(effects.size(), 2u);
  const ChoiceEffect& k = effects[0];
  EXPECT_EQ(k.axis, "material.rolling_kappa");
  EXPECT_EQ(k.reference, "0.5");
  EXPECT_EQ(k.value, "1");
  ASSERT_EQ(k.pairs.size(), 5u);
  EXPECT_EQ(k.pairs[3].context, "terrestrial, g = 5, per_ball");
  EXPECT_EQ(k.pairs[3].seed, "1");
  EXPECT_NEAR(k.pairs[3].at_reference, 23, 1e-12);
  EXPECT_NEAR(k.pairs[3].at_value, 24, 1e-12);
  EXPECT_NEAR(k.pairs[3].difference, 1, 1e-12);
  EXPECT_FALSE(k.relative);
  EXPECT_NEAR(k.difference.mean, 1.4, 1e-12);           // 1, 1.5, 2, 1, 1.5
  EXPECT_NEAR(k.difference.sd, std::sqrt(0.175), 1e-12);
  EXPECT_NEAR(k.t(), 1.4 / (std::sqrt(0.175) / std::sqrt(5.0)), 1e-9);  // 7.48
  EXPECT_NEAR(k.tCritical(), 2.776445, 1e-6);           // two-sided 95 %, 4 degrees of freedom
  EXPECT_NEAR(k.seed_difference.mean, 1.5, 1e-12);      // seeds 1, 1.5, 2
  EXPECT_NEAR(k.seed_difference.sd, 0.5, 1e-12);
  EXPECT_EQ(k.seed_difference.n, 3u);
  EXPECT_NEAR(k.seedT(), 1.5 / (0.5 / std::sqrt(3.0)), 1e-9);  // 5.20
  EXPECT_NEAR(k.seedTCritical(), 4.302653, 1e-6);
  EXPECT_TRUE(k.differs());
  EXPECT_FALSE(k.pairsAlone());

  const ChoiceEffect& b = effects[1];
  EXPECT_EQ(b.axis, "material.stiffness_is");
  EXPECT_EQ(b.value, "per_ball");
  ASSERT_EQ(b.pairs.size(), 5u);
  EXPECT_EQ(b.pairs[0].context, "terrestrial, g = 5, kappa 0.5");
  EXPECT_NEAR(b.difference.mean, -1.8, 1e-12);  // -3, -3, +3, -3, -3
  EXPECT_NEAR(b.difference.sd, std::sqrt(7.2), 1e-12);
  EXPECT_FALSE(b.differs());  // |t| = 1.50
  EXPECT_NEAR(b.seed_difference.mean, -1, 1e-12);  // seeds -3, -3, +3
  // With a tenth of the scatter the pairs would count, but not the seeds, whose means still
  // disagree: a seed's pairs are not independent of one another, so no effect.
  ChoiceEffect tight = b;
  tight.difference.sd /= 10;
  EXPECT_FALSE(tight.differs());
  EXPECT_TRUE(tight.pairsAlone());
  // With the seeds' scatter a tenth too, it counts; with one seed the pairs are all there is.
  tight.seed_difference.sd /= 10;
  EXPECT_TRUE(tight.differs());
  ChoiceEffect one_seed = b;
  one_seed.difference.sd /= 10;
  one_seed.seed_difference = {.mean = -3, .sd = 0, .n = 1};
  EXPECT_TRUE(one_seed.differs());

  const std::string md = toMarkdown(choiceEffectSection(s));
  EXPECT_NE(md.find("| runs | seed | kappa 0.5 (deg) | kappa 1 (deg) | difference (deg) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| terrestrial, g = 5, per_ball | 2 | 24.0 | 25.5 | +1.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Mean difference +1.40 +/- 0.42 deg over 5 pairs (standard error 0.19; |t| = 7.48 against 2.78); "
                    "seed by seed +1.50 +/- 0.50 deg over 3 seeds (|t| = 5.20 against 4.30): the choice moves the angle."),
            std::string::npos) << md;
  EXPECT_NE(md.find("|t| = 1.50 against 2.78); seed by seed -1.00 +/- 3.46 deg over 3 seeds (|t| = 0.50 against 4.30): "
                    "no effect on the angle detected at 95 % confidence."),
            std::string::npos) << md;

  // A study without another swept axis has no such section.
  StudyData plain = s;
  plain.extra_axes.clear();
  EXPECT_TRUE(choiceEffects(plain).empty());
  EXPECT_TRUE(choiceEffectSection(plain).empty());
}

TEST(Calibration, BiaxialChoiceEffectIsTheRelativeChangeOfThePeakOnTheSameSeedAndConfinement) {
  StudyData s;
  s.scenario = "biaxial";
  s.environments = {"terrestrial"};
  s.gravities = {1};
  s.seeds = {"1", "2", "3"};
  s.extra_axes = {"biaxial.confining_kPa", "material.rolling_kappa"};
  // kappa 1 raises the peak by 8, 10 and 12 % on seeds 1-3 at both confining stresses.
  const std::map<std::string, double> gain{{"1", 1.08}, {"2", 1.10}, {"3", 1.12}};
  for (const std::string kappa : {"0.5", "1"})
    for (double s3 : {10.0, 40.0})
      for (const std::string seed : {"1", "2", "3"}) {
        const double q = 3.5 * s3 * (1 + 0.05 * std::stoi(seed)) * (kappa == "1" ? gain.at(seed) : 1.0);
        StudyRun r = run("terrestrial", {{"confining_kPa", fmt::format("{:g}", s3)},
                                         {"peak_deviator_kPa", fmt::format("{:.17g}", q)},
                                         {"biaxial.confining_kPa", fmt::format("{:g}", s3)},
                                         {"material.rolling_kappa", kappa}});
        r.seed = seed;
        s.runs.push_back(r);
      }
  const auto effects = choiceEffects(s);
  ASSERT_EQ(effects.size(), 1u);  // the confining stress is a condition, not a choice
  const ChoiceEffect& k = effects[0];
  EXPECT_EQ(k.axis, "material.rolling_kappa");
  EXPECT_TRUE(k.relative);
  ASSERT_EQ(k.pairs.size(), 6u);
  EXPECT_EQ(k.pairs[0].context, "terrestrial, confining_kPa 10");  // a biaxial sample feels no gravity
  EXPECT_NEAR(k.pairs[0].at_reference, 35 * 1.05, 1e-9);
  EXPECT_NEAR(k.pairs[0].difference, 8, 1e-9);
  EXPECT_NEAR(k.difference.mean, 10, 1e-9);
  EXPECT_NEAR(k.difference.sd, std::sqrt(3.2), 1e-9);
  EXPECT_TRUE(k.differs());
  const std::string md = toMarkdown(choiceEffectSection(s));
  EXPECT_NE(md.find("| runs | seed | kappa 0.5 (kPa) | kappa 1 (kPa) | difference (%) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Mean difference +10.00 +/- 1.79 % over 6 pairs"), std::string::npos) << md;
  EXPECT_NE(md.find("the choice moves the peak deviator."), std::string::npos) << md;
  // A cutting study has no choices section.
  StudyData cutting = s;
  cutting.scenario = "cutting";
  EXPECT_TRUE(choiceEffects(cutting).empty());
}
