#pragma once
// Gravity consolidation of a stored specimen and the initial stress state (docs/procedures.md §2).
#include <string>
#include <vector>

#include "studies/measure.hpp"
#include "studies/parameters.hpp"
#include "studies/scenario.hpp"

namespace regolith::studies {

struct ConsolidationResult {
  int n_particles = 0;
  double void_ratio = 0, coordination_number = 0;
  double sigma_v_kPa_per_m = 0, sigma_h_kPa_per_m = 0, k0 = 0;
  double surface_m = 0, settle_time_s = 0;
  // The most the floor carried while the ground settled, over the ground's weight: above 1
  // where the ground fell onto itself and overshot.
  double peak_floor_load = 0;
  bool equilibrium = false;
  std::vector<StressStrip> profile;
};

// The run's gravity, m/s^2: run.gravity in multiples of 9.8.
double gravityAcceleration(const ParamSet& p);

// The share of g that consolidation applies at time t: none while the specimen relaxes
// (consolidation.relax_time), then rising linearly over consolidation.gravity_ramp_time.
double consolidationGravityFactor(const ParamSet& p, double t);

// The world a cutting or consolidation run starts from: the specimen's disks at rest in the
// bin, with the run's model, gravity and time step.
core::World consolidationWorld(const ParamSet& p, const std::string& specimen_h5, int threads);

// Cycles to equilibrium (resuming from ctx's checkpoint if there is one), measures, and writes
// consolidated.h5, profile.csv and summary.csv into ctx.dir.
ConsolidationResult runConsolidation(const ParamSet& p, const std::string& specimen_h5, const JobContext& ctx);

// Scenario columns of summary.csv for "consolidation", in order.
const std::vector<std::string>& consolidationColumns();

}  // namespace regolith::studies
