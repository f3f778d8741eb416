#include "tables/reductions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace regolith::tables {

std::vector<double> movingAverage(const std::vector<double>& x, const std::vector<double>& y, double window) {
  if (x.size() != y.size()) throw std::invalid_argument("movingAverage: x and y differ in length");
  if (window <= 0) return y;
  const double half = window / 2;
  std::vector<double> out(y.size());
  // Sliding window [lo, hi); sums recomputed per point keep the result exactly reproducible
  // and free of the drift of a running sum.
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    while (x[lo] < x[i] - half) ++lo;
    while (hi < x.size() && x[hi] <= x[i] + half) ++hi;
    double s = 0;
    for (std::size_t j = lo; j < hi; ++j) s += y[j];
    out[i] = s / static_cast<double>(hi - lo);
  }
  return out;
}

std::vector<double> centredMovingAverage(const std::vector<double>& x, const std::vector<double>& y,
                                         double window) {
  if (x.size() != y.size()) throw std::invalid_argument("centredMovingAverage: x and y differ in length");
  if (window <= 0 || x.empty()) return y;
  std::vector<double> out(y.size());
  std::size_t lo = 0, hi = 0;  // [lo, hi) of the full window, as in movingAverage
  const double half = window / 2;
  for (std::size_t i = 0; i < x.size(); ++i) {
    while (x[lo] < x[i] - half) ++lo;
    while (hi < x.size() && x[hi] <= x[i] + half) ++hi;
    const double h = std::min({half, x[i] - x.front(), x.back() - x[i]});
    std::size_t a = lo, b = hi;
    while (x[a] < x[i] - h) ++a;
    while (b > i + 1 && x[b - 1] > x[i] + h) --b;
    double sum = 0;
    for (std::size_t j = a; j < b; ++j) sum += y[j];
    out[i] = sum / static_cast<double>(b - a);
  }
  return out;
}

std::size_t smoothedMaximumAt(const std::vector<double>& x, const std::vector<double>& smoothed, double window) {
  if (x.size() != smoothed.size()) throw std::invalid_argument("smoothedMaximumAt: x and y differ in length");
  if (smoothed.empty()) throw std::invalid_argument("smoothedMaximumAt: an empty series");
  const double end = x.back() - window / 2;
  std::size_t n = 0;
  while (n < x.size() && x[n] <= end) ++n;
  if (n == 0) n = x.size();
  return static_cast<std::size_t>(std::max_element(smoothed.begin(), smoothed.begin() + static_cast<std::ptrdiff_t>(n)) -
                                  smoothed.begin());
}

MeanSpread windowStat(const std::vector<double>& x, const std::vector<double>& y, double from, double to) {
  std::vector<double> in;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] >= from && x[i] <= to) in.push_back(y[i]);
  return meanSpread(in);
}

Peak initialPeak(const std::vector<double>& x, const std::vector<double>& y, double drop) {
  Peak p;
  if (y.empty()) return p;
  // Running maximum from where y first rises (a series that starts by falling has not
  // peaked yet); once y falls below (1 - drop) of it, that maximum was the peak.
  std::size_t start = 0;
  while (start + 1 < y.size() && y[start + 1] <= y[start]) ++start;
  std::size_t best = start;
  for (std::size_t i = start + 1; i < y.size(); ++i) {
    if (y[i] > y[best]) best = i;
    else if (y[best] > 0 && y[i] < (1.0 - drop) * y[best]) {
      p.found = true;
      break;
    }
  }
  if (!p.found) best = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  p.index = best;
  p.x = x[best];
  p.value = y[best];
  return p;
}

double interpolateAt(const std::vector<double>& x, const std::vector<double>& y, double x0) {
  if (x.empty() || x0 < x.front() || x0 > x.back()) return std::numeric_limits<double>::quiet_NaN();
  const auto it = std::lower_bound(x.begin(), x.end(), x0);
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  if (x[j] == x0 || j == 0) return y[j];
  const double t = (x0 - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + t * (y[j] - y[j - 1]);
}

LinearFit linearFit(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit f;
  f.n = x.size();
  if (x.size() != y.size() || x.size() < 2) return f;
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss_res = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (f.slope * x[i] + f.intercept);
    ss_res += r * r;
  }
  f.r2 = syy > 0 ? 1.0 - ss_res / syy : 1.0;
  return f;
}

MeanSpread meanSpread(const std::vector<double>& v) {
  MeanSpread m;
  m.n = v.size();
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  double var = 0;
  for (double x : v) var += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

}  // namespace regolith::tables
