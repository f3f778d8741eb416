#include "studies/bench_bed.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/bed_io.hpp"
#include "core/counter_rng.hpp"
#include "core/world.hpp"

namespace regolith::studies {

namespace {

constexpr double kPitch = 2.0e-3;  // the largest diameter: lattice neighbours never overlap
constexpr int kRows = 98;          // about 0.17 m of lattice, 0.15 m once settled
// In the cached block's name: a change to how blocks are deposited must not reuse old files.
constexpr int kProcedureVersion = 1;

// The block's bin width for `disks` on the lattice.
double blockWidth(std::int64_t disks) {
  const std::int64_t columns = (disks + kRows - 1) / kRows;
  return static_cast<double>(columns) * kPitch + 0.5 * kPitch;
}

}  // namespace

core::Particles depositBenchBlock(std::int64_t disks, std::uint64_t seed, int threads, double* width) {
  if (disks < 100) throw std::invalid_argument(fmt::format("a bench bed needs at least 100 disks, not {}", disks));
  // Table 1, but frictionless disks: they pack as densely as the paper's ground (coordination
  // about 3.7) instead of locking up loose.
  core::Material material;
  material.friction = 0.0;
  core::World world(material, core::builtinEnvironment("terrestrial"));
  const std::int64_t columns = (disks + kRows - 1) / kRows;
  const double w = blockWidth(disks);
  auto& p = world.particles();
  for (std::int64_t k = 0; k < disks; ++k) {
    const auto id = static_cast<std::uint32_t>(k);
    const std::int64_t row = k / columns, col = k % columns;
    const double x = 0.5 * kPitch + col * kPitch + (row % 2 ? 0.5 * kPitch : 0.0);
    const double y = 0.5 * kPitch + row * kPitch * std::sqrt(3.0) / 2.0;
    const double r = 0.75e-3 + 0.25e-3 * core::counterUniform(seed, 0, id);
    const std::size_t i = p.add(id, x, y, r, material.density, material.thickness);
    p.vx[i] = 0.01 * (2.0 * core::counterUniform(seed, 1, id) - 1.0);
    p.vy[i] = 0.01 * (2.0 * core::counterUniform(seed, 2, id) - 1.0);
  }
  const double top = 0.3;
  world.addWall({.name = "floor", .a = {0.0, 0.0}, .b = {w, 0.0}, .surface = {.friction = 1.0}});
  world.addWall({.name = "left", .a = {0.0, 0.0}, .b = {0.0, top}, .surface = {.friction = 0.0}});
  world.addWall({.name = "right", .a = {w, 0.0}, .b = {w, top}, .surface = {.friction = 0.0}});
  world.setGravity({0.0, -9.8});
  world.setTimeStep(1.0e-6);
  world.setSkin(0.1 * world.particles().minRadius());
  world.setThreads(threads);
  world.prepare();
  constexpr std::int64_t kChunk = 5000;
  double v_max = INFINITY;
  while (world.time() < 0.5 && !(world.time() >= 0.05 && v_max < 5e-3)) {
    world.run(kChunk);
    v_max = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) v_max = std::max(v_max, std::hypot(p.vx[i], p.vy[i]));
    spdlog::info("bench bed: depositing {} disks, t = {:.3f} s, fastest {:.2e} m/s", disks, world.time(), v_max);
  }
  if (width) *width = w;
  core::Particles settled;
  for (std::size_t i = 0; i < p.size(); ++i)
    settled.add(p.id[i], p.x[i], p.y[i], p.r[i], material.density, material.thickness);
  return settled;
}

BenchBed benchBed(std::int64_t n, std::uint64_t seed, const std::string& cache_dir, int threads,
                  std::int64_t block_max) {
  if (n < 100) throw std::invalid_argument(fmt::format("--generate {}: a bench bed needs at least 100 disks", n));
  BenchBed bed;
  bed.tiles = (n + block_max - 1) / block_max;
  bed.block = (n + bed.tiles - 1) / bed.tiles;
  const double w = blockWidth(bed.block);
  std::filesystem::create_directories(cache_dir);
  bed.block_file = (std::filesystem::path(cache_dir) / fmt::format("block-v{}-{}-seed{}.csv", kProcedureVersion, bed.block, seed)).string();
  const core::Material material;
  core::Particles block;
  if (std::filesystem::exists(bed.block_file)) {
    block = core::loadBedCsv(bed.block_file, material.density, material.thickness);
  } else {
    double width = 0;
    block = depositBenchBlock(bed.block, seed, threads, &width);
    core::saveBedCsv(bed.block_file, block);
    bed.generated_now = true;
  }
  for (std::int64_t t = 0; t < bed.tiles; ++t)
    for (std::size_t i = 0; i < block.size(); ++i)
      bed.particles.add(static_cast<std::uint32_t>(t * bed.block + block.id[i]), block.x[i] + t * w, block.y[i],
                        block.r[i], material.density, material.thickness);
  bed.width = bed.tiles * w;
  return bed;
}

}  // namespace regolith::studies
