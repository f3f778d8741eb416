// The benchmark beds the project makes: a deposited block at rest and dense, tiled side by side
// without overlaps at the seams, the same bits from the cache as when made.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <set>

#include <unistd.h>

#include "core/neighbor.hpp"
#include "studies/bench_bed.hpp"

using namespace regolith::core;
using namespace regolith::studies;

namespace {

// Largest overlap between any two disks, as a fraction of the smaller radius.
double worstOverlap(const Particles& p) {
  const PairList pairs = buildPairList(p, 0.0, 1);
  double worst = 0.0;
  for (std::size_t s = 0; s < pairs.size(); ++s) {
    const std::uint32_t i = pairs.first[s], j = pairs.second[s];
    const double overlap = p.r[i] + p.r[j] - std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    worst = std::max(worst, overlap / std::min(p.r[i], p.r[j]));
  }
  return worst;
}

}  // namespace

TEST(BenchBed, TwoBlocksSideBySideAreOneSettledDenseGroundAndTheCacheGivesTheSameBits) {
  const auto cache = std::filesystem::temp_directory_path() / ("regolith_bench_bed_" + std::to_string(::getpid()));
  const BenchBed made = benchBed(999, 7, cache.string(), 2, 500);
  EXPECT_TRUE(made.generated_now);
  EXPECT_EQ(made.tiles, 2);
  EXPECT_EQ(made.block, 500);
  const Particles& p = made.particles;
  ASSERT_EQ(p.size(), 1000u);

  std::set<std::uint32_t> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(ids.size(), p.size()) << "ids are unique across blocks";
  double left = INFINITY, right = -INFINITY, top = 0.0, area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    left = std::min(left, p.x[i] - p.r[i]);
    right = std::max(right, p.x[i] + p.r[i]);
    top = std::max(top, p.y[i] + p.r[i]);
    area += M_PI * p.r[i] * p.r[i];
    EXPECT_GE(p.r[i], 0.75e-3);
    EXPECT_LE(p.r[i], 1.0e-3);
    EXPECT_GE(p.y[i] - p.r[i], -1e-6) << "above the floor";
  }
  EXPECT_GT(left, -1e-6);
  EXPECT_LT(right, made.width + 1e-6);
  // At rest under gravity, overlaps are of the weight's order (m g H / kn ~ 1e-4 r), and the
  // seam between the blocks adds none: two wall contacts meet there.
  EXPECT_LT(worstOverlap(p), 0.01);
  // Dense: a settled 2D packing of these disks fills ~0.8 of the bin below its top.
  const double solid = area / (made.width * top);
  EXPECT_GT(solid, 0.75);
  EXPECT_LT(solid, 0.90);
  // The second block is the first moved by the block's width.
  EXPECT_EQ(p.y[500], p.y[0]);
  EXPECT_DOUBLE_EQ(p.x[500] - p.x[0], 0.5 * made.width);

  const BenchBed again = benchBed(999, 7, cache.string(), 1, 500);
  EXPECT_FALSE(again.generated_now) << "read from the cache";
  ASSERT_EQ(again.particles.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(again.particles.x[i]), std::bit_cast<std::uint64_t>(p.x[i]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(again.particles.y[i]), std::bit_cast<std::uint64_t>(p.y[i]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(again.particles.r[i]), std::bit_cast<std::uint64_t>(p.r[i]));
  }
  std::filesystem::remove_all(cache);
}

TEST(BenchBed, RefusesTooFewDisks) { EXPECT_THROW(benchBed(10, 1, "unused", 1), std::invalid_argument); }
