#pragma once
// Neighbour search: a cell list feeding a Verlet list with a skin. Every pair i < j whose
// gap is below the skin gets a slot; slots are laid out row by row (all pairs of i, then
// of i+1, ...) with partners ascending, so the layout depends on particle order only,
// never on the thread count.
#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace regolith::core {

struct PairList {
  std::vector<std::uint32_t> first, second;  // slot s holds pair (first[s], second[s]), first < second
  std::vector<std::uint32_t> row_start;      // row i: slots [row_start[i], row_start[i+1])

  std::size_t size() const { return first.size(); }
};

// Candidate pairs with |x_i - x_j| < r_i + r_j + skin, by cell list (threads: OpenMP team size).
PairList buildPairList(const Particles& p, double skin, int threads);

// The O(N^2) oracle for the fast search.
PairList bruteForcePairList(const Particles& p, double skin);

// An order of the particles that walks cells row by row (cells of the given size), stable
// within a cell: applying it keeps neighbours close in memory.
std::vector<std::size_t> spatialOrder(const Particles& p, double cell_size);

}  // namespace regolith::core
