#pragma once
// Small synthetic studies written with the project's own writers (snapshots.hpp, CsvWriter), so
// the analysis tests need no simulation: a cutting study of 2 environments x 3 gravities x 2
// seeds, and the calibration studies (biaxial, repose).
#include <string>
#include <vector>

#include "tables/table_diff.hpp"  // CsvTable

namespace regolith::fixture {

// A unique empty folder under $TMPDIR (removed by the caller if wanted).
std::string freshDir(const std::string& tag);

// Writes particles_000.vtp and maps_000.vti of a 0.12 m x 0.05 m bin into `dir`: disks whose
// displacement and speed grow towards the blade, a void ratio rising from 0.15 (left) to 0.27
// (right) with the row above the ground empty (NaN).
void writeSnapshotPair(const std::string& dir, double gravity);

// OUT/biaxial: a biaxial study of 2 environments x sigma_3 {10, 40} kPa x 2 seeds with softening,
// dilating curves: summary.csv, mohr_coulomb.csv, run.json and series.csv. With
// `stiffness_axis`, material.stiffness_is = contact | per_ball is swept too. Returns OUT/biaxial.
std::string writeBiaxialStudy(const std::string& out, bool stiffness_axis = false);

// The git commits the fixtures' run.json name as their binary.
inline constexpr const char* kFixtureBinary = "0123456789abcdef0123456789abcdef01234567";
inline constexpr const char* kFixtureSecondBinary = "fedcba9876543210fedcba9876543210fedcba98";

// OUT/repose: a repose study of gravities {1/6, 1} x `values` of `axis` (by default
// the damping, material.damping_ratio; otherwise at a damping of 0.4) x 2 seeds, the angle
// 24 + 15 x value, 0.5 deg lower on seed 1 and higher on seed 2, 0.8 deg higher at 1/6 g. The run
// at 1 g, the highest value and seed 2 has not settled; with `none_settled`, no run has. Seed 1's
// runs name kFixtureBinary, seed 2's kFixtureSecondBinary. `environment` names every run's;
// `gravities` replaces {1/6, 1}. With `words`, the axis holds words[i] in place of values[i]
// (a word-valued choice; the angle still follows the number). Returns OUT/repose.
std::string writeReposeStudy(const std::string& out, const std::vector<double>& values,
                             bool none_settled = false,
                             const std::string& axis = "material.damping_ratio",
                             const std::string& environment = "terrestrial",
                             const std::vector<double>& gravities = {0.1667, 1.0},
                             const std::vector<std::string>& words = {});

// Writes `t` over the CSV file at `path` (a fixture table edited after readCsv).
void rewriteCsv(const std::string& path, const tables::CsvTable& t);

// Makes run `run_id` of a writeReposeStudy study one whose face stood: its disks 1 um past the
// gate and no slope (angle nan, fit_points 0), or, given `edge_angle`, a record as binaries up to
// 2a336c9 wrote it, whose fit found 3 points on the top's edge (that angle, R^2 0.45).
void makeFaceStand(const std::string& study, const std::string& run_id, const std::string& edge_angle = "nan");

// OUT/study with summary.csv, vdw_fraction.csv, fits.csv, manifest.toml, run folders (run.json,
// series.csv, heap.csv, snapshots) and OUT/cache/consolidated-*/profile.csv. Returns OUT/study.
std::string writeStudy(const std::string& out, bool two_seeds = true);

}  // namespace regolith::fixture
