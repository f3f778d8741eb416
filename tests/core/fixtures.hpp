#pragma once
// Small worlds shared by the engine tests.
#include <cmath>
#include <numbers>
#include <random>

#include "core/world.hpp"

namespace regolith::testing {

inline double diskMass(double r, double density = 2600.0) {
  return density * std::numbers::pi * r * r;
}

// A box of width `width` (floor mu 1, frictionless sides), n disks of radius uniform in
// [r_min, r_max] on a loose grid above the floor, ready to fall.
inline core::World pouredBox(int n, double width, unsigned seed, const core::Environment& env,
                       double r_min = 0.75e-3, double r_max = 1.0e-3) {
  core::Material m;
  core::World w(m, env);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(r_min, r_max), jitter(-0.1, 0.1);
  const double pitch = 2.2 * r_max;
  const int per_row = static_cast<int>(width / pitch);
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = pitch * (col + 0.5 + jitter(rng));
    const double y = pitch * (row + 0.5) + r_max;
    const std::size_t i = w.particles().add(static_cast<std::uint32_t>(k + 1), x, y, radius(rng), m.density);
    w.particles().vx[i] = 0.05 * jitter(rng);
  }
  const double top = pitch * (n / per_row + 2) + 0.05;
  w.addWall({.name = "floor", .a = {0, 0}, .b = {width, 0}, .surface = {.friction = 1.0}});
  w.addWall({.name = "left", .a = {0, 0}, .b = {0, top}, .surface = {.friction = 0.0}});
  w.addWall({.name = "right", .a = {width, 0}, .b = {width, top}, .surface = {.friction = 0.0}});
  w.setTimeStep(core::stableTimeStep(w.particles().minMass(), w.diskContactLaw().kn, 0.15));
  w.setSkin(0.1 * r_min);
  w.setThreads(1);
  return w;
}

}  // namespace regolith::testing
