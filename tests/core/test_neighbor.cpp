// The cell-list Verlet search against the brute-force oracle.
#include <gtest/gtest.h>

#include <random>

#include "core/neighbor.hpp"

using namespace regolith::core;

namespace {

Particles randomSet(int n, double box, double r_min, double r_max, unsigned seed) {
  Particles p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, box), rad(r_min, r_max);
  for (int k = 0; k < n; ++k) p.add(static_cast<std::uint32_t>(k), pos(rng), pos(rng), rad(rng), 2600);
  return p;
}

void expectSameLists(const PairList& a, const PairList& b) {
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(a.row_start, b.row_start);
}

}  // namespace

TEST(Neighbor, CellListEqualsBruteForceOnPolydisperseSets) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    // Radii spread 4:1, dense enough for many overlaps and near misses.
    const Particles p = randomSet(3000, 0.1, 0.5e-3, 2.0e-3, seed);
    const PairList oracle = bruteForcePairList(p, 2e-4);
    EXPECT_GT(oracle.size(), 3000u);
    for (const int threads : {1, 2, 4}) expectSameLists(buildPairList(p, 2e-4, threads), oracle);
  }
}

TEST(Neighbor, RunawayDiskDoesNotBreakTheGrid) {
  Particles p = randomSet(500, 0.02, 0.5e-3, 1.0e-3, 9);
  p.add(9999, 1e4, -3e3, 1e-3, 2600);  // far away: the grid coarsens instead of exploding
  expectSameLists(buildPairList(p, 1e-4, 2), bruteForcePairList(p, 1e-4));
}

TEST(Neighbor, SpatialOrderIsAPermutation) {
  const Particles p = randomSet(1000, 0.05, 0.5e-3, 1.0e-3, 4);
  auto order = spatialOrder(p, 2.1e-3);
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
}
