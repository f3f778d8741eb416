#pragma once
// The benchmark workload: a settled bed of disks in a bin (floor mu 1.0, smooth sides), 1 g,
// Table 1's law, stepped with no output; prints key=value lines. The bed is one the project
// makes itself (--generate N, bench_bed.hpp) or a CSV file (--bed).
#include <cstdint>
#include <string>

namespace regolith::studies {

struct BenchOptions {
  std::string bed;                 // a bed CSV, in a bin 0.5 m wide; or
  std::int64_t generate = 0;       // a generated bed of about this many disks
  std::uint64_t seed = 1;          // of the generated bed
  std::string bed_cache = "runs/bench-beds";
  double width = 0.5;              // of the bin, for a --bed file
  std::string save_bed;            // writes the bed benchmarked (e.g. for the LAMMPS peer)
  std::int64_t steps = 20000;
  int threads = 1;
  std::string environment = "terrestrial";
  double dt = 1.0e-6;
  double skin = 0.0;  // 0: the engine's default for the bed
  std::int64_t sort_interval = 2000;
  std::string kernel = "simd";  // the disk–disk kernel: simd | scalar (the reference)
  std::string simd_target;      // force an instruction set ("AVX2", "AVX3"); empty: the best here
};

// Runs the workload and prints its figures to stdout; returns the process exit code.
int runBench(const BenchOptions& options);

}  // namespace regolith::studies
