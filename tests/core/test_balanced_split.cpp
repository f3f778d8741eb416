// The split of a loop among threads that follows their measured times: ranges that tile the
// items, an equal start, and convergence to equal times when one thread is slower per item.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "core/balanced_split.hpp"

using regolith::core::BalancedSplit;

namespace {

// Ranges of every thread, in order.
std::vector<std::pair<std::size_t, std::size_t>> ranges(const BalancedSplit& s, int threads) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (int t = 0; t < threads; ++t) out.push_back(s.range(t));
  return out;
}

// One step in which thread t spends cost[t] seconds per item of its range.
void timedStep(BalancedSplit& s, int threads, std::size_t n, const std::vector<double>& cost) {
  s.prepare(threads, n);
  for (int t = 0; t < threads; ++t) {
    const auto [lo, hi] = s.range(t);
    s.record(t, cost[static_cast<std::size_t>(t)] * static_cast<double>(hi - lo));
  }
  s.rebalance();
}

}  // namespace

TEST(BalancedSplit, StartsEqualOnGrainBoundariesAndTilesTheItems) {
  BalancedSplit s(8);
  s.prepare(2, 100);
  EXPECT_EQ(ranges(s, 2), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 48}, {48, 100}}));
  BalancedSplit one;
  one.prepare(1, 37);
  EXPECT_EQ(one.range(0), (std::pair<std::size_t, std::size_t>{0, 37}));
  one.record(0, 1.0);
  one.rebalance();  // nothing to balance
  EXPECT_EQ(one.range(0), (std::pair<std::size_t, std::size_t>{0, 37}));
}

TEST(BalancedSplit, AThreadTwiceAsSlowPerItemEndsWithAThirdOfTheItems) {
  BalancedSplit s;
  for (int k = 0; k < 300; ++k) timedStep(s, 2, 3000, {2e-9, 1e-9});
  const auto [lo, hi] = s.range(0);
  EXPECT_EQ(lo, 0u);
  EXPECT_NEAR(static_cast<double>(hi), 1000.0, 1.0);
  EXPECT_EQ(s.range(1), (std::pair<std::size_t, std::size_t>{hi, 3000}));
  // A new neighbour list (another n) keeps the fractions; another thread count starts equal.
  s.prepare(2, 6000);
  EXPECT_NEAR(static_cast<double>(s.range(0).second), 2000.0, 2.0);
  s.prepare(3, 3000);
  EXPECT_EQ(ranges(s, 3), (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1000}, {1000, 2000}, {2000, 3000}}));
}

TEST(BalancedSplit, ThreeThreadsConvergeToEqualTimesAndStayContiguous) {
  BalancedSplit s(8);
  const std::vector<double> cost{1e-9, 3e-9, 2e-9};  // shares 6/11, 2/11, 3/11 at equal times
  for (int k = 0; k < 400; ++k) {
    timedStep(s, 3, 11000, cost);
    const auto r = ranges(s, 3);
    ASSERT_EQ(r.front().first, 0u);
    ASSERT_EQ(r.back().second, 11000u);
    for (std::size_t t = 1; t < r.size(); ++t) {
      ASSERT_EQ(r[t].first, r[t - 1].second) << k;
      ASSERT_LE(r[t].first, r[t].second) << k;
      ASSERT_EQ(r[t].first % 8, 0u) << k;
    }
  }
  const auto r = ranges(s, 3);
  EXPECT_NEAR(static_cast<double>(r[0].second), 6000.0, 8.0);
  EXPECT_NEAR(static_cast<double>(r[1].second), 8000.0, 8.0);
}

TEST(BalancedSplit, AStepWithoutEveryThreadsTimeLeavesTheSplitAlone) {
  BalancedSplit s;
  s.prepare(2, 1000);
  s.record(0, 5.0);  // thread 1 reported nothing
  s.rebalance();
  s.prepare(2, 1000);
  EXPECT_EQ(s.range(0), (std::pair<std::size_t, std::size_t>{0, 500}));
}
