#pragma once
// Benchmark beds the project makes itself, of any size: one block of disks (diameters uniform
// in 1.5-2.0 mm, the paper's) deposited under gravity by the engine until at rest, then laid
// side by side as many times as the size asks, so that every size is the same ground and only
// the count changes. Deterministic by seed; the block is cached as CSV.
#include <cstdint>
#include <string>

#include "core/particles.hpp"

namespace regolith::studies {

struct BenchBed {
  core::Particles particles;
  double width = 0;           // the bin: x in [0, width]
  std::int64_t block = 0;     // disks in one deposited block
  std::int64_t tiles = 0;     // blocks side by side
  std::string block_file;     // where the block is cached
  bool generated_now = false; // false: read from the cache
};

// Disks per block at most; a bed of n disks is ceil(n / kBenchBlockMax) blocks of equal size.
inline constexpr std::int64_t kBenchBlockMax = 10000;

// The deposit of one block, as the bench bed generator makes it: a hexagonal lattice of pitch
// 2 mm, 98 rows, released with small random velocities in a bin (floor mu 1.0, smooth sides),
// 1 g and Table 1's terrestrial law with frictionless disks (so that they pack densely) at
// dt = 1 us, stepped until the fastest disk is below 5 mm/s (at least 0.05 s, at most 0.5 s).
core::Particles depositBenchBlock(std::int64_t disks, std::uint64_t seed, int threads, double* width);

// About n disks (blocks x block >= n, within one per block; blocks of at most block_max): from
// `cache_dir`'s block when it is there, else deposited now and cached.
BenchBed benchBed(std::int64_t n, std::uint64_t seed, const std::string& cache_dir, int threads,
                  std::int64_t block_max = kBenchBlockMax);

}  // namespace regolith::studies
