#pragma once
// The benchmark workload of ../shared/bench/README.md: a settled 25k bed in a bin, stepped
// with no output; prints key=value lines.
#include <cstdint>
#include <string>

namespace regolith {

struct BenchOptions {
  std::string bed;
  std::int64_t steps = 20000;
  int threads = 1;
  std::string environment = "terrestrial";
  double dt = 1.0e-6;
  double skin = 0.0;  // 0: the engine's default for the bed
  std::int64_t sort_interval = 2000;
  std::string kernel = "simd";  // the disk–disk kernel: simd | scalar (the reference)
};

// Runs the workload and prints its figures to stdout; returns the process exit code.
int runBench(const BenchOptions& options);

}  // namespace regolith
