#pragma once
// Study-level tables derived from the runs' results (pure: rows in, CSV out).
#include <map>
#include <string>
#include <vector>

namespace regolith::studies {

struct ResultRow {
  std::string gravity, environment, seed;  // as written in summary.csv
  std::vector<std::string> extra;          // values of the other sweep axes
  std::map<std::string, std::string> columns;
};

// vdw_fraction.csv: for each gravity (and other axes) and seed where both "lunar" and
// "terrestrial" ran, X_vdW = (X_lunar - X_terrestrial) / X_lunar of peak force, peak moment
// and energy; then rows with seed "mean" and "sd" over the seeds.
void writeVdwFractionTable(const std::string& path, const std::vector<std::string>& extra_axes,
                           const std::vector<ResultRow>& rows);

// fits.csv: for each environment (and other axes) and each of peak force, peak moment and
// energy, the least-squares line against gravity over every run: slope, intercept, r2, n.
void writeFitsTable(const std::string& path, const std::vector<std::string>& extra_axes,
                    const std::vector<ResultRow>& rows);

// mohr_coulomb.csv: for each environment (and other axes but the confinement), the peak
// Mohr-Coulomb envelope over the confining stresses: friction_angle_deg, cohesion_kPa, r2, n,
// and friction_angle_c0_deg, the envelope with c held at 0.
void writeMohrCoulombTable(const std::string& path, const std::vector<std::string>& extra_axes,
                           const std::vector<ResultRow>& rows);

// initial_stress.csv: for each environment and gravity (and other axes), sigma_v, sigma_h and K0
// of the consolidation runs: mean and sample sd over the seeds, n_seeds.
void writeInitialStressTable(const std::string& path, const std::vector<std::string>& extra_axes,
                             const std::vector<ResultRow>& rows);

// The quantities both cutting tables use, in order.
const std::vector<std::string>& cuttingMeasures();

}  // namespace regolith::studies
