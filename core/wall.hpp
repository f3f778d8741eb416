#pragma once
// Rigid line-segment walls with prescribed or controlled translation (docs/model.md §3).
#include <string>

#include <Eigen/Core>

#include "core/contact_law.hpp"

namespace regolith::core {

using Vec2 = Eigen::Vector2d;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Wall {
  std::string name;
  Vec2 a{0, 0}, b{0, 0};   // end points, m
  Vec2 velocity{0, 0};     // translation velocity of the current step, m/s
  WallSurface surface;

  // Reaction of the disks on the wall at the last force evaluation.
  Vec2 force{0, 0};            // N per m of thickness
  double moment_origin = 0.0;  // about (0, 0), N m per m of thickness
  int contacts = 0;

  // Moment of the disks' reaction about a point (e.g. a blade's tip or joint).
  double momentAbout(const Vec2& p) const { return moment_origin - cross(p, force); }
};

}  // namespace regolith::core
