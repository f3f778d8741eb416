#include "studies/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/checkpoint.hpp"
#include "core/counter_rng.hpp"
#include "studies/measure.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

namespace {

constexpr std::uint64_t kDiameterStream = 1, kJitterStream = 2;
constexpr std::size_t kPlate = 3;  // wall index after floor, left, right
constexpr double kPlateTolerance = 1e-9;  // m: the plate is at its target height
constexpr double kApproach = 0.01;        // s

}  // namespace

std::vector<double> drawDiameters(const ParamSet& p) {
  const double target = getReal(p, "specimen.length") * getReal(p, "specimen.height") /
                        (1.0 + getReal(p, "specimen.void_ratio"));
  const double dmin = getReal(p, "specimen.d_min"), dmax = getReal(p, "specimen.d_max");
  const auto seed = static_cast<std::uint64_t>(getInt(p, "run.rng_seed"));
  std::vector<double> d;
  double area = 0;
  for (std::uint64_t k = 0; area < target; ++k) {
    d.push_back(dmin + (dmax - dmin) * core::counterUniform(seed, kDiameterStream, k));
    area += std::numbers::pi / 4.0 * d.back() * d.back();
  }
  return d;
}

SpecimenReport generateSpecimen(const ParamSet& p, const JobContext& ctx) {
  const double length = getReal(p, "specimen.length"), e = getReal(p, "specimen.void_ratio");
  const double dmax = getReal(p, "specimen.d_max");
  const int layers = static_cast<int>(getInt(p, "specimen.layers"));
  const double u1 = getReal(p, "specimen.undercompaction"), pexp = getReal(p, "specimen.undercompaction_exponent");
  const double v_plate = getReal(p, "specimen.compaction_speed");
  const auto seed = static_cast<std::uint64_t>(getInt(p, "run.rng_seed"));

  // Compaction: the run's material with low friction, no vdW, no gravity.
  core::Material m = materialFrom(p);
  m.friction = getReal(p, "specimen.compaction_friction");
  core::World w(m, core::builtinEnvironment("terrestrial"));
  w.setGravity({0, 0});
  w.setThreads(ctx.threads);
  const auto diameters = drawDiameters(p);
  double d_min_drawn = INFINITY, d_sum = 0;
  for (double d : diameters) {
    d_min_drawn = std::min(d_min_drawn, d);
    d_sum += d;
  }
  const double m_min = m.density * std::numbers::pi * d_min_drawn * d_min_drawn / 4.0 * m.thickness;
  const double dt = timeStepFrom(p, m_min, w.diskContactLaw().kn);
  w.setTimeStep(dt);
  w.setSkin(0.1 * d_min_drawn / 2.0);
  const double wall_height = 20.0 * getReal(p, "specimen.height");
  addBin(w, length, wall_height, m.friction, 0.0);
  w.setDomain({-dmax, -dmax}, {length + dmax, wall_height});
  w.addWall({.name = "plate", .a = {length, wall_height}, .b = {0, wall_height}, .surface = {.friction = m.friction}});

  // Layers of equal solid area, in draw order; each layer's target height.
  std::vector<std::size_t> layer_end;
  std::vector<double> target_height, target_e;
  {
    double total = 0;
    for (double d : diameters) total += std::numbers::pi / 4.0 * d * d;
    double acc = 0;
    for (std::size_t i = 0; i < diameters.size(); ++i) {
      acc += std::numbers::pi / 4.0 * diameters[i] * diameters[i];
      const int k = static_cast<int>(layer_end.size());
      if (acc >= total * (k + 1) / layers - 1e-15 || i + 1 == diameters.size()) {
        layer_end.push_back(i + 1);
        const double uk = layers > 1 ? u1 * std::pow(static_cast<double>(layers - 1 - k) / (layers - 1), pexp) : 0.0;
        target_e.push_back(e * (1.0 + uk));
        target_height.push_back((1.0 + target_e.back()) * acc / length);
        if (static_cast<int>(layer_end.size()) == layers) break;
      }
    }
    if (static_cast<int>(layer_end.size()) != layers)
      throw std::runtime_error(fmt::format("specimen.layers = {}: too few disks ({}) for that many layers", layers,
                                           diameters.size()));
    layer_end.back() = diameters.size();
  }

  // The plate moves down to the layer's height, the last stretch exponentially (time
  // constant kApproach); it pauses while the packing pushes back with more than the capped
  // stress, so a layer that jams is compacted by creep at that stress, never crushed. A layer
  // that cannot reach its height in specimen.max_layer_time is reported as unsettled.
  std::size_t plate_layer = 0;  // the plate driver's current target
  const double f_max = getReal(p, "specimen.max_compaction_stress") * length * m.thickness;
  w.setWallDriver(kPlate, [&](const core::World& ww, std::size_t wall, double) {
    const core::Wall& plate = ww.wall(wall);
    const double y = plate.a.y(), h = target_height[plate_layer];
    if (y <= h + kPlateTolerance || plate.force.y() >= f_max) return core::Vec2(0, 0);
    return core::Vec2(0, -std::min({v_plate, (y - h) / kApproach, (y - h) / ww.timeStep()}));
  });

  SpecimenReport rep;
  SteppingLoop loop(ctx, 2000);
  int first_layer = 0;
  std::int64_t resume_start = -1;
  if (std::filesystem::exists(ctx.path("checkpoint.h5"))) {
    const auto attrs = core::readCheckpointAttributes(ctx.path("checkpoint.h5"));
    if (attrs.at("stage") != "specimen") throw std::runtime_error(ctx.path("checkpoint.h5") + ": not a specimen");
    core::readCheckpoint(w, ctx.path("checkpoint.h5"));
    first_layer = std::stoi(attrs.at("layer"));
    resume_start = std::stoll(attrs.at("layer_start_step"));
    rep.layers_unsettled = std::stoi(attrs.at("layers_unsettled"));
    loop.resume(attrs);
  }

  for (int k = first_layer; k < layers; ++k) {
    plate_layer = static_cast<std::size_t>(k);
    std::int64_t start = resume_start;
    const bool resumed = start >= 0;
    resume_start = -1;
    if (!resumed) {
      // Place the layer loosely on a jittered grid above the current top, plate above it.
      auto& q = w.particles();
      double top = 0;
      for (std::size_t i = 0; i < q.size(); ++i) top = std::max(top, q.y[i] + q.r[i]);
      const double pitch = 1.05 * dmax;
      double x = 0, y = top + 0.55 * dmax;
      for (std::size_t i = k == 0 ? 0 : layer_end[k - 1]; i < layer_end[k]; ++i) {
        const double r = diameters[i] / 2.0;
        if (x + 2 * r + 0.05 * dmax > length) {
          x = 0;
          y += pitch;
        }
        const double jitter = 0.04 * dmax * core::counterUniform(seed, kJitterStream, i);
        q.add(static_cast<std::uint32_t>(i + 1), x + 0.025 * dmax + jitter + r, y, r, m.density, m.thickness);
        x += 2 * r + 0.05 * dmax;
      }
      const double plate_y = y + pitch;
      w.wall(kPlate).a = {length, plate_y};
      w.wall(kPlate).b = {0, plate_y};
      w.prepare();
      start = w.stepCount();
    }
    const double mass = [&] {
      double s = 0;
      for (double mi : w.particles().m) s += mi;
      return s;
    }();
    const double ke_limit = getReal(p, "specimen.kinetic_fraction") * 0.5 * mass * v_plate * v_plate;
    const double ratio_limit = getReal(p, "specimen.equilibrium_ratio");
    const double h = target_height[k];
    const auto max_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "specimen.max_layer_time") / dt));
    const std::map<std::string, std::string> attrs = {{"stage", "specimen"},
                                                      {"layer", std::to_string(k)},
                                                      {"layer_start_step", std::to_string(start)},
                                                      {"layers_unsettled", std::to_string(rep.layers_unsettled)}};
    const bool settled = loop.run(
        w, start, max_steps, resumed,
        [&](const core::World& ww) {
          // An under-compacted layer at its height is often not jammed: its contacts are
          // passing collisions and the force ratio means nothing; then the energy decides.
          const core::Wall& plate = ww.wall(kPlate);
          const bool placed = plate.a.y() <= h + kPlateTolerance;
          const bool loaded = plate.force.y() > 1e-3 * f_max;
          return placed && ww.energy().kinetic() < ke_limit && (!loaded || ww.maxUnbalancedForceRatio() < ratio_limit);
        },
        attrs,
        [&](const core::World& ww) {
          const double into = static_cast<double>(ww.stepCount() - start) / max_steps;
          return Progress{fmt::format("specimen layer {}/{}", k + 1, layers), (k + std::min(0.9, 10 * into)) / layers};
        });
    if (!settled) ++rep.layers_unsettled;
    // A checkpoint at each layer's end: a kill loses at most one layer.
    loop.checkpoint(w, {{"stage", "specimen"},
                        {"layer", std::to_string(k + 1)},
                        {"layer_start_step", "-1"},
                        {"layers_unsettled", std::to_string(rep.layers_unsettled)}});
  }

  // Report: per-layer void ratios in N equal strips of the final height.
  const double final_height = w.wall(kPlate).a.y();
  rep.n_particles = static_cast<int>(w.particles().size());
  rep.layer_void_ratios = stripVoidRatios(w.particles(), length, 0.0, final_height, layers);
  rep.void_ratio = stripVoidRatios(w.particles(), length, 0.0, final_height, 1)[0];
  rep.layer_target = target_e;
  rep.simulated_time = w.time();
  rep.wall_time = loop.wallSeconds();
  rep.particle_steps = loop.particleSteps();

  core::writeCheckpoint(w, ctx.path("specimen.h5"), {{"stage", "specimen-final"}});
  nlohmann::json j = {{"n_particles", rep.n_particles},
                      {"void_ratio", rep.void_ratio},
                      {"height_m", final_height},
                      {"layer_void_ratios", rep.layer_void_ratios},
                      {"layer_targets", rep.layer_target},
                      {"layers_unsettled", rep.layers_unsettled},
                      {"simulated_time_s", rep.simulated_time},
                      {"wall_time_s", rep.wall_time},
                      {"particle_steps", rep.particle_steps}};
  tables::writeTextAtomically(ctx.path("specimen.json"), j.dump(2) + "\n");
  std::filesystem::remove(ctx.path("checkpoint.h5"));
  return rep;
}

}  // namespace regolith::studies
