#include "core/engine_fingerprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/counter_rng.hpp"
#include "core/state_hash.hpp"
#include "core/world.hpp"

namespace regolith::core {

// 12 x 16 disks of 1.5-2.0 mm radius, 2 % overlapping their neighbours and thrown at up to
// 0.5 m/s and 100 rad/s, in a 5 cm box under 1 g whose right wall moves in at 2 cm/s.
World fingerprintWorkload(const Material& material, const Environment& environment) {
  World w(material, environment);
  constexpr int kCols = 12, kRows = 16;
  constexpr double kPitch = 2 * 1.75e-3 * 0.98, kMinRadius = 1.5e-3;
  // 1 us, or a tenth of the critical step of a stiffer or lighter material than Table 1's (whose
  // is 16 us), so that its workload too is stepped stably and reaches the law's branches.
  const double min_mass = material.density * std::numbers::pi * kMinRadius * kMinRadius * material.thickness;
  const double dt = std::min(1e-6, stableTimeStep(min_mass, w.diskContactLaw().kn, 0.1));
  constexpr std::uint64_t kSeed = 20170101;
  auto& p = w.particles();
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kCols; ++col) {
      const auto id = static_cast<std::uint32_t>(row * kCols + col);
      const double r = kMinRadius + 0.5e-3 * counterUniform(kSeed, 0, id);
      const std::size_t i = p.add(id, 2.2e-3 + col * kPitch, 2.2e-3 + row * kPitch, r, material.density,
                                  material.thickness);
      p.vx[i] = 0.5 * (2 * counterUniform(kSeed, 1, id) - 1);
      p.vy[i] = 0.5 * (2 * counterUniform(kSeed, 2, id) - 1);
      p.w[i] = 100 * (2 * counterUniform(kSeed, 3, id) - 1);
    }
  const double width = 2 * 2.2e-3 + (kCols - 1) * kPitch, height = 0.08;
  w.addWall({.name = "floor", .a = {0, 0}, .b = {width, 0}, .surface = {.friction = 1.0}});
  w.addWall({.name = "left", .a = {0, 0}, .b = {0, height}, .surface = {.friction = 0.3}});
  w.addWall({.name = "right", .a = {width, 0}, .b = {width, height}, .surface = {.friction = 0.0}},
            [](const World&, std::size_t, double) { return Vec2(-0.02, 0.0); });
  w.setGravity({0.0, -9.8});
  w.setTimeStep(dt);
  w.setSkin(0.05 * 1.5e-3);  // thin: the lists are rebuilt often
  w.setSortInterval(500);
  w.setThreads(1);           // the engine gives the same bits for any thread count
  w.prepare();
  w.run(2500);
  return w;
}

namespace {

std::uint64_t workloadHash(const Material& material, const Environment& environment) {
  return stateHash(fingerprintWorkload(material, environment).particles());
}

}  // namespace

std::uint64_t engineFingerprint(const Material& material) {
  const std::uint64_t t = workloadHash(material, builtinEnvironment("terrestrial"));
  const std::uint64_t l = workloadHash(material, builtinEnvironment("lunar"));
  return t ^ splitmix64(l);
}

std::uint64_t engineFingerprint(const Material& material, const Environment& environment) {
  return workloadHash(material, environment);
}

}  // namespace regolith::core
