#pragma once
// The studies tests' stand-in for a specimen: a loose staggered lattice of disks.
#include <functional>

#include "core/world.hpp"

namespace regolith::test_support {

// A loose staggered lattice of disks, the tests' stand-in for a specimen: rows x cols at
// `pitch`, the first column x0 pitches in, odd rows shifted by `shift` pitches, rows `rise`
// pitches apart from y0 pitches up. Ids run from 1, row by row.
struct Lattice {
  int rows = 0, cols = 0;
  double pitch = 2.05e-3, x0 = 0.5, shift = 0.1, y0 = 0.55, rise = 1.01;
};

// The tests' usual radii: five sizes from 0.75 to 1 mm, mixed by position.
inline double mixedRadius(int col, int row) {
  return 0.75e-3 + 0.25e-3 * ((col * 7 + row * 3) % 5) / 4.0;
}

inline void addLattice(core::World& w, const Lattice& l, double density,
                const std::function<double(int, int)>& radius = mixedRadius) {
  std::uint32_t id = 1;
  for (int row = 0; row < l.rows; ++row)
    for (int col = 0; col < l.cols; ++col)
      w.particles().add(id++, l.pitch * (l.x0 + col) + (row % 2) * l.shift * l.pitch,
                        l.pitch * (l.y0 + l.rise * row), radius(col, row), density);
}

}  // namespace regolith::test_support
