#include "studies/repose.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/checkpoint.hpp"
#include "studies/consolidation.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

const std::vector<std::string>& reposeColumns() {
  static const std::vector<std::string> c = {"n_particles",    "repose_angle_deg", "repose_fit_r2", "settle_time_s",
                                             "fit_points",     "runout_m",         "settled"};
  return c;
}

ReposeFit fitReposeAngle(const std::vector<SurfacePoint>& profile, double d, double discard) {
  ReposeFit f;
  f.angle_deg = NAN;
  if (profile.empty()) return f;
  double top = 0;
  for (const auto& pt : profile) top = std::max(top, pt.y);
  // Crest: the last point still within d of the top; toe: the first after it within d of the floor.
  std::size_t crest = 0;
  for (std::size_t i = 0; i < profile.size(); ++i)
    if (profile[i].y >= top - d) crest = i;
  std::size_t toe = profile.size() - 1;
  for (std::size_t i = crest; i < profile.size(); ++i)
    if (profile[i].y <= d) {
      toe = i;
      break;
    }
  const double xa = profile[crest].x, xb = profile[toe].x, cut = discard * (xb - xa);
  std::vector<double> x, y;
  for (std::size_t i = crest; i <= toe; ++i)
    if (profile[i].x >= xa + cut && profile[i].x <= xb - cut) {
      x.push_back(profile[i].x);
      y.push_back(profile[i].y);
    }
  f.points = static_cast<int>(x.size());
  if (x.size() < 3) return f;
  const tables::LinearFit line = tables::linearFit(x, y);
  f.angle_deg = std::atan(-line.slope) * 180.0 / std::numbers::pi;
  f.r2 = line.r2;
  f.x0 = x.front();
  f.x1 = x.back();
  return f;
}

double gateLiftSpeed(const ParamSet& p, double g) {
  const double froude = getReal(p, "repose.lift_froude");
  if (froude <= 0) return getReal(p, "repose.lift_speed");
  return froude * std::sqrt(g * getReal(p, "specimen.height"));
}

double slumpDuration(const ParamSet& p) {
  const double v = gateLiftSpeed(p, gravityAcceleration(p)), max_time = getReal(p, "repose.max_time");
  if (v <= 0) return max_time;
  return std::min(max_time, std::max(getReal(p, "repose.min_time"), getReal(p, "specimen.height") / v));
}

double slumpProgress(double clock_fraction, double gate_bottom, double heap_top) {
  const double cleared = heap_top > 0 ? gate_bottom / heap_top : 0.0;
  return std::clamp(std::max(clock_fraction, cleared), 0.0, 0.99);
}

ParamSet slumpParameters(const ParamSet& p) {
  // repose.damping_ratio damps the slump alone: one packing per seed, made with the material's
  // ratios, slumps at each value (a paired comparison; material.damping_ratio changes the packing).
  ParamSet slump = p;
  const double xi = getReal(p, "repose.damping_ratio");
  slump["material.damping_ratio"] = tables::slumpDampingRatio(xi, getReal(p, "material.damping_ratio"));
  if (getString(p, "repose.damping_scope") == "normal_and_shear")
    slump["material.shear_damping_ratio"] = tables::slumpDampingRatio(xi, getReal(p, "material.shear_damping_ratio"));
  return slump;
}

void runRepose(const ParamSet& p, const std::string& consolidated_h5, const JobContext& ctx) {
  const ParamSet slump = slumpParameters(p);
  core::World w = consolidationWorld(slump, consolidated_h5, ctx.threads);
  core::readCheckpoint(w, consolidated_h5);
  const double length = getReal(p, "specimen.length"), height = getReal(p, "specimen.height");
  const double runout = getReal(p, "repose.runout") * height;
  const auto& q = w.particles();
  double d_mean = 0, weight = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    d_mean += 2 * q.r[i] / static_cast<double>(q.size());
    weight += q.m[i] * std::abs(w.gravity().y());
  }
  // The run-out: a floor of the bin's roughness beyond the gate, closed by a stop; the domain
  // widens with it. Walls have no rolling resistance by default (docs/model.md §3), so a lone disk
  // on the floor would roll on without loss and the slump would never come to rest:
  // repose.floor_rolling gives the floors the disks' rolling resistance.
  const core::WallSurface floor{.friction = getReal(p, "walls.floor_friction"), .rolling = getBool(p, "repose.floor_rolling")};
  w.setWallSurface(w.wallIndex("floor"), floor);
  w.addWall({.name = "runout", .a = {length, 0}, .b = {length + runout, 0}, .surface = floor});
  w.addWall({.name = "stop", .a = {length + runout, 0}, .b = {length + runout, height}, .surface = {}});
  w.setDomain({-2 * d_mean, -2 * d_mean}, {length + runout + 2 * d_mean, 3.0 * height});
  const std::size_t gate = w.wallIndex("right");
  const double lift = gateLiftSpeed(p, std::abs(w.gravity().y()));
  const double t0 = w.time();

  SteppingLoop loop(ctx, 2000);
  bool resumed = false;
  std::int64_t phase_start = w.stepCount();  // the consolidated world's clock carries on
  if (fs::exists(ctx.path("checkpoint.h5"))) {
    const auto attrs = core::readCheckpointAttributes(ctx.path("checkpoint.h5"));
    readCheckpoint(w, ctx.path("checkpoint.h5"));  // the gate's state (removed or lifted) with it
    loop.resume(attrs);
    phase_start = std::stoll(attrs.at("repose.start_step"));
    resumed = true;
  } else {
    if (lift == 0) w.removeWall(gate);
    w.prepare();
  }
  // Lifting: the gate slides up at the set speed, opening from the floor.
  if (lift > 0) w.setWallDriver(gate, [lift](const core::World&, std::size_t, double) { return core::Vec2(0.0, lift); });
  const double dt = w.timeStep();
  const auto min_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "repose.min_time") / dt));
  const auto max_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "repose.max_time") / dt));
  const double expected_steps = slumpDuration(p) / dt;
  const double ke_limit = getReal(p, "repose.kinetic_ratio") * weight * d_mean;
  // A lifted gate holds the heap back until its lower end has cleared the top disk. The slow
  // drain under it can fall below the kinetic limit long before (at 5 g it did at 0.85 s,
  // leaving 79 deg), and a heap leaning on the gate is not at repose.
  auto heap_top = [](const core::World& ww) {
    const auto& pq = ww.particles();
    double top = 0;
    for (std::size_t i = 0; i < pq.size(); ++i) top = std::max(top, pq.y[i] + pq.r[i]);
    return top;
  };
  auto gate_bottom = [&](const core::World& ww) { return std::min(ww.wall(gate).a.y(), ww.wall(gate).b.y()); };
  auto gate_cleared = [&](const core::World& ww) { return lift <= 0 || gate_bottom(ww) > heap_top(ww); };
  const bool settled = loop.run(
      w, phase_start, max_steps, resumed,
      [&](const core::World& ww) {
        return ww.stepCount() - phase_start >= min_steps && ww.energy().kinetic() < ke_limit && gate_cleared(ww);
      },
      {{"stage", "repose"}, {"repose.start_step", std::to_string(phase_start)}},
      [&](const core::World& ww) {
        const double clock = static_cast<double>(ww.stepCount() - phase_start) / expected_steps;
        return Progress{"slump", lift > 0 ? slumpProgress(clock, gate_bottom(ww), heap_top(ww)) : slumpProgress(clock, 0, 0)};
      });

  const auto profile = surfaceProfile(q, 0.0, length + runout, 2 * d_mean);
  double reach = 0;
  for (std::size_t i = 0; i < q.size(); ++i) reach = std::max(reach, q.x[i] + q.r[i]);
  const bool stood = tables::reposeFaceStood(reach - length, getReal(p, "specimen.d_min"));
  // A face that stood has no slope: whatever the fit finds on its top is not an angle of repose.
  const ReposeFit fit = stood ? ReposeFit{.angle_deg = NAN} : fitReposeAngle(profile, d_mean, getReal(p, "repose.discard"));
  {
    tables::CsvWriter csv(ctx.path("surface.csv"), {"x_m", "surface_m", "fitted"});
    for (const auto& pt : profile)
      csv.row({tables::fmtNumber(pt.x), tables::fmtNumber(pt.y), pt.x >= fit.x0 && pt.x <= fit.x1 && fit.points ? "1" : "0"});
    csv.commit();
  }
  if (stood)
    spdlog::warn("the face stood: the disks spread {:.3g} m past the gate, no slope formed, so the slump gives "
                 "no angle of repose (the soil holds a {:.3g} m face at this gravity)",
                 reach - length, height);
  core::writeCheckpoint(w, ctx.path("final.h5"), {{"stage", "repose-final"}});
  tables::writeResult(ctx.path("result.json"),
              {{"n_particles", std::to_string(q.size())},
               {"repose_angle_deg", tables::fmtNumber(fit.angle_deg)},
               {"repose_fit_r2", tables::fmtNumber(fit.r2)},
               {"settle_time_s", tables::fmtNumber(w.time() - t0)},
               {"fit_points", std::to_string(fit.points)},
               {"runout_m", tables::fmtNumber(reach - length)},
               {"settled", settled ? "true" : "false"}},
              loop.particleSteps(), loop.wallSeconds());
  fs::remove(ctx.path("checkpoint.h5"));
}

}  // namespace regolith::studies
