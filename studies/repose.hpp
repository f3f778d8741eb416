#pragma once
// The angle of repose (slump test, docs/procedures.md §4): the consolidated box of the run's seed,
// gravity and environment loses its right wall (removed, or lifted slowly) and slumps onto a
// rough run-out floor until the kinetic energy is negligible; the angle is fitted to the top
// of the slope, its crest and toe discarded.
//
// Outputs in the run folder: result.json, surface.csv (the final surface profile), final.h5.
#include <string>
#include <vector>

#include "studies/measure.hpp"
#include "studies/parameters.hpp"
#include "studies/scenario.hpp"
#include "tables/repose_reading.hpp"

namespace regolith::studies {

struct ReposeFit {
  double angle_deg = 0, r2 = 0;
  double x0 = 0, x1 = 0;  // the stretch of surface the line was fitted to
  int points = 0;
};

// Fits the slope of a surface profile: the stretch where it falls from its crest (the last
// point within `d` of the highest) to its toe (the first point within `d` of the floor),
// less `discard` of that stretch at each end. NaN angle if fewer than 3 points remain.
ReposeFit fitReposeAngle(const std::vector<SurfacePoint>& profile, double d, double discard);

// The gate's lifting speed, m/s (0: removed at once). The heap forms as the disks drain under
// the rising gate at a speed that scales as sqrt(g H), and a slower gate leaves it steeper
// (1 g: 23.5 deg at 0.05 m/s, 28.5 deg at 0.025 m/s), so comparing gravities at one angle
// of repose takes one Froude number v / sqrt(g H): repose.lift_froude. g in m/s^2.
double gateLiftSpeed(const ParamSet& p, double g);

// How long the slump is expected to last, s, for the ETA and the work estimate: a lifted gate
// holds the heap back until it has risen about the box's height H (its runs settled at 0.7-0.8
// of H / v), so H / v within [min_time, max_time]; a gate removed at once, to max_time.
double slumpDuration(const ParamSet& p);

// How far a slump has got (0-0.99), for its progress line and the study's ETA. A lifted slump
// ends once the gate's lower end has cleared the heap's top, which falls as the heap drains, so
// the gate's height over that top runs ahead of the clock's share of a full lift (H / v), which
// ends at 0.7-0.9 of it; the larger of the two is shown. `gate_bottom`, `heap_top` in m from the
// floor; for a gate removed at once pass heap_top = 0: the clock's share alone.
double slumpProgress(double clock_fraction, double gate_bottom, double heap_top);

// The parameters the slump steps with: the run's, with repose.damping_ratio in place of the
// material's xi_n, and of its xi_s too where repose.damping_scope is "normal_and_shear" (Table 1
// has one viscous damping ratio for both dashpots). The packing is made with the material's.
ParamSet slumpParameters(const ParamSet& p);

void runRepose(const ParamSet& p, const std::string& consolidated_h5, const JobContext& ctx);

const std::vector<std::string>& reposeColumns();

}  // namespace regolith::studies
