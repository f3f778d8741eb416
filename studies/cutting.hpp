#pragma once
// The soil cutting test (docs/procedures.md §3): a rigid blade driven through the consolidated
// ground of the run's seed, gravity and environment; force, moment and energy series, field
// snapshots, and the run's reductions.
//
// Outputs in the run folder: series.csv, series.h5, heap.csv, final.h5, result.json,
// snapshots/{particles,maps}_NNN.{vtp,vti} indexed by snapshots/{particles,maps}.pvd.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "studies/parameters.hpp"
#include "studies/scenario.hpp"

namespace regolith::studies {

// Blade speed at `t` seconds after the cut began: uniform acceleration to v over t_a.
double bladeSpeed(double v, double acceleration_time, double t);

struct CuttingSetup {
  std::size_t blade = 0;     // wall index
  core::Vec2 tip0{0, 0}, top0{0, 0};  // blade ends at the start, m
  double surface = 0;        // initial ground surface, m
  double start_time = 0;     // world time when the cut began, s
  std::int64_t start_step = 0;  // ... and the world's step count then (its clock carries on)
  double d_mean = 0;
  std::size_t removed = 0;   // disks taken out from behind and under an inclined blade
};

// Takes out of `w` the disks an inclined blade from `tip` to `top` would cut through and those
// behind it (on its side away from the soil) above the tip's height, with their contacts'
// history; how many.
std::size_t clearBehindBlade(core::World& w, const core::Vec2& tip, const core::Vec2& top);

// The consolidated ground (floor, left, right walls, its full state) with the left wall cut
// at the blade tip and the blade added at the left of the bin, driven by the kinematics.
core::World cuttingWorld(const ParamSet& p, const std::string& consolidated_h5, int threads, CuttingSetup& setup);

// One row of the series, recorded each output interval of blade travel.
struct SeriesRow {
  std::int64_t step = 0;
  double time = 0;          // since the cut began, s
  double displacement = 0;  // of the blade tip along x, m
  double fx = 0;            // cutting resistance: the disks' push on the blade against its motion, N/m
  double fy = 0;            // vertical force of the disks on the blade, up positive, N/m
  double moment_tip = 0;    // of the disks' forces about the blade tip, N m/m (counter-clockwise +)
  double moment_joint = 0;  // ... about the blade's top end (the joint)
  double energy = 0;        // W = sum F_x ds, accumulated every step, J/m
  double kinetic = 0;       // of all disks, J/m
  int contacts = 0;         // blade contacts
};
const std::vector<std::string>& seriesColumns();

// How a series is read (cutting.smoothing_window, peak_drop, energy_at, mean_force_from/to).
struct SeriesReading {
  double window = 2e-3, drop = 0.1, energy_at = 0.0825;
  double mean_from = 0.005, mean_to = 0.025;
};
SeriesReading seriesReadingFrom(const ParamSet& p);

struct CuttingReductions {
  // The initial peak of the smoothed F_x; where none is followed by the drop (peak_found
  // false), the largest smoothed F_x of the series stands in for it.
  double peak_force = 0, peak_displacement = 0;
  double peak_moment = 0, moment_arm = 0;              // about the tip, at the peak
  double peak_moment_joint = 0, moment_arm_joint = 0;  // about the joint (the blade's top end)
  bool peak_found = false;
  double max_force = 0, energy = 0;
  // F_x over [mean_from, mean_to] of travel, unsmoothed: a level no single stick-slip swings.
  double mean_force = 0, force_sd = 0;
  std::vector<double> fx_smooth, moment_smooth, moment_joint_smooth;
};
// Centred smoothing, initial peak, moments and arms at the peak, W at `energy_at`, the mean
// force over the window (pure).
CuttingReductions reduceSeries(const std::vector<SeriesRow>& rows, const SeriesReading& reading);

// The reductions as result.json columns (peak_force_N_per_m, ..., force_sd_N_per_m).
std::map<std::string, std::string> reductionColumns(const CuttingReductions& red);

// series.csv: the rows, then the smoothed force, moment, arm and joint moment.
void writeSeriesCsv(const std::string& path, const std::vector<SeriesRow>& rows, const CuttingReductions& red);

// A finished run's reductions worked out again from its series.csv, after a change in how a
// series is read (e.g. max F_x): the result.json columns that differ are rewritten, atomically,
// and their names returned. The measurement itself (series, heap, snapshots) is not touched;
// a smoothing that would no longer give series.csv's smoothed columns is refused (rerun).
std::vector<std::string> reduceRecordedSeriesAgain(const ParamSet& p, const std::string& run_dir);

// Runs the cut (resuming from ctx's checkpoint if there is one) and writes the outputs.
void runCutting(const ParamSet& p, const std::string& consolidated_h5, const JobContext& ctx);

// A manifest's cutting run: fail(key, message) where the depth, travel and reading windows do
// not fit the ground and each other.
void checkCuttingRun(const ParamSet& p, const std::function<void(const std::string&, const std::string&)>& fail);

// The scenario's name in manifests and run records.
inline constexpr const char* kCuttingScenario = "cutting";

// summary.csv's columns beside each cut's result: the earthmoving equation's horizontal force
// for the run's blade, depth, gravity and ground (tables/analytic_cut.hpp) with the project's
// calibrated envelope of the run's environment, its weight and cohesion parts, the envelope
// used, and the DEM's initial peak over it. NaN where no envelope is calibrated for it.
const std::vector<std::string>& analyticCutColumns();
std::map<std::string, std::string> analyticCut(const ParamSet& p, const std::map<std::string, std::string>& result);

// Scenario columns of summary.csv for "cutting", in order.
const std::vector<std::string>& cuttingColumns();

}  // namespace regolith::studies
