#pragma once
// The paper's calibration results that figures and the report set beside ours, read from
// the repository's data/paper/paper_calibration.csv (the values are built in too, for
// when the file is missing).
#include <map>
#include <string>

#include "tables/analytic_cut.hpp"

namespace regolith::analysis {

struct PaperCalibration {
  // Peak Mohr-Coulomb envelopes of the biaxial tests.
  double phi_terrestrial_deg = 38.8, cohesion_terrestrial_kPa = 0;
  double phi_lunar_deg = 42.6, cohesion_lunar_kPa = 0.2;
  // Angle of repose at one damping ratio.
  double repose_deg = 31.25, repose_damping = 0.4;
  // The TJ-1 simulant's experimental range: only in the CSV's note, so built in here.
  double repose_experiment_min_deg = 30, repose_experiment_max_deg = 33;

  double frictionAngle(const std::string& environment) const;
  double cohesion(const std::string& environment) const;  // kPa
};

// `reference_dir` when given, else the checkout's data/paper.
std::string referenceDir(const std::string& reference_dir);

// Values found in DIR/paper_calibration.csv replace the built-in ones.
PaperCalibration readPaperCalibration(const std::string& reference_dir);

// The paper's peak envelopes by environment, as the earthmoving equation takes them.
std::map<std::string, tables::Envelope> paperEnvelopes(const std::string& reference_dir);

}  // namespace regolith::analysis
