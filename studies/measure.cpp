#include "studies/measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regolith::studies {

namespace {
// Area of a disk of radius r below the line y = h, with the centre at height 0.
double areaBelow(double h, double r) {
  if (h <= -r) return 0.0;
  if (h >= r) return std::numbers::pi * r * r;
  const double d = -h;  // area below = r^2 acos(-h/r) + h sqrt(r^2 - h^2)
  return r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
}
}  // namespace

double diskAreaInStrip(double yc, double r, double y0, double y1) {
  return areaBelow(y1 - yc, r) - areaBelow(y0 - yc, r);
}

std::vector<double> stripVoidRatios(const core::Particles& p, double length, double y0, double y1, int n) {
  std::vector<double> solid(n, 0.0);
  const double h = (y1 - y0) / n;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k0 = std::max(0, static_cast<int>(std::floor((p.y[i] - p.r[i] - y0) / h)));
    const int k1 = std::min(n - 1, static_cast<int>(std::floor((p.y[i] + p.r[i] - y0) / h)));
    for (int k = k0; k <= k1; ++k) solid[k] += diskAreaInStrip(p.y[i], p.r[i], y0 + k * h, y0 + (k + 1) * h);
  }
  std::vector<double> e(n);
  for (int k = 0; k < n; ++k) e[k] = solid[k] > 0 ? (length * h - solid[k]) / solid[k] : INFINITY;
  return e;
}

namespace {
// Highest disk top per bin (-inf where a bin holds no disk centre); bins of equal width
// close to `bin` tiling [x0, x1].
std::vector<double> binTops(const core::Particles& p, double x0, double x1, double bin) {
  const int nb = std::max(1, static_cast<int>(std::floor((x1 - x0) / bin)));
  std::vector<double> top(nb, -INFINITY);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int b = static_cast<int>(std::floor((p.x[i] - x0) / (x1 - x0) * nb));
    if (b >= 0 && b < nb) top[b] = std::max(top[b], p.y[i] + p.r[i]);
  }
  return top;
}
}  // namespace

double surfaceHeight(const core::Particles& p, double x0, double x1, double bin) {
  double sum = 0;
  int count = 0;
  for (double t : binTops(p, x0, x1, bin))
    if (std::isfinite(t)) {
      sum += t;
      ++count;
    }
  return count ? sum / count : 0.0;
}

std::vector<SurfacePoint> surfaceProfile(const core::Particles& p, double x0, double x1, double bin) {
  const auto top = binTops(p, x0, x1, bin);
  const double w = (x1 - x0) / static_cast<double>(top.size());
  std::vector<SurfacePoint> out;
  for (std::size_t b = 0; b < top.size(); ++b)
    out.push_back({x0 + (static_cast<double>(b) + 0.5) * w, std::isfinite(top[b]) ? top[b] : 0.0});
  return out;
}

std::vector<StressStrip> stressProfile(const core::World& w, double x0, double x1, double strip,
                                       double surface, double floor_margin) {
  const int n = std::max(0, static_cast<int>(std::floor((surface - floor_margin) / strip)));
  std::vector<double> sxx(n, 0.0), syy(n, 0.0);
  std::vector<int> count(n, 0);
  const core::Particles& p = w.particles();
  for (const core::ContactRecord& c : w.contacts()) {
    if (c.wall || c.point.x() < x0 || c.point.x() > x1) continue;
    const int k = static_cast<int>(std::floor((surface - c.point.y()) / strip));
    if (k < 0 || k >= n) continue;
    const double lx = p.x[c.j] - p.x[c.i], ly = p.y[c.j] - p.y[c.i];
    sxx[k] += c.force_on_j.x() * lx;
    syy[k] += c.force_on_j.y() * ly;
    ++count[k];
  }
  // Void ratio over the same strips, full width, for the profile.
  std::vector<StressStrip> out;
  const double area = (x1 - x0) * strip * w.material().thickness;
  for (int k = 0; k < n; ++k) {
    const double top = surface - k * strip, bottom = top - strip;
    double solid = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i] >= x0 && p.x[i] <= x1) solid += diskAreaInStrip(p.y[i], p.r[i], bottom, top);
    const double e = solid > 0 ? ((x1 - x0) * strip - solid) / solid : INFINITY;
    out.push_back({(k + 0.5) * strip, syy[k] / area, sxx[k] / area, e, count[k]});
  }
  return out;
}

double slopeThroughOrigin(const std::vector<double>& x, const std::vector<double>& y) {
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += x[k] * y[k];
    sxx += x[k] * x[k];
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

double coordinationNumber(const core::World& w) {
  const auto c = w.contactsPerParticle();
  if (c.empty()) return 0.0;
  double sum = 0;
  for (int k : c) sum += k;
  return sum / static_cast<double>(c.size());
}

}  // namespace regolith::studies
