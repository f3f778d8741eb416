#pragma once
// A small synthetic cutting study written with the project's own writers (snapshots.hpp,
// CsvWriter), so the analysis tests need no simulation: 2 environments x 3 gravities x 2 seeds.
#include <string>

namespace regolith::fixture {

// A unique empty folder under $TMPDIR (removed by the caller if wanted).
std::string freshDir(const std::string& tag);

// Writes particles_000.vtp and maps_000.vti of a 0.12 m x 0.05 m bin into `dir`: disks whose
// displacement and speed grow towards the blade, a void ratio rising from 0.15 (left) to 0.27
// (right) with the row above the ground empty (NaN).
void writeSnapshotPair(const std::string& dir, double gravity);

// OUT/study with summary.csv, vdw_fraction.csv, fits.csv, manifest.toml, run folders (run.json,
// series.csv, heap.csv, snapshots) and OUT/cache/consolidated-*/profile.csv. Returns OUT/study.
std::string writeStudy(const std::string& out, bool two_seeds = true);

}  // namespace regolith::fixture
