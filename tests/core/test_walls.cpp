// Signs of every disk–wall force and moment term, and wall kinematics.
#include <gtest/gtest.h>

#include "core/world.hpp"
#include "tests/core/fixtures.hpp"

using namespace regolith::core;
using regolith::testing::diskMass;

namespace {
constexpr double kR = 1e-3;

World oneDisk(double x, double y, const Vec2& g) {
  World w(Material{}, builtinEnvironment("terrestrial"));
  w.particles().add(1, x, y, kR, 2600);
  w.setGravity(g);
  w.setSkin(1e-5);
  w.setThreads(1);
  w.setTimeStep(stableTimeStep(w.particles().minMass(), 7.5e7, 0.15));
  return w;
}
}  // namespace

TEST(Walls, NormalReactionPushesDiskOutAndWallIn) {
  const double m = diskMass(kR), g = 9.8;
  // Floor below, a wall on the right, a ceiling: the disk is pushed onto each by gravity.
  struct Case { Vec2 a, b, gravity, outward; };
  const Case cases[] = {{{-1, -kR}, {1, -kR}, {0, -g}, {0, 1}},
                        {{kR, -1}, {kR, 1}, {g, 0}, {-1, 0}},
                        {{1, kR}, {-1, kR}, {0, g}, {0, -1}}};
  for (const auto& c : cases) {
    World w = oneDisk(0, 0, c.gravity);
    w.addWall({.name = "w", .a = c.a, .b = c.b, .surface = {.friction = 0.5}});
    w.run(20000);
    const Vec2 reaction = w.wall(0).force;
    EXPECT_NEAR(reaction.dot(c.outward), -m * g, 1e-6 * m * g);  // wall pushed away from the disk
    EXPECT_NEAR(w.particles().fx[0], 0.0, 1e-6 * m * g);          // disk in equilibrium
    EXPECT_NEAR(w.particles().fy[0], 0.0, 1e-6 * m * g);
    EXPECT_EQ(w.wall(0).contacts, 1);
  }
}

TEST(Walls, MovingFloorDragsAndSpinsTheDisk) {
  const double g = 9.8;
  World w = oneDisk(0, kR - diskMass(kR) * g / 7.5e7, {0, -g});
  const double v = 0.05;
  w.addWall({.name = "belt", .a = {-1, 0}, .b = {1, 0}, .surface = {.friction = 0.5}},
            [v](const World&, std::size_t, double) { return Vec2(v, 0); });
  w.run(200);
  // Friction at the bottom drives the disk along +x and turns it counter-clockwise.
  EXPECT_GT(w.particles().vx[0], 0.0);
  EXPECT_GT(w.particles().w[0], 0.0);
  EXPECT_LT(w.wall(0).force.x(), 0.0);  // the disk holds the belt back
  EXPECT_NEAR(w.wall(0).a.x(), -1 + v * w.time(), 1e-12);
}

TEST(Walls, MomentAboutNamedPoints) {
  // A disk pressed by "gravity" along -x onto a vertical wall from x = 0, y in [0, 1], at y = 0.5.
  const double m = diskMass(kR), g = 9.8;
  World w = oneDisk(kR, 0.5, {-g, 0});
  w.addWall({.name = "blade", .a = {0, 0}, .b = {0, 1}, .surface = {.friction = 0.5}});
  w.run(20000);
  const Wall& blade = w.wall(0);
  EXPECT_NEAR(blade.force.x(), -m * g, 1e-6 * m * g);
  // Force (-mg, 0) at height 0.5: r x F = (0, 0.5) x (-mg, 0) = +0.5 mg about the bottom,
  // -0.5 mg about the top, nothing about the contact height.
  EXPECT_NEAR(blade.momentAbout({0, 0}), 0.5 * m * g, 1e-6 * m * g);
  EXPECT_NEAR(blade.momentAbout({0, 1}), -0.5 * m * g, 1e-6 * m * g);
  EXPECT_NEAR(blade.momentAbout({0, 0.5}), 0.0, 1e-6 * m * g);
}

TEST(Walls, RemovedWallReleasesItsDisks) {
  World w = oneDisk(kR, 0.5, {-9.8, 0});
  w.addWall({.name = "gate", .a = {0, 0}, .b = {0, 1}, .surface = {}});
  w.run(5000);
  EXPECT_EQ(w.wall(0).contacts, 1);
  w.removeWall(0);
  w.run(5000);
  EXPECT_EQ(w.wall(0).contacts, 0);
  EXPECT_LT(w.particles().vx[0], -0.01);
}

TEST(TimeStep, RuleAndGuard) {
  // docs/model.md §4: 0.15 sqrt(m/kn) is about 1.2e-6 s for a 1.5 mm disk (m = 4.59e-3 kg/m).
  const double m = diskMass(0.75e-3);
  EXPECT_NEAR(m, 4.59e-3, 0.005e-3);
  EXPECT_NEAR(stableTimeStep(m, 7.5e7, 0.15), 1.17e-6, 0.01e-6);
  EXPECT_THROW(stableTimeStep(m, 7.5e7, 0.35), std::invalid_argument);
  EXPECT_NO_THROW(stableTimeStep(m, 7.5e7, 0.35, true));
}
