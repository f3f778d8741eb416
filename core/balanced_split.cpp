#include "core/balanced_split.hpp"

#include <algorithm>
#include <cmath>

namespace regolith::core {

namespace {
// How far a boundary moves toward the measured balance per step: enough to settle in a few
// dozen steps, little enough that one preempted step does not throw the split about.
constexpr double kPull = 0.1;
}  // namespace

void BalancedSplit::prepare(int threads, std::size_t n) {
  const auto t = static_cast<std::size_t>(std::max(1, threads));
  if (bounds_.size() != t + 1) {
    bounds_.resize(t + 1);
    for (std::size_t k = 0; k <= t; ++k) bounds_[k] = static_cast<double>(k) / static_cast<double>(t);
  }
  seconds_.assign(t, -1.0);
  n_ = n;
}

std::pair<std::size_t, std::size_t> BalancedSplit::range(int t) const {
  const auto at = [&](std::size_t k) {
    if (k + 1 == bounds_.size()) return n_;
    const auto items = static_cast<std::size_t>(std::llround(bounds_[k] * static_cast<double>(n_)));
    return std::min(n_, items / grain_ * grain_);
  };
  const auto k = static_cast<std::size_t>(t);
  return {at(k), at(k + 1)};
}

void BalancedSplit::rebalance() {
  const std::size_t t = seconds_.size();
  if (t < 2 || n_ == 0) return;
  // Items per second of each thread; a thread with no items or no time gives no reading.
  std::vector<double> rate(t, 0.0);
  double sum = 0;
  for (std::size_t k = 0; k < t; ++k) {
    const auto [lo, hi] = range(static_cast<int>(k));
    if (hi <= lo || !(seconds_[k] > 0)) return;
    rate[k] = static_cast<double>(hi - lo) / seconds_[k];
    sum += rate[k];
  }
  double target = 0;
  for (std::size_t k = 1; k < t; ++k) {
    target += rate[k - 1] / sum;
    bounds_[k] += kPull * (target - bounds_[k]);
  }
}

}  // namespace regolith::core
