#pragma once
// `regolith excavator DIR --traction-coefficient MU --blade-width M [--safety-factor S] [--mass KG]`:
// the smallest machine whose traction holds a cutting study's peak resistance, by the DEM and by
// the earthmoving equation, at each gravity (or body) and environment; and, for a given machine,
// whether it can cut and how deep.
#include <string>
#include <vector>

namespace regolith::analysis {

constexpr double kStandardGravity = 9.8;  // m/s^2 per gravity factor, as in the paper

// Available traction, N: mu m g (all the weight on the driven running gear).
double availableTraction(double mass_kg, double mu, double gravity_factor);

// The smallest mass whose traction mu m g meets a demand (N) at a gravity factor.
double smallestMass(double demand_N, double mu, double gravity_factor);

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
  double traction = 0, demand = 0, margin = 0, ratio = 0;  // N, N, N, traction / demand (NaN without a mass)
  double deepest = 0;                                      // m
  bool from_depth_axis = false;
  std::string body;                 // the body whose gravity this is, if any
  double min_mass = 0;              // kg: safety x demand of the DEM's peak / (mu g)
  double analytic_force = 0;        // N/m: the earthmoving equation (planar wedge), our calibrated envelope
  double min_mass_analytic = 0;     // kg: the same from the equation
  // The same on a curved failure surface (its lower bound): NaN where that solution does not
  // reach (a blade leaning far back). A wedge over-predicts a rough blade's passive force, so the two
  // masses bracket the machine the equation asks for.
  double lower_bound_force = 0, min_mass_lower_bound = 0;
};

struct ExcavatorOptions {
  double mass = 0, mu = 0, width = 0;  // mass 0: no given machine, only the smallest one
  double safety = 1.0;                 // demand = safety x peak x width
  std::string out_dir;  // excavator.csv and excavator.png; default DIR
  std::string only;     // a --only filter (as for run); the runs left may sweep no axis but the depth
  bool plot = true;
};

int runExcavator(const std::string& dir, const ExcavatorOptions& options);

}  // namespace regolith::analysis
