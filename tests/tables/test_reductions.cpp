// Series reductions on synthetic series with known answers: moving average, initial peak,
// interpolation, linear fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tables/reductions.hpp"

using namespace regolith::tables;

namespace {
std::vector<double> grid(int n, double dx) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = i * dx;
  return x;
}
}  // namespace

TEST(Reductions, MovingAverageOfALineIsTheLineAwayFromTheEnds) {
  const auto x = grid(101, 0.001);
  std::vector<double> y;
  for (double xi : x) y.push_back(3.0 + 2.0 * xi);
  const auto s = movingAverage(x, y, 0.0101);  // 11 points: i-5..i+5
  for (int i = 5; i < 96; ++i) EXPECT_NEAR(s[i], y[i], 1e-12) << i;
  // At the ends the window is truncated: the first point averages points 0..5.
  EXPECT_NEAR(s[0], 3.0 + 2.0 * 0.0025, 1e-12);
  EXPECT_EQ(movingAverage(x, y, 0.0), y);
}

TEST(Reductions, MovingAverageRemovesAnAlternatingWiggle) {
  const auto x = grid(200, 1e-4);
  std::vector<double> y;
  for (int i = 0; i < 200; ++i) y.push_back(10.0 + (i % 2 ? 1.0 : -1.0));
  const auto s = movingAverage(x, y, 2e-4 * 1.0001 * 2);  // 5 points: residual +-1/5
  for (int i = 2; i < 198; ++i) EXPECT_NEAR(std::abs(s[i] - 10.0), 0.2, 1e-12) << i;
}

TEST(Reductions, InitialPeakIsTheFirstTruePeak) {
  // A hump at x = 0.3 (height 5) dropping to 3, then a higher rise (to 15) later: the initial
  // peak is the first hump, not the global maximum.
  const auto x = grid(1001, 0.001);
  std::vector<double> y;
  for (double xi : x) {
    const double hump = std::exp(-std::pow((xi - 0.3) / 0.08, 2));
    y.push_back(xi <= 0.3 ? 5.0 * hump : 3.0 + 2.0 * hump + (xi > 0.7 ? 40.0 * (xi - 0.7) : 0.0));
  }
  const Peak p = initialPeak(x, y, 0.1);
  EXPECT_TRUE(p.found);
  EXPECT_NEAR(p.x, 0.3, 1e-9);
  EXPECT_NEAR(p.value, 5.0, 1e-9);
}

TEST(Reductions, AWiggleSmallerThanTheDropIsNoPeak) {
  const auto x = grid(101, 0.01);
  std::vector<double> y;
  for (double xi : x) y.push_back(1.0 + xi + 0.02 * std::sin(60 * xi));  // rising with 2 % wiggles
  const Peak p = initialPeak(x, y, 0.1);
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.index, static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin()));  // the global max
}

TEST(Reductions, AnInitialFallIsNotAPeak) {
  // Starts high (e.g. a truncated smoothing window), falls, then peaks at x = 5.
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> y = {9, 8, 4, 5, 7, 8, 6, 5, 9};
  const Peak p = initialPeak(x, y, 0.2);
  EXPECT_TRUE(p.found);
  EXPECT_EQ(p.index, 5u);
}

TEST(Reductions, InterpolateAt) {
  const std::vector<double> x = {0, 1, 3}, y = {0, 10, 30};
  EXPECT_DOUBLE_EQ(interpolateAt(x, y, 2.0), 20.0);
  EXPECT_DOUBLE_EQ(interpolateAt(x, y, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(interpolateAt(x, y, 0.0), 0.0);
  EXPECT_TRUE(std::isnan(interpolateAt(x, y, 3.5)));
}

TEST(Reductions, LinearFitRecoversALineAndScoresNoise) {
  const std::vector<double> g = {0.1667, 0.5, 1, 2, 5};
  std::vector<double> y;
  for (double x : g) y.push_back(120.0 * x + 35.0);
  const LinearFit f = linearFit(g, y);
  EXPECT_NEAR(f.slope, 120.0, 1e-9);
  EXPECT_NEAR(f.intercept, 35.0, 1e-9);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  // Residuals +-e about the line: r2 = 1 - SS_res/SS_tot, computed by hand.
  const std::vector<double> x2 = {0, 1, 2, 3}, y2 = {1, 2, 5, 6};  // slope 1.8, intercept 0.8
  const LinearFit f2 = linearFit(x2, y2);
  EXPECT_NEAR(f2.slope, 1.8, 1e-12);
  EXPECT_NEAR(f2.intercept, 0.8, 1e-12);
  EXPECT_NEAR(f2.r2, 1.0 - 0.8 / 17.0, 1e-12);
}

TEST(Reductions, MeanSpread) {
  const MeanSpread m = meanSpread({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.sd, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_EQ(meanSpread({7.0}).sd, 0.0);
}

TEST(Reductions, CentredMovingAverageOfALineIsTheLineEverywhere) {
  // Each value is the mean of a window centred on its own point, narrowed near the ends: a
  // line comes back exactly, the ends included (the plain version is off by slope * h/2 there).
  const auto x = grid(101, 0.001);
  std::vector<double> y;
  for (double xi : x) y.push_back(3.0 + 2.0 * xi);
  const auto s = centredMovingAverage(x, y, 0.0101);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s[i], y[i], 1e-12) << i;
  EXPECT_EQ(s.front(), y.front());  // no room for a window: the point itself
  EXPECT_EQ(centredMovingAverage(x, y, 0.0), y);
}

TEST(Reductions, AnEarlyPeakIsFoundInsideTheFirstHalfWindow) {
  // A tent peaking at x_p = 0.6 mm (rising from 0 at s = 0, back to 0 at 1.2 mm), then a long
  // rise to twice its height: with the paper's 2 mm window (h = 1 mm > x_p) the plain moving
  // average starts by falling (each early window reaches past the tent), and the peak it then
  // finds is 0.49 mm past the tent's top (1.09 mm); the centred one finds it before. Continuum answer for the centred window on this
  // tent: M(x) = a (2 x_p - x - x_p^2 / (2x)) for x_p/2 <= x <= x_p, largest at x_p/sqrt(2),
  // where it is (2 - sqrt(2)) a x_p: the narrowing window resolves the peak to 0.71 x_p.
  const double dx = 1e-5, xp = 6e-4, a = 1e5;  // 0.01 mm rows; tent height a x_p = 60
  const auto x = grid(2001, dx);               // 20 mm
  std::vector<double> y;
  for (double xi : x)
    y.push_back(xi <= 2 * xp ? a * std::min(xi, 2 * xp - xi) : 120.0 * (xi - 2 * xp) / (0.02 - 2 * xp));
  const auto plain = movingAverage(x, y, 2e-3);
  EXPECT_LT(plain[1], plain[0]);  // falls from the start: the tent is averaged away
  const Peak missed = initialPeak(x, plain, 0.1);
  EXPECT_GT(missed.x, xp + 0.4e-3);  // the plain average shifts it by nearly half a window
  const auto centred = centredMovingAverage(x, y, 2e-3);
  const Peak p = initialPeak(x, centred, 0.1);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.x, xp / std::sqrt(2.0), 2 * dx);
  EXPECT_NEAR(p.value, (2 - std::sqrt(2.0)) * a * xp, 0.01 * a * xp);
}

TEST(Reductions, TheSmoothedMaximumLeavesOutTheLastHalfWindowWhereTheWindowShrinksToRawSamples) {
  // A plateau of 50 with +-5 noise and one raw sample of 500 at the very end (a stick-slip
  // event at the moment the run stops): the centred smoothing leaves the last point raw, so
  // the plain maximum of the smoothed series is that sample. Leaving out the last half window
  // (here 0.5 mm: the 5 points before the end and the end) the maximum is the plateau's, and a
  // real bump of 80 half-way through is found as it is.
  const auto x = grid(201, 1e-4);  // 0 .. 20 mm
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(50.0 + (i % 2 ? 5.0 : -5.0));
  y.back() = 500.0;
  const double w = 1.05e-3;
  const auto smooth = centredMovingAverage(x, y, w);
  EXPECT_EQ(smooth.back(), 500.0);
  EXPECT_EQ(*std::max_element(smooth.begin(), smooth.end()), 500.0);
  EXPECT_LT(smooth[smoothedMaximumAt(x, smooth, w)], 56.0);
  EXPECT_GT(smooth[smoothedMaximumAt(x, smooth, w)], 50.0);
  EXPECT_LE(smoothedMaximumAt(x, smooth, w), 195u);
  for (std::size_t i = 90; i <= 110; ++i) y[i] = 80.0;  // a bump 2 mm wide at 10 mm
  const auto bumped = centredMovingAverage(x, y, w);
  EXPECT_DOUBLE_EQ(bumped[smoothedMaximumAt(x, bumped, w)], 80.0);
  EXPECT_EQ(smoothedMaximumAt(x, bumped, w), 95u);  // the first of the whole windows inside the bump
  // No window: the raw series' maximum, end included; shorter than half a window: its maximum.
  EXPECT_EQ(smoothedMaximumAt(x, y, 0.0), 200u);
  EXPECT_EQ(smoothedMaximumAt({0.0, 1e-4}, {3.0, 4.0}, 1e-3), 1u);
}

TEST(Reductions, TheSmoothedMaximumIsNeverBelowAnEarlyInitialPeak) {
  // The start stays in: a tent peaking at 0.6 mm inside the first half window, then a plateau
  // below it; the initial peak and the maximum are the same point.
  const double dx = 1e-5, xp = 6e-4, a = 1e5;
  const auto x = grid(2001, dx);
  std::vector<double> y;
  for (double xi : x) y.push_back(xi <= 2 * xp ? a * std::min(xi, 2 * xp - xi) : 10.0);
  const auto smooth = centredMovingAverage(x, y, 2e-3);
  const Peak p = initialPeak(x, smooth, 0.1);
  ASSERT_TRUE(p.found);
  EXPECT_EQ(smoothedMaximumAt(x, smooth, 2e-3), p.index);
}

TEST(Reductions, WindowStatIsTheMeanAndSpreadOfThePointsInTheWindow) {
  const auto x = grid(11, 0.001);  // 0 .. 10 mm
  const std::vector<double> y = {9, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9};
  const MeanSpread w = windowStat(x, y, 0.001, 0.005);  // points 1..5
  EXPECT_EQ(w.n, 5u);
  EXPECT_DOUBLE_EQ(w.mean, 3.0);
  EXPECT_DOUBLE_EQ(w.sd, std::sqrt(2.5));
  EXPECT_EQ(windowStat(x, y, 0.02, 0.03).n, 0u);
}
