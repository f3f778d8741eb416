#pragma once
// The earthmoving equation (earthmoving.hpp) for a cutting study's blade and ground, with the
// envelopes the report and figures set beside the DEM: the project's own biaxial calibration and
// the paper's.
#include <map>
#include <string>

#include "analysis/earthmoving.hpp"

namespace regolith::analysis {

struct Envelope {
  double phi_deg = 0, c_kPa = 0;
};

// The project's calibrated peak envelopes by environment (the biaxial calibration's
// mohr_coulomb.csv; a negative intercept read as c = 0 with the envelope through the origin);
// empty when the file is missing. `source` gets the file's name.
std::map<std::string, Envelope> projectEnvelopes(std::string* source = nullptr);
// The paper's (data/paper/paper_calibration.csv, or the built-in values).
std::map<std::string, Envelope> paperEnvelopes(const std::string& reference_dir);

// The cut of a blade at `attack_deg` from vertical, `depth` deep, blade friction mu_blade, in a
// ground of solid density rho and void ratio e under g_factor x 9.8 m/s^2; no adhesion, no
// surcharge.
EarthmovingForce predictedCut(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                              double attack_deg, double blade_mu);

}  // namespace regolith::analysis
