#pragma once
// The rate at which a quantity grew over the last `window` seconds (over all the samples until
// a window has passed): a pause (jobs stopped by hand, a suspended allocation) leaves it once
// it is a window behind, where a lifetime average would carry the pause on.
#include <deque>
#include <utility>

namespace regolith::studies {

class WindowedRate {
 public:
  explicit WindowedRate(double window_s, double t0 = 0.0, double v0 = 0.0) : window_(window_s) { start(t0, v0); }
  // Forgets every sample: the window begins at (t, v).
  void start(double t, double v) { samples_.assign(1, {t, v}); }
  // The value `v` at time `t` (never earlier than the last); returns the rate, 0 over no time.
  double update(double t, double v) {
    samples_.emplace_back(t, v);
    // Keep the newest sample at least a window old as the window's start.
    while (samples_.size() > 2 && samples_[1].first <= t - window_) samples_.pop_front();
    const auto [t0, v0] = samples_.front();
    return t > t0 ? (v - v0) / (t - t0) : 0.0;
  }

 private:
  double window_;
  std::deque<std::pair<double, double>> samples_;  // (t, v), oldest first
};

}  // namespace regolith::studies
