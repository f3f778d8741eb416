#pragma once
// `regolith excavator DIR --mass KG --traction-coefficient MU --blade-width M`: can a machine
// pull its blade through the ground of a cutting study, at each gravity and environment?
#include <string>
#include <vector>

namespace regolith {

constexpr double kStandardGravity = 9.8;  // m/s^2 per gravity factor, as in the paper

// Available traction, N: mu m g (all the weight on the driven running gear).
double availableTraction(double mass_kg, double mu, double gravity_factor);

// Deepest cut when the resistance scales as F(z) = F0 (z / z0)^2 (Rankine, cohesionless):
// the depth where width * F(z) equals the traction.
double deepestCutSquareLaw(double z0, double force_per_m, double width, double traction);

// Deepest cut from forces measured at several depths (sorted or not): linear interpolation of
// width * F(z) where it crosses the traction; outside the measured depths the square law from
// the nearest measured depth. NaN without data.
double deepestCutFromDepths(const std::vector<double>& depths,
                            const std::vector<double>& force_per_m, double width, double traction);

struct ExcavatorCase {
  std::string environment;
  double gravity = 0;
  double depth = 0;                    // the study's depth (m)
  double peak_force = 0, peak_sd = 0;  // per metre of blade, mean and sd over seeds
  double traction = 0, demand = 0, margin = 0, ratio = 0;  // N, N, N, traction / demand
  double deepest = 0;                                      // m
  bool from_depth_axis = false;
};

struct ExcavatorOptions {
  double mass = 0, mu = 0, width = 0;
  std::string out_dir;  // excavator.csv and excavator.png; default DIR
  bool plot = true;
};

int runExcavator(const std::string& dir, const ExcavatorOptions& options);

}  // namespace regolith
