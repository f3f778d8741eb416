#include "core/neighbor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace regolith::core {

namespace {

// A uniform grid over the particles' bounding box, particles counting-sorted into cells.
struct CellGrid {
  double x0 = 0, y0 = 0, h = 1;
  long nx = 1, ny = 1;
  std::vector<std::uint32_t> start;  // cell c: particles[start[c] .. start[c+1])
  std::vector<std::uint32_t> particles;

  long cellX(double x) const { return std::clamp(static_cast<long>((x - x0) / h), 0L, nx - 1); }
  long cellY(double y) const { return std::clamp(static_cast<long>((y - y0) / h), 0L, ny - 1); }

  CellGrid(const Particles& p, double cell) {
    const std::size_t n = p.size();
    if (n == 0) {
      start.assign(2, 0);
      return;
    }
    const auto [xmin, xmax] = std::minmax_element(p.x.begin(), p.x.end());
    const auto [ymin, ymax] = std::minmax_element(p.y.begin(), p.y.end());
    x0 = *xmin;
    y0 = *ymin;
    h = cell;
    // A few runaway disks must not blow the grid up: coarsen until cells <= 4 N + 64.
    for (;;) {
      nx = static_cast<long>((*xmax - x0) / h) + 1;
      ny = static_cast<long>((*ymax - y0) / h) + 1;
      if (static_cast<double>(nx) * static_cast<double>(ny) <= 4.0 * n + 64.0) break;
      h *= 2.0;
    }
    std::vector<std::uint32_t> cell_of(n);
    start.assign(static_cast<std::size_t>(nx * ny) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = static_cast<std::uint32_t>(cellY(p.y[i]) * nx + cellX(p.x[i]));
      ++start[cell_of[i] + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    particles.resize(n);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) particles[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
};

// Calls f(j) for every j > i within the cutoff of i, in no particular order.
template <class F>
void forCandidates(const Particles& p, const CellGrid& g, std::size_t i, double skin, F&& f) {
  const long cx = g.cellX(p.x[i]), cy = g.cellY(p.y[i]);
  for (long yy = std::max(cy - 1, 0L); yy <= std::min(cy + 1, g.ny - 1); ++yy)
    for (long xx = std::max(cx - 1, 0L); xx <= std::min(cx + 1, g.nx - 1); ++xx) {
      const long c = yy * g.nx + xx;
      for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
        const std::uint32_t j = g.particles[k];
        if (j <= i) continue;
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        const double cut = p.r[i] + p.r[j] + skin;
        if (dx * dx + dy * dy < cut * cut) f(j);
      }
    }
}

}  // namespace

PairList buildPairList(const Particles& p, double skin, int threads) {
  const std::size_t n = p.size();
  PairList list;
  list.row_start.assign(n + 1, 0);
  if (n == 0) return list;
  const CellGrid grid(p, 2.0 * p.maxRadius() + skin);

  // Two passes (count, then fill) keep the layout independent of the thread count.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    forCandidates(p, grid, i, skin, [&](std::uint32_t) { ++count; });
    list.row_start[i + 1] = count;
  }
  std::partial_sum(list.row_start.begin(), list.row_start.end(), list.row_start.begin());
  list.first.resize(list.row_start[n]);
  list.second.resize(list.row_start[n]);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t k = list.row_start[i];
    forCandidates(p, grid, i, skin, [&](std::uint32_t j) {
      list.first[k] = static_cast<std::uint32_t>(i);
      list.second[k++] = j;
    });
    std::sort(list.second.begin() + list.row_start[i], list.second.begin() + list.row_start[i + 1]);
  }
  return list;
}

PairList bruteForcePairList(const Particles& p, double skin) {
  const std::size_t n = p.size();
  PairList list;
  list.row_start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double cut = p.r[i] + p.r[j] + skin;
      if (dx * dx + dy * dy < cut * cut) {
        list.first.push_back(static_cast<std::uint32_t>(i));
        list.second.push_back(static_cast<std::uint32_t>(j));
      }
    }
    list.row_start[i + 1] = static_cast<std::uint32_t>(list.first.size());
  }
  return list;
}

std::vector<std::size_t> spatialOrder(const Particles& p, double cell_size) {
  const CellGrid grid(p, cell_size);
  return {grid.particles.begin(), grid.particles.end()};
}

}  // namespace regolith::core
