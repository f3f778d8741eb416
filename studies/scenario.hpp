#pragma once
// What every scenario shares: the resolved model from a run's parameters, the bin, and the
// resumable stepping loop (chunks, periodic checkpoints, clean stop on a signal, progress).
#include <chrono>
#include <functional>
#include <map>
#include <string>

#include "core/world.hpp"
#include "studies/parameters.hpp"
#include "studies/windowed_rate.hpp"

namespace regolith::studies {

core::Material materialFrom(const ParamSet& p);
core::Environment environmentFrom(const ParamSet& p);  // "environment.*" of a run
// The rule of docs/model.md §4 with the manifest's fraction and guard.
double timeStepFrom(const ParamSet& p, double min_mass, double kn);

// Walls "floor", "left", "right" of a bin [0, length] x [0, height].
void addBin(core::World& w, double length, double height, double floor_friction, double side_friction);

// Thrown when a job stopped on request (SIGINT/SIGTERM) after writing its checkpoint.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted; checkpoint written") {}
};

struct Progress {
  std::string phase;
  double fraction = 0;       // of the job, 0..1
  double particle_steps = 0;
  double rate = 0;           // particle-steps per second of wall time, of this process
};

// A job's folder and the services a scenario needs from the runner.
struct JobContext {
  std::string dir;
  int threads = 1;
  double checkpoint_interval_s = 600;
  std::function<bool()> stop_requested = [] { return false; };
  std::function<void(const Progress&)> report = [](const Progress&) {};
  std::map<std::string, std::string> stamp;  // provenance for output files (run id, version, ...)

  std::string path(const std::string& name) const { return dir + "/" + name; }
};

// Steps `w` in chunks until `done(w)` (checked at whole chunks from `phase_start_step`) or
// `max_steps` since the phase start. Between chunks: progress, a periodic checkpoint (with
// `attrs` naming the phase), and on a stop request a checkpoint, then Interrupted.
// `resumed`: the world was just restored from this phase's checkpoint. True if done.
class SteppingLoop {
 public:
  SteppingLoop(const JobContext& ctx, std::int64_t chunk);
  bool run(core::World& w, std::int64_t phase_start_step, std::int64_t max_steps, bool resumed,
           const std::function<bool(const core::World&)>& done, const std::map<std::string, std::string>& attrs,
           const std::function<Progress(const core::World&)>& progress);
  // Checkpoints also carry the work done so far; resume() takes it back, so the totals
  // of a resumed job count every segment.
  void checkpoint(const core::World& w, const std::map<std::string, std::string>& attrs);
  void resume(const std::map<std::string, std::string>& checkpoint_attrs);
  // Called at every checkpoint: attributes to add (a scenario's own state) after writing
  // whatever side files that state needs.
  std::function<std::map<std::string, std::string>()> extra_state;
  double particleSteps() const { return particle_steps_; }
  double wallSeconds() const;

 private:
  double processSeconds() const;  // since this process made the loop
  const JobContext& ctx_;
  std::int64_t chunk_;
  std::chrono::steady_clock::time_point start_, last_checkpoint_;
  double particle_steps_ = 0;
  double earlier_wall_seconds_ = 0;
  WindowedRate recent_{60.0};  // particle-steps per second over the last minute
};

}  // namespace regolith::studies
