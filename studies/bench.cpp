#include "studies/bench.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <functional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/bed_io.hpp"
#include "core/state_hash.hpp"
#include "core/world.hpp"
#include "studies/bench_bed.hpp"

namespace regolith::studies {

namespace {
double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}
}  // namespace

int runBench(const BenchOptions& o) {
  if (o.generate == 0 && o.bed.empty()) {
    spdlog::error("regolith bench: give a bed, --generate N (one the project makes) or --bed FILE");
    return 2;
  }
  const core::Material material;  // Table 1
  core::World world(material, core::builtinEnvironment(o.environment));
  double width = o.width;
  std::string bed_name = o.bed;
  if (o.generate > 0) {
    BenchBed bed = benchBed(o.generate, o.seed, o.bed_cache, o.threads);
    width = bed.width;
    bed_name = fmt::format("generated n={} seed={} ({} x {} disks, {})", o.generate, o.seed, bed.tiles,
                           bed.block, bed.block_file);
    world.particles() = std::move(bed.particles);
  } else {
    world.particles() = core::loadBedCsv(o.bed, material.density, material.thickness);
  }
  if (!o.save_bed.empty()) core::saveBedCsv(o.save_bed, world.particles());
  const double r_min = world.particles().minRadius();
  world.setSkin(o.skin > 0 ? o.skin : 0.1 * r_min);
  world.setSortInterval(o.sort_interval);
  world.setThreads(o.threads);
  world.setPairKernel(core::pairKernelByName(o.kernel));
  world.setTimeStep(o.dt);
  world.setGravity({0.0, -9.8});

  // The bin: floor y = 0 (mu 1.0), frictionless sides x = 0 and x = width.
  const double top = 0.3;
  world.addWall({.name = "floor", .a = {0.0, 0.0}, .b = {width, 0.0}, .surface = {.friction = 1.0}});
  world.addWall({.name = "left", .a = {0.0, 0.0}, .b = {0.0, top}, .surface = {.friction = 0.0}});
  world.addWall({.name = "right", .a = {width, 0.0}, .b = {width, top}, .surface = {.friction = 0.0}});
  world.prepare();

  const std::size_t n = world.particles().size();
  const std::int64_t report_every = std::max<std::int64_t>(1, o.steps / 10);
  const std::string target = o.kernel != "simd" ? "none" : o.simd_target.empty() ? core::simdTarget() : o.simd_target;
  const auto t0 = std::chrono::steady_clock::now();
  std::function<void()> stepping = [&] {
    for (std::int64_t s = 0; s < o.steps; ++s) {
      world.step();
      if ((s + 1) % report_every == 0 && s + 1 < o.steps) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = static_cast<double>(n) * (s + 1) / el;
        spdlog::info("bench: step {}/{}, {:.3g} particle-steps/s, ETA {:.0f} s", s + 1, o.steps, rate,
                     (o.steps - s - 1) * n / rate);
      }
    }
  };
  if (o.simd_target.empty())
    stepping();
  else  // the same bits on every target; only the speed may differ
    core::withSimdTarget(o.simd_target, [](void* f) { (*static_cast<std::function<void()>*>(f))(); }, &stepping);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto e = world.energy();
  fmt::print("bed={}\n", bed_name);
  fmt::print("width={:.17g}\n", width);
  fmt::print("environment={}\n", o.environment);
  fmt::print("particles={}\n", n);
  fmt::print("steps={}\n", o.steps);
  fmt::print("threads={}\n", o.threads);
  fmt::print("kernel={}\n", o.kernel);
  fmt::print("simd_target={}\n", target);
  fmt::print("dt={:g}\n", o.dt);
  fmt::print("skin={:g}\n", world.skin());
  fmt::print("rebuilds={}\n", world.rebuildCount());
  fmt::print("contacts={}\n", world.touchingPairs());
  fmt::print("kinetic_energy={:.6e}\n", e.kinetic());
  fmt::print("floor_force_y={:.6f}\n", world.wall(0).force.y());
  fmt::print("seconds={:.4f}\n", seconds);
  fmt::print("particle_steps_per_s={:.6e}\n", static_cast<double>(n) * o.steps / seconds);
  fmt::print("peak_rss_mb={:.1f}\n", peakRssMb());
  fmt::print("peak_rss_kb_per_disk={:.2f}\n", peakRssMb() * 1024.0 / static_cast<double>(n));
  fmt::print("state_hash={}\n", core::hexHash(core::stateHash(world.particles())));
  std::fflush(stdout);
  return 0;
}

}  // namespace regolith::studies
