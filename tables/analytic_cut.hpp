#pragma once
// The earthmoving equation (earthmoving.hpp) for a cutting run's blade and ground, with the
// project's calibrated envelope: what the runner's summary.csv, the report, the figures and the
// excavator check set beside the DEM.
#include <map>
#include <string>
#include <vector>

#include "tables/earthmoving.hpp"

namespace regolith::tables {

struct Envelope {
  double phi_deg = 0, c_kPa = 0;
};

// The project's calibrated peak envelopes by environment (the biaxial calibration's
// mohr_coulomb.csv; a negative intercept read as c = 0 with the envelope through the origin);
// empty when the file is missing. `source` gets the file's name.
std::map<std::string, Envelope> projectEnvelopes(std::string* source = nullptr);
// The same from a given mohr_coulomb.csv (environment, friction_angle_deg, cohesion_kPa, ...,
// friction_angle_c0_deg); throws naming the file and line where a value is not a number.
std::map<std::string, Envelope> envelopesFrom(const std::string& mohr_coulomb_csv);

// The cut of a blade at `attack_deg` from vertical (positive: the tip leads and the top leans
// back, the rake from the horizontal 90 deg - attack_deg), `depth` deep, blade friction mu_blade, in a
// ground of solid density rho and void ratio e under g_factor x 9.8 m/s^2; no adhesion, no
// surcharge q (Pa) unless given.
// `surface`: the planar wedge of the earthmoving equation (the default, what summary.csv's
// analytic columns hold), or the lower-bound stress field of a curved failure
// (lowerBoundCut: past about 34 deg of lean for the calibrated soils and a blade of mu 0.5 a
// stress discontinuity takes the fan's place).
enum class FailureSurface { planar_wedge, lower_bound };
EarthmovingForce predictedCut(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                              double attack_deg, double blade_mu, double surcharge = 0,
                              FailureSurface surface = FailureSurface::planar_wedge);

// What the equation says vdW adds to a cut: the same blade in the same ground (rho, e) read
// with a terrestrial and a lunar envelope; lunar - terrestrial and its share of the lunar force,
// as vdw_fraction.csv reads the DEM's. With equal friction angles the increment is the cohesion
// term alone, the same at every g; a lunar angle above the terrestrial one adds a weight term
// that grows in proportion to g.
struct EnvironmentIncrement {
  double terrestrial = 0, lunar = 0;  // horizontal force, N/m
  double increment = 0;               // lunar - terrestrial, N/m
  double share = 0;                   // increment / lunar
};
EnvironmentIncrement predictedIncrement(const Envelope& terrestrial, const Envelope& lunar, double rho,
                                        double g_factor, double void_ratio, double depth, double attack_deg,
                                        double blade_mu, FailureSurface surface = FailureSurface::planar_wedge);

// The terrestrial cohesion c_T (kPa) at which the equation's share equals `share`, with the
// lunar soil carrying c_T plus (lunar.c_kPa - terrestrial.c_kPa) and each its own friction
// angle (the envelopes' c_kPa are read only for that difference). The share falls as c_T grows;
// NaN where `share` lies outside what c_T in [0, 100] kPa gives.
double impliedTerrestrialCohesion(const Envelope& terrestrial, const Envelope& lunar, double share, double rho,
                                  double g_factor, double void_ratio, double depth, double attack_deg,
                                  double blade_mu);

// The heap pushed up ahead of the blade as the equation's surcharge q (the paper's trapezium
// load): the weight per area of the soil above the initial surface over the failure wedge's top,
// from where the blade meets the surface (x_tip - d tan attack) to where the failure plane does
// (x_tip + d cot b), q = gamma x the mean of max(0, rise) there. The plane's angle b is the one
// the equation chooses with that q, so q and b are solved together (a fixed point from q = 0).
// `heap_x`, `heap_rise`: the surface profile (heap.csv), x increasing.
struct HeapCut {
  double q = 0;                  // Pa
  double mean_rise = 0;          // m, over [from_x, to_x]
  double from_x = 0, to_x = 0;   // the wedge's top, m
  int iterations = 0;
  EarthmovingForce force;        // with q
};
// With `surface` lower_bound, the span is the curved failure's (lowerBoundSurfaceReach ahead of
// where the blade meets the surface), fixed whatever q; NaN q and force where that field does not
// reach the blade's lean.
HeapCut predictedCutWithHeap(const Envelope& e, double rho, double g_factor, double void_ratio, double depth,
                             double attack_deg, double blade_mu, double tip_x, const std::vector<double>& heap_x,
                             const std::vector<double>& heap_rise,
                             FailureSurface surface = FailureSurface::planar_wedge);

}  // namespace regolith::tables
