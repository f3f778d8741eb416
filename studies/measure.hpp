#pragma once
// Measurements on a packing: void ratio in strips, average stress in strips (sigma_ij =
// (1/A) sum_c f_i l_j), the free surface, coordination number, a line through the origin.
#include <vector>

#include "core/world.hpp"

namespace regolith::studies {

// Area of the disk (centre height yc, radius r) lying between y0 and y1.
double diskAreaInStrip(double yc, double r, double y0, double y1);

// Planar void ratio of each of n equal strips of [y0, y1] over the full bin width [0, length].
std::vector<double> stripVoidRatios(const core::Particles& p, double length, double y0, double y1, int n);

// Mean over x bins (of width `bin`) within [x0, x1] of the highest disk top: the free surface.
double surfaceHeight(const core::Particles& p, double x0, double x1, double bin);

// Height of the highest disk top in each bin of width `bin` from x0 to x1 (bins with no disk
// get the bin's floor, 0): the surface profile y(x), at the bins' centres.
struct SurfacePoint {
  double x, y;
};
std::vector<SurfacePoint> surfaceProfile(const core::Particles& p, double x0, double x1, double bin);

struct StressStrip {
  double depth;    // of the strip's centre below the surface, m
  double sigma_v;  // sigma_yy, Pa, compression positive
  double sigma_h;  // sigma_xx, Pa
  double void_ratio;
  int contacts;
};

// Strips of height h from the surface down to one largest diameter above the floor, over
// x in [x0, x1]; disk–disk contacts whose contact point lies inside a strip count for it.
std::vector<StressStrip> stressProfile(const core::World& w, double x0, double x1, double strip,
                                       double surface, double floor_margin);

// Least-squares slope of y = c x through the origin.
double slopeThroughOrigin(const std::vector<double>& x, const std::vector<double>& y);

// 2 (disk–disk contacts) + (wall contacts), per disk.
double coordinationNumber(const core::World& w);

}  // namespace regolith::studies
