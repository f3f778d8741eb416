#pragma once
// Reductions of recorded series, pure functions: smoothing over the blade travel, the initial
// peak, interpolation, linear fits (docs/procedures.md §3).
#include <cstddef>
#include <vector>

namespace regolith::tables {

// Centred moving average of y over x: the mean of the y_j with |x_j - x_i| <= window / 2.
// x must be non-decreasing. A window of 0 returns y.
std::vector<double> movingAverage(const std::vector<double>& x, const std::vector<double>& y, double window);

// The same, with each point's window shrunk symmetrically where it would cross an end of the
// series (half-width min(window/2, x_i - x_0, x_n - x_i)): every smoothed value is the mean
// of a window centred on its own x, so an early peak stays where it is. The plain version's
// window, cut off at x_0, is centred to the right of the points near the start.
std::vector<double> centredMovingAverage(const std::vector<double>& x, const std::vector<double>& y, double window);

// Where a series smoothed that way is largest, leaving out the last half window, where a
// centred window has nothing ahead of it and shrinks to the raw samples (the series' end is
// where the run stopped, not an event). The start stays in: its narrowing is what keeps an
// early peak in place, so the maximum is never below the initial peak. A series shorter than
// half a window: where it is largest. The first such index; x must not be empty.
std::size_t smoothedMaximumAt(const std::vector<double>& x, const std::vector<double>& smoothed, double window);


struct Peak {
  bool found = false;      // false: no maximum was followed by the drop; index is the global max
  std::size_t index = 0;
  double x = 0, value = 0;
};
// The first local maximum of y after which y falls below (1 - drop) * max before rising
// above that maximum again: a true peak, not a wiggle. An initial fall (the smoothing's
// truncated window at the start) is skipped: the peak is a local maximum, never the first point.
Peak initialPeak(const std::vector<double>& x, const std::vector<double>& y, double drop);

// y(x0) by linear interpolation; NaN outside [x.front(), x.back()].
double interpolateAt(const std::vector<double>& x, const std::vector<double>& y, double x0);

struct LinearFit {
  double slope = 0, intercept = 0, r2 = 0;
  std::size_t n = 0;
};
// Least squares y = slope x + intercept; r2 = 1 - SS_res / SS_tot (1 for a perfect fit).
LinearFit linearFit(const std::vector<double>& x, const std::vector<double>& y);

struct MeanSpread {
  double mean = 0, sd = 0;  // sample standard deviation (0 for one value)
  std::size_t n = 0;
};
MeanSpread meanSpread(const std::vector<double>& v);
// meanSpread of the y_i whose x_i lies in [from, to] (n = 0: none).
MeanSpread windowStat(const std::vector<double>& x, const std::vector<double>& y, double from, double to);

}  // namespace regolith::tables
