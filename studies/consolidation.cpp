#include "studies/consolidation.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>
#include <fmt/os.h>

#include "core/checkpoint.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

double gravityAcceleration(const ParamSet& p) { return 9.8 * getReal(p, "run.gravity"); }

core::World consolidationWorld(const ParamSet& p, const std::string& specimen_h5, int threads) {
  const core::Material m = materialFrom(p);
  core::World w(m, environmentFrom(p));
  const core::Particles stored = core::readCheckpointParticles(specimen_h5);
  auto& q = w.particles();
  q.reserve(stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i) q.add(stored.id[i], stored.x[i], stored.y[i], stored.r[i], m.density, m.thickness);
  w.setThreads(threads);
  w.setGravity({0.0, -gravityAcceleration(p)});
  w.setTimeStep(timeStepFrom(p, q.minMass(), w.diskContactLaw().kn));
  w.setSkin(0.1 * q.minRadius());
  const double length = getReal(p, "specimen.length");
  const double height = getReal(p, "specimen.height"), margin = 2 * q.maxRadius();
  addBin(w, length, 3.0 * height, getReal(p, "walls.floor_friction"), getReal(p, "walls.side_friction"));
  w.setDomain({-margin, -margin}, {length + margin, 3.0 * height});
  return w;
}

const std::vector<std::string>& consolidationColumns() {
  static const std::vector<std::string> c = {"n_particles", "void_ratio", "coordination_number",
                                             "sigma_v_kPa_per_m", "sigma_h_kPa_per_m", "k0",
                                             "surface_m", "settle_time_s", "peak_floor_load", "equilibrium"};
  return c;
}

double consolidationGravityFactor(const ParamSet& p, double t) {
  const double relax = getReal(p, "consolidation.relax_time");
  const double ramp = getReal(p, "consolidation.gravity_ramp_time");
  if (t < relax) return 0.0;
  if (ramp <= 0 || t >= relax + ramp) return 1.0;
  return (t - relax) / ramp;
}

ConsolidationResult runConsolidation(const ParamSet& p, const std::string& specimen_h5, const JobContext& ctx) {
  core::World w = consolidationWorld(p, specimen_h5, ctx.threads);
  const auto& q = w.particles();
  const double g = gravityAcceleration(p);
  double weight = 0, d_mean = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    weight += q.m[i] * g;
    d_mean += 2 * q.r[i];
  }
  d_mean /= static_cast<double>(q.size());

  SteppingLoop loop(ctx, 2000);
  bool resumed = false;
  double peak_floor = 0;  // the most the floor has carried so far, N per m of thickness
  if (std::filesystem::exists(ctx.path("checkpoint.h5"))) {
    core::readCheckpoint(w, ctx.path("checkpoint.h5"));
    const auto attrs = core::readCheckpointAttributes(ctx.path("checkpoint.h5"));
    loop.resume(attrs);
    if (const auto it = attrs.find("peak_floor_N"); it != attrs.end()) peak_floor = std::stod(it->second);
    resumed = true;
  }
  loop.extra_state = [&] { return std::map<std::string, std::string>{{"peak_floor_N", fmt::format("{:.17g}", peak_floor)}}; };
  const std::size_t floor = w.wallIndex("floor");
  w.addObserver(1, [&](const core::World& ww) { peak_floor = std::max(peak_floor, -ww.wall(floor).force.y()); });
  const double dt = w.timeStep();
  // Gravity switched on gradually: applied at once, the ground falls onto itself, overshoots
  // its weight and the friction holds the horizontal stress of that overshoot. The force of
  // each step takes the gravity of its end time, the first step's that of the onset (as the
  // grounds made so far had it); a run resumed at any step, step 0 included, sets it the same way.
  const double settle_from = getReal(p, "consolidation.relax_time") + getReal(p, "consolidation.gravity_ramp_time");
  const auto set_gravity = [&p, g](core::World& ww) {
    const double t = ww.stepCount() == 0 ? 0.0 : ww.time() + ww.timeStep();
    ww.setGravity({0.0, -g * consolidationGravityFactor(p, t)});
  };
  if (settle_from > 0) {
    set_gravity(w);
    w.addObserver(1, [&](const core::World&) { set_gravity(w); });
  }
  if (!resumed) w.prepare();
  const auto min_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "consolidation.min_time") / dt));
  const auto settle_steps = static_cast<std::int64_t>(std::ceil(settle_from / dt));
  const auto max_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "consolidation.max_time") / dt)) + settle_steps;
  const double ratio = getReal(p, "consolidation.unbalanced_ratio");
  const double ke_limit = getReal(p, "consolidation.kinetic_ratio") * weight * d_mean;

  ConsolidationResult r;
  r.equilibrium = loop.run(
      w, 0, max_steps, resumed,
      [&](const core::World& ww) {
        return ww.stepCount() >= std::max(min_steps, settle_steps) && ww.energy().kinetic() < ke_limit &&
               ww.maxUnbalancedForceRatio() < ratio;
      },
      {{"stage", "consolidation"}},
      [&](const core::World& ww) {
        return Progress{"consolidation", std::min(0.99, static_cast<double>(ww.stepCount()) / max_steps)};
      });
  w.clearObservers();
  w.setGravity({0.0, -g});
  r.peak_floor_load = peak_floor / weight;

  // The ground at equilibrium is what later stages start from.
  const double length = getReal(p, "specimen.length"), margin = getReal(p, "consolidation.wall_margin");
  const double x0 = std::min(margin, 0.25 * length), x1 = length - x0;
  r.n_particles = static_cast<int>(q.size());
  r.surface_m = surfaceHeight(q, x0, x1, 2.0 * d_mean);
  r.void_ratio = stripVoidRatios(q, length, 0.0, r.surface_m, 1)[0];
  r.coordination_number = coordinationNumber(w);
  r.settle_time_s = w.time();
  core::writeCheckpoint(w, ctx.path("consolidated.h5"), {{"stage", "consolidated"}});

  // The initial stress state, away from the side walls, averaged over further cycling: the
  // equilibrium criteria still let the ground ring vertically by ~2 % of its weight, which
  // one snapshot of the contact forces would take for stress.
  const double average_time = getReal(p, "consolidation.average_time");
  const auto average_steps = static_cast<std::int64_t>(std::ceil(average_time / dt));
  const double strip = getReal(p, "consolidation.strip_height");
  r.profile = stressProfile(w, x0, x1, strip, r.surface_m, 2.0 * d_mean);
  if (average_steps > 0) {
    const std::int64_t every = std::max<std::int64_t>(1, average_steps / 200);
    std::vector<StressStrip> sum(r.profile.size());
    int samples = 0;
    w.addObserver(every, [&](const core::World& ww) {
      const auto now = stressProfile(ww, x0, x1, strip, r.surface_m, 2.0 * d_mean);
      for (std::size_t k = 0; k < sum.size(); ++k) {
        sum[k].sigma_v += now[k].sigma_v;
        sum[k].sigma_h += now[k].sigma_h;
      }
      ++samples;
    });
    w.run(average_steps);
    w.clearObservers();
    for (std::size_t k = 0; k < sum.size(); ++k) {
      r.profile[k].sigma_v = sum[k].sigma_v / samples;
      r.profile[k].sigma_h = sum[k].sigma_h / samples;
    }
  }
  std::vector<double> depth, sv, sh;
  for (const auto& s : r.profile) {
    depth.push_back(s.depth);
    sv.push_back(s.sigma_v / 1e3);
    sh.push_back(s.sigma_h / 1e3);
  }
  r.sigma_v_kPa_per_m = slopeThroughOrigin(depth, sv);
  r.sigma_h_kPa_per_m = slopeThroughOrigin(depth, sh);
  r.k0 = r.sigma_v_kPa_per_m != 0 ? r.sigma_h_kPa_per_m / r.sigma_v_kPa_per_m : 0;
  {
    tables::CsvWriter csv(ctx.path("profile.csv"), {"depth_m", "sigma_v_kPa", "sigma_h_kPa", "k0", "void_ratio", "contacts"});
    for (const auto& s : r.profile)
      csv.row({tables::fmtNumber(s.depth), tables::fmtNumber(s.sigma_v / 1e3), tables::fmtNumber(s.sigma_h / 1e3),
               tables::fmtNumber(s.sigma_v != 0 ? s.sigma_h / s.sigma_v : 0.0), tables::fmtNumber(s.void_ratio),
               std::to_string(s.contacts)});
    csv.commit();
  }
  tables::writeResult(ctx.path("result.json"),
              {{"n_particles", std::to_string(r.n_particles)},
               {"void_ratio", tables::fmtNumber(r.void_ratio)},
               {"coordination_number", tables::fmtNumber(r.coordination_number)},
               {"sigma_v_kPa_per_m", tables::fmtNumber(r.sigma_v_kPa_per_m)},
               {"sigma_h_kPa_per_m", tables::fmtNumber(r.sigma_h_kPa_per_m)},
               {"k0", tables::fmtNumber(r.k0)},
               {"surface_m", tables::fmtNumber(r.surface_m)},
               {"settle_time_s", tables::fmtNumber(r.settle_time_s)},
               {"peak_floor_load", tables::fmtNumber(r.peak_floor_load)},
               {"equilibrium", r.equilibrium ? "true" : "false"}},
              loop.particleSteps() + static_cast<double>(average_steps) * static_cast<double>(q.size()),
              loop.wallSeconds());
  std::filesystem::remove(ctx.path("checkpoint.h5"));
  return r;
}

}  // namespace regolith::studies
