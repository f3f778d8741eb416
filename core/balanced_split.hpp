#pragma once
// A loop's items [0, n) split among threads in contiguous ranges, the boundaries moved each
// step toward equal measured times. Static `omp for` halves assume every item costs alike and
// every core runs alike; neither holds (a deeper ground has more touching pairs per slot, and
// the thread that also runs the step's serial parts has a colder cache), and at a barrier the
// quicker thread waits. Which thread handles an item never changes what the item computes (each
// writes only its own outputs), so following the clock leaves the results' bits alone.
// Pure bookkeeping: the caller times its range and reports it.
#include <cstddef>
#include <utility>
#include <vector>

namespace regolith::core {

class BalancedSplit {
 public:
  // Boundaries fall on multiples of `grain` items (a SIMD kernel's widest vector, say).
  explicit BalancedSplit(std::size_t grain = 1) : grain_(grain) {}

  // Serial, before the loop: its thread count and its n. The split is an equal one until
  // times are recorded; it is kept as fractions of n, so a loop whose n changes (a new
  // neighbour list) keeps its balance, and a new thread count starts equal again.
  void prepare(int threads, std::size_t n);
  // Thread t's range; several threads may ask at once.
  std::pair<std::size_t, std::size_t> range(int t) const;
  // What thread t spent on its range (seconds); each thread writes only its own entry.
  void record(int t, double seconds) { seconds_[static_cast<std::size_t>(t)] = seconds; }
  // Serial, after the loop: each boundary moves part of the way toward the split that the
  // recorded rates (items per second) would have made equal in time.
  void rebalance();

 private:
  std::size_t grain_;
  std::size_t n_ = 0;
  std::vector<double> bounds_;   // the split as fractions of n, bounds_[0] = 0, back() = 1
  std::vector<double> seconds_;  // per thread, this time; < 0 until recorded
};

}  // namespace regolith::core
