#pragma once
// Biaxial compression (docs/procedures.md §4): the specimen of the run's seed (width x height from
// specimen.length x specimen.height) between rigid platens, lateral walls servo-controlled to
// the confining stress, no gravity; isotropic confinement to sigma_3, then axial compression
// at a constant strain rate to biaxial.max_strain.
//
// Outputs in the run folder: series.csv (axial strain, deviator stress, volumetric strain,
// measured sigma_3, inertial number), result.json, final.h5.
#include <limits>
#include <string>
#include <vector>

#include "studies/parameters.hpp"
#include "studies/scenario.hpp"

namespace regolith::studies {

// Velocity of a servo wall (m/s along its outward normal) that moves it to the target stress:
// v = G (sigma - target), G = gain * A / (kn * max(1, contacts) * dt) (the PFC servo), capped.
double servoSpeed(double sigma, double target, double area, double kn, int contacts, double dt, double gain,
                  double cap);

struct MohrCoulomb {
  double friction_angle_deg = 0, cohesion_kPa = 0, r2 = 0;
  std::size_t n = 0;
  // The envelope with c held at 0 (t = s sin(phi), least squares through the origin): the
  // reading of a cohesionless soil, as the paper gives its terrestrial one. NaN without a point.
  double cohesionless_angle_deg = std::numeric_limits<double>::quiet_NaN();
};
// The envelope through peak states (sigma_1, sigma_3), compression positive: the line
// t = s sin(phi) + c cos(phi) through the points s = (sigma_1 + sigma_3)/2, t = (sigma_1 - sigma_3)/2;
// and, apart, the line t = s sin(phi) through them.
MohrCoulomb fitMohrCoulomb(const std::vector<double>& sigma1_kPa, const std::vector<double>& sigma3_kPa);

void runBiaxial(const ParamSet& p, const std::string& specimen_h5, const JobContext& ctx);

const std::vector<std::string>& biaxialColumns();

}  // namespace regolith::studies
