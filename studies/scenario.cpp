#include "studies/scenario.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/checkpoint.hpp"

namespace regolith::studies {

core::Material materialFrom(const ParamSet& p) {
  core::Material m;
  m.density = getReal(p, "material.density");
  m.thickness = getReal(p, "material.thickness");
  m.kn = getReal(p, "material.kn");
  m.ks = getReal(p, "material.ks");
  m.stiffness_is = core::stiffnessReadingByName(getString(p, "material.stiffness_is"));
  m.friction = getReal(p, "material.friction");
  m.rolling_beta = getReal(p, "material.rolling_beta");
  m.damping_ratio = getReal(p, "material.damping_ratio");
  m.shear_damping_ratio = getReal(p, "material.shear_damping_ratio");
  m.rolling_kappa = getReal(p, "material.rolling_kappa");
  m.rolling_damping = getReal(p, "material.rolling_damping");
  m.common_radius = core::commonRadiusByName(getString(p, "material.common_radius"));
  m.damping_clamp = getBool(p, "material.damping_clamp");
  m.lever_arm = core::leverArmByName(getString(p, "material.lever_arm"));
  m.limit_normal = core::limitNormalByName(getString(p, "material.limit_normal"));
  m.sliding_cap = core::slidingCapByName(getString(p, "material.sliding_cap"));
  return m;
}

core::Environment environmentFrom(const ParamSet& p) {
  core::Environment e;
  e.name = getString(p, "run.environment");
  e.vdw = getBool(p, "environment.vdw");
  e.hamaker = getReal(p, "environment.hamaker");
  e.layer_thickness = getReal(p, "environment.layer_thickness");
  return e;
}

double timeStepFrom(const ParamSet& p, double min_mass, double kn) {
  return core::stableTimeStep(min_mass, kn, getReal(p, "time.step_fraction"), getBool(p, "time.force_step"));
}

void addBin(core::World& w, double length, double height, double floor_friction, double side_friction) {
  w.addWall({.name = "floor", .a = {0, 0}, .b = {length, 0}, .surface = {.friction = floor_friction}});
  w.addWall({.name = "left", .a = {0, 0}, .b = {0, height}, .surface = {.friction = side_friction}});
  w.addWall({.name = "right", .a = {length, 0}, .b = {length, height}, .surface = {.friction = side_friction}});
}

SteppingLoop::SteppingLoop(const JobContext& ctx, std::int64_t chunk)
    : ctx_(ctx), chunk_(chunk), start_(std::chrono::steady_clock::now()), last_checkpoint_(start_) {}

double SteppingLoop::processSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double SteppingLoop::wallSeconds() const { return earlier_wall_seconds_ + processSeconds(); }

void SteppingLoop::checkpoint(const core::World& w, const std::map<std::string, std::string>& attrs) {
  auto all = attrs;
  if (extra_state)
    for (const auto& [k, v] : extra_state()) all[k] = v;
  all["loop.particle_steps"] = fmt::format("{}", particle_steps_);
  all["loop.wall_seconds"] = fmt::format("{}", wallSeconds());
  writeCheckpoint(w, ctx_.path("checkpoint.h5"), all);
  last_checkpoint_ = std::chrono::steady_clock::now();
  spdlog::info("checkpoint at step {} ({:.3g} particle-steps, {:.0f} s so far)", w.stepCount(), particle_steps_,
               wallSeconds());
}

void SteppingLoop::resume(const std::map<std::string, std::string>& a) {
  if (a.count("loop.particle_steps")) particle_steps_ = std::stod(a.at("loop.particle_steps"));
  if (a.count("loop.wall_seconds")) earlier_wall_seconds_ = std::stod(a.at("loop.wall_seconds"));
  spdlog::info("resumed from checkpoint.h5 ({:.3g} particle-steps, {:.0f} s done before)", particle_steps_,
               earlier_wall_seconds_);
}

bool SteppingLoop::run(core::World& w, std::int64_t phase_start_step, std::int64_t max_steps, bool resumed,
                       const std::function<bool(const core::World&)>& done,
                       const std::map<std::string, std::string>& attrs,
                       const std::function<Progress(const core::World&)>& progress) {
  const double n = static_cast<double>(w.particles().size());
  recent_.start(processSeconds(), particle_steps_);  // resumed: from the checkpoint's count
  for (bool first = true;; first = false) {
    const std::int64_t into_phase = w.stepCount() - phase_start_step;
    // Checks fall on whole chunks from the phase start. A checkpoint is written only after
    // the check at its step said "not done", so a run resumed there skips that check (its
    // diagnostics need one evaluated step) and carries on exactly as the straight run did.
    if (into_phase > 0 && into_phase % chunk_ == 0 && !(first && resumed) && done(w)) return true;
    if (into_phase >= max_steps) return false;
    if (ctx_.stop_requested()) {
      checkpoint(w, attrs);
      throw Interrupted();
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >=
        ctx_.checkpoint_interval_s)
      checkpoint(w, attrs);
    const std::int64_t to_boundary = std::min(chunk_ - into_phase % chunk_, max_steps - into_phase);
    w.run(to_boundary);
    w.checkStability();
    particle_steps_ += n * static_cast<double>(to_boundary);
    Progress pr = progress(w);
    pr.particle_steps = particle_steps_;
    // This process's rate over the last minute: the segments before a resume ran on other
    // cores, at other loads, and a pause (jobs stopped by hand) leaves it once a minute behind.
    pr.rate = recent_.update(processSeconds(), particle_steps_);
    ctx_.report(pr);
  }
}

}  // namespace regolith::studies
