#pragma once
// Pixel counts the image tests check colours with.
#include <algorithm>
#include <cstdlib>

#include "analysis/colormap.hpp"
#include "analysis/image.hpp"

namespace regolith::pixels {

// Pixels of `im` in the rectangle within `tol` (per channel) of colour c.
inline int countNear(const analysis::RgbImage& im, const analysis::Rgb& c, int x0, int y0, int x1, int y1,
                     int tol = 10) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
      const auto* p = im.at(x, y);
      bool ok = true;
      for (int k = 0; k < 3; ++k) ok = ok && std::abs(p[k] - c[k] * 255.0) <= tol;
      n += ok;
    }
  return n;
}

// The same over the whole image.
inline int countNear(const analysis::RgbImage& im, const analysis::Rgb& c, int tol = 10) {
  return countNear(im, c, 0, 0, im.width, im.height, tol);
}

}  // namespace regolith::pixels
