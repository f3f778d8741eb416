#include "studies/cutting.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/checkpoint.hpp"
#include "core/hdf5_io.hpp"
#include "studies/consolidation.hpp"
#include "studies/manifest.hpp"
#include "studies/measure.hpp"
#include "studies/snapshots.hpp"
#include "tables/analytic_cut.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

double bladeSpeed(double v, double acceleration_time, double t) {
  if (t <= 0) return 0.0;
  return acceleration_time > 0 && t < acceleration_time ? v * t / acceleration_time : v;
}

const std::vector<std::string>& seriesColumns() {
  static const std::vector<std::string> c = {
      "step",          "time_s",          "displacement_m", "fx_N_per_m",           "fy_N_per_m",
      "moment_tip_Nm_per_m", "moment_joint_Nm_per_m", "energy_J_per_m", "kinetic_J_per_m", "blade_contacts"};
  return c;
}

const std::vector<std::string>& cuttingColumns() {
  static const std::vector<std::string> c = {
      "n_particles",         "peak_force_N_per_m", "peak_displacement_m", "peak_moment_Nm_per_m",
      "moment_arm_m",        "energy_J_per_m",     "coordination_number", "affected_particles",
      "affected_mean_velocity_m_per_s", "heap_height_m", "heap_front_slope_deg", "peak_found",
      "max_force_N_per_m",   "final_displacement_m", "peak_moment_joint_Nm_per_m", "moment_arm_joint_m",
      "mean_force_N_per_m",  "force_sd_N_per_m"};
  return c;
}

const std::vector<std::string>& analyticCutColumns() {
  static const std::vector<std::string> c = {"analytic_force_N_per_m", "analytic_weight_part_N_per_m",
                                             "analytic_cohesion_part_N_per_m", "analytic_friction_angle_deg",
                                             "analytic_cohesion_kPa", "peak_over_analytic"};
  return c;
}

std::map<std::string, std::string> analyticCut(const ParamSet& p, const std::map<std::string, std::string>& result) {
  static const std::map<std::string, tables::Envelope> envelopes = tables::projectEnvelopes();
  std::map<std::string, std::string> out;
  for (const auto& c : analyticCutColumns()) out[c] = tables::fmtNumber(std::nan(""));
  const auto e = envelopes.find(getString(p, "run.environment"));
  if (e == envelopes.end()) return out;
  const tables::EarthmovingForce f =
      tables::predictedCut(e->second, getReal(p, "material.density"), getReal(p, "run.gravity"),
                           getReal(p, "specimen.void_ratio"), getReal(p, "cutting.depth"),
                           getReal(p, "cutting.attack_angle"), getReal(p, "walls.blade_friction"));
  out["analytic_force_N_per_m"] = tables::fmtNumber(f.horizontal);
  out["analytic_weight_part_N_per_m"] = tables::fmtNumber(f.weight_part);
  out["analytic_cohesion_part_N_per_m"] = tables::fmtNumber(f.cohesion_part);
  out["analytic_friction_angle_deg"] = tables::fmtNumber(e->second.phi_deg);
  out["analytic_cohesion_kPa"] = tables::fmtNumber(e->second.c_kPa);
  const auto peak = result.find("peak_force_N_per_m");
  if (peak != result.end() && f.horizontal > 0) out["peak_over_analytic"] = tables::fmtNumber(std::stod(peak->second) / f.horizontal);
  return out;
}

std::size_t clearBehindBlade(core::World& w, const core::Vec2& tip, const core::Vec2& top) {
  const core::Particles& q = w.particles();
  const core::Vec2 along = (top - tip) / (top - tip).norm();
  const core::Vec2 forward(along.y(), -along.x());  // the side the soil is on
  std::vector<std::size_t> keep;
  std::set<std::uint32_t> gone;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const core::Vec2 d = core::Vec2(q.x[i], q.y[i]) - tip;
    const double t = std::clamp(d.dot(along), 0.0, (top - tip).norm());
    const bool touches = (d - t * along).norm() < q.r[i];
    const bool behind = q.y[i] >= tip.y() && d.dot(forward) < 0.0;
    if (touches || behind) gone.insert(q.id[i]);
    else keep.push_back(i);
  }
  if (gone.empty()) return 0;
  core::Particles kept = q;
  kept.permute(keep);
  const auto without = [&](std::vector<core::HistoryEntry> h, bool pair) {
    std::erase_if(h, [&](const core::HistoryEntry& e) {
      const auto first = static_cast<std::uint32_t>(e.key >> 32), second = static_cast<std::uint32_t>(e.key & 0xffffffffu);
      return gone.count(first) || (pair && gone.count(second));
    });
    return h;
  };
  w.restore(std::move(kept), w.time(), w.stepCount(), without(w.pairHistory(), true), without(w.wallHistory(), false));
  return gone.size();
}

core::World cuttingWorld(const ParamSet& p, const std::string& consolidated_h5, int threads, CuttingSetup& s) {
  core::World w = consolidationWorld(p, consolidated_h5, threads);
  core::readCheckpoint(w, consolidated_h5);
  const auto& q = w.particles();
  s.d_mean = 0;
  for (std::size_t i = 0; i < q.size(); ++i) s.d_mean += 2 * q.r[i] / static_cast<double>(q.size());
  const double length = getReal(p, "specimen.length");
  const double margin = std::min(getReal(p, "consolidation.wall_margin"), 0.25 * length);
  s.surface = surfaceHeight(q, margin, length - margin, 2 * s.d_mean);
  s.start_time = w.time();
  s.start_step = w.stepCount();

  const double depth = getReal(p, "cutting.depth");
  const double angle = getReal(p, "cutting.attack_angle") * std::numbers::pi / 180.0;
  const double above = getReal(p, "cutting.blade_above_surface");
  // Where the blade stands. A positive attack angle has the tip lead and the top lean back
  // (rake 90 deg - angle): such a blade crosses the surface at x = 0, where the bin's left side
  // was, its tip depth x tan(angle) ahead; a vertical one stands at x = 0, and one leaning
  // forward has its tip there. The left wall stays below the tip and the blade takes its place
  // above it, an inclined one once the disks it would cut through and the soil behind it are
  // taken out (the blade is set in place, not driven in).
  s.tip0 = {std::max(0.0, depth * std::tan(angle)), s.surface - depth};
  const double length_along = (depth + above) / std::cos(angle);
  s.top0 = s.tip0 + length_along * core::Vec2(-std::sin(angle), std::cos(angle));
  w.wall(w.wallIndex("left")).b = {0.0, s.tip0.y()};
  if (angle != 0.0) s.removed = clearBehindBlade(w, s.tip0, s.top0);
  const double v = getReal(p, "cutting.speed"), ta = getReal(p, "cutting.acceleration_time");
  const double t0 = s.start_time;
  s.blade = w.addWall({.name = "blade",
                       .a = s.tip0,
                       .b = s.top0,
                       .surface = {.friction = getReal(p, "walls.blade_friction"),
                                   .rolling = getBool(p, "walls.blade_rolling"),
                                   .vdw = getBool(p, "walls.blade_vdw")}},
                      [v, ta, t0](const core::World&, std::size_t, double t_mid) {
                        return core::Vec2(bladeSpeed(v, ta, t_mid - t0), 0.0);
                      });
  return w;
}

void checkCuttingRun(const ParamSet& p, const std::function<void(const std::string&, const std::string&)>& fail) {
  const double depth = getReal(p, "cutting.depth"), height = getReal(p, "specimen.height");
  if (depth >= height - 2 * getReal(p, "specimen.d_max"))
    fail("cutting.depth", fmt::format("the blade tip ({} m deep) must stay above the floor of a {} m ground", depth, height));
  const double travel = getReal(p, "cutting.travel");
  if (getReal(p, "cutting.energy_at") > travel)
    fail("cutting.energy_at", fmt::format("{} m is beyond the blade travel {} m", getReal(p, "cutting.energy_at"), travel));
  if (getReal(p, "cutting.mean_force_from") >= getReal(p, "cutting.mean_force_to"))
    fail("cutting.mean_force_from", fmt::format("{} m is not below cutting.mean_force_to ({} m)",
                                                getReal(p, "cutting.mean_force_from"), getReal(p, "cutting.mean_force_to")));
  if (travel > 0.8 * getReal(p, "specimen.length")) fail("cutting.travel", "the blade would run into the far wall");
}

SeriesReading seriesReadingFrom(const ParamSet& p) {
  return {.window = getReal(p, "cutting.smoothing_window"),
          .drop = getReal(p, "cutting.peak_drop"),
          .energy_at = getReal(p, "cutting.energy_at"),
          .mean_from = getReal(p, "cutting.mean_force_from"),
          .mean_to = std::min(getReal(p, "cutting.mean_force_to"), getReal(p, "cutting.travel"))};
}

std::map<std::string, std::string> reductionColumns(const CuttingReductions& red) {
  return {{"peak_force_N_per_m", tables::fmtNumber(red.peak_force)},
          {"peak_displacement_m", tables::fmtNumber(red.peak_displacement)},
          {"peak_moment_Nm_per_m", tables::fmtNumber(red.peak_moment)},
          {"moment_arm_m", tables::fmtNumber(red.moment_arm)},
          {"energy_J_per_m", tables::fmtNumber(red.energy)},
          {"peak_found", red.peak_found ? "true" : "false"},
          {"max_force_N_per_m", tables::fmtNumber(red.max_force)},
          {"peak_moment_joint_Nm_per_m", tables::fmtNumber(red.peak_moment_joint)},
          {"moment_arm_joint_m", tables::fmtNumber(red.moment_arm_joint)},
          {"mean_force_N_per_m", tables::fmtNumber(red.mean_force)},
          {"force_sd_N_per_m", tables::fmtNumber(red.force_sd)}};
}

CuttingReductions reduceSeries(const std::vector<SeriesRow>& rows, const SeriesReading& reading) {
  CuttingReductions r;
  std::vector<double> s, fx, m, mj, e;
  for (const auto& row : rows) {
    s.push_back(row.displacement);
    fx.push_back(row.fx);
    m.push_back(row.moment_tip);
    mj.push_back(row.moment_joint);
    e.push_back(row.energy);
  }
  r.fx_smooth = tables::centredMovingAverage(s, fx, reading.window);
  r.moment_smooth = tables::centredMovingAverage(s, m, reading.window);
  r.moment_joint_smooth = tables::centredMovingAverage(s, mj, reading.window);
  tables::Peak peak = tables::initialPeak(s, r.fx_smooth, reading.drop);
  if (!rows.empty()) {
    // With no initial peak, the peak columns are read where the force is largest, by the same
    // rule as max F_x (never the raw samples at the series' end).
    const std::size_t largest = tables::smoothedMaximumAt(s, r.fx_smooth, reading.window);
    r.max_force = r.fx_smooth[largest];
    if (!peak.found) peak = {.found = false, .index = largest, .x = s[largest], .value = r.max_force};
  }
  r.peak_found = peak.found;
  r.peak_force = peak.value;
  r.peak_displacement = peak.x;
  if (!rows.empty()) {
    r.peak_moment = r.moment_smooth[peak.index];
    r.moment_arm = peak.value != 0 ? r.peak_moment / peak.value : 0.0;
    r.peak_moment_joint = r.moment_joint_smooth[peak.index];
    r.moment_arm_joint = peak.value != 0 ? r.peak_moment_joint / peak.value : 0.0;
  }
  r.energy = tables::interpolateAt(s, e, reading.energy_at);
  const tables::MeanSpread level = tables::windowStat(s, fx, reading.mean_from, reading.mean_to);
  r.mean_force = level.n ? level.mean : NAN;
  r.force_sd = level.n ? level.sd : NAN;
  return r;
}

void writeSeriesCsv(const std::string& path, const std::vector<SeriesRow>& rows, const CuttingReductions& red) {
  auto header = seriesColumns();
  header.insert(header.end(), {"fx_smooth_N_per_m", "moment_tip_smooth_Nm_per_m", "moment_arm_smooth_m",
                               "moment_joint_smooth_Nm_per_m"});
  tables::CsvWriter csv(path, header);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    csv.row({std::to_string(r.step), tables::fmtNumber(r.time), tables::fmtNumber(r.displacement), tables::fmtNumber(r.fx),
             tables::fmtNumber(r.fy), tables::fmtNumber(r.moment_tip), tables::fmtNumber(r.moment_joint), tables::fmtNumber(r.energy),
             tables::fmtNumber(r.kinetic), std::to_string(r.contacts), tables::fmtNumber(red.fx_smooth[i]),
             tables::fmtNumber(red.moment_smooth[i]),
             tables::fmtNumber(red.fx_smooth[i] > 0 ? red.moment_smooth[i] / red.fx_smooth[i] : 0.0),
             tables::fmtNumber(red.moment_joint_smooth[i])});
  }
  csv.commit();
}

namespace {

std::string rowText(const SeriesRow& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{}", r.step, tables::fmtNumber(r.time), tables::fmtNumber(r.displacement),
                     tables::fmtNumber(r.fx), tables::fmtNumber(r.fy), tables::fmtNumber(r.moment_tip), tables::fmtNumber(r.moment_joint),
                     tables::fmtNumber(r.energy), tables::fmtNumber(r.kinetic), r.contacts);
}

// The rows recorded before a checkpoint, read back exactly (shortest round-trip numbers).
std::vector<SeriesRow> readPartialSeries(const std::string& path) {
  std::vector<SeriesRow> rows;
  for (const auto& f : tables::readCsv(path).rows)
    rows.push_back({std::stoll(f.at(0)), std::stod(f.at(1)), std::stod(f.at(2)), std::stod(f.at(3)),
                    std::stod(f.at(4)), std::stod(f.at(5)), std::stod(f.at(6)), std::stod(f.at(7)),
                    std::stod(f.at(8)), std::stoi(f.at(9))});
  return rows;
}

std::string joinNumbers(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (double x : v) parts.push_back(tables::fmtNumber(x));
  return fmt::format("{}", fmt::join(parts, ";"));
}
std::vector<double> splitNumbers(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ';'))
    if (!x.empty()) v.push_back(std::stod(x));
  return v;
}

// Blade travel at which field snapshots are due, before the end (the end always gets one).
std::vector<double> snapshotSchedule(const ParamSet& p) {
  const double travel = getReal(p, "cutting.travel"), every = getReal(p, "cutting.snapshot_interval");
  std::vector<double> at = {0.0};
  if (every > 0)
    for (int k = 1; k * every < travel * (1 - 1e-12); ++k) at.push_back(k * every);
  const double e = getReal(p, "cutting.energy_at");
  if (e < travel) at.push_back(e);
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), at.end());
  return at;
}

struct Start {
  std::vector<double> x, y, theta;  // by id
};

class SnapshotWriter {
 public:
  SnapshotWriter(const fs::path& dir, const CuttingSetup& s, const ParamSet& p, const Start& start)
      : dir_(dir), setup_(s), start_(start), v_(getReal(p, "cutting.speed")),
        cell_(getReal(p, "cutting.map_cell") * s.d_mean), length_(getReal(p, "specimen.length")),
        height_(getReal(p, "specimen.height")) {}

  void write(const core::World& w, double displacement) {
    fs::create_directories(dir_);
    const std::size_t k = keys.size();
    const auto& q = w.particles();
    const auto cn = w.contactsPerParticle();
    std::vector<std::size_t> order(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return q.id[a] < q.id[b]; });
    ParticleSnapshot snap;
    snap.time = w.time() - setup_.start_time;
    snap.blade_displacement = displacement;
    snap.blade_speed = v_;
    const core::Wall& blade = w.wall(setup_.blade);
    snap.blade[0] = blade.a.x();
    snap.blade[1] = blade.a.y();
    snap.blade[2] = blade.b.x();
    snap.blade[3] = blade.b.y();
    snap.bin[0] = length_;
    snap.bin[1] = height_;
    for (std::size_t i : order) {
      const std::uint32_t id = q.id[i];
      snap.id.push_back(id);
      snap.x.push_back(q.x[i]);
      snap.y.push_back(q.y[i]);
      snap.radius.push_back(q.r[i]);
      snap.vx.push_back(q.vx[i]);
      snap.vy.push_back(q.vy[i]);
      snap.ux.push_back(q.x[i] - start_.x[id]);
      snap.uy.push_back(q.y[i] - start_.y[id]);
      snap.rotation.push_back(q.theta[i] - start_.theta[id]);
      snap.coordination.push_back(cn[i]);
    }
    const std::string stem = fmt::format("{:03d}", k);
    writeParticleSnapshot((dir_ / ("particles_" + stem + ".vtp")).string(), snap);
    double top = 0;
    for (std::size_t i = 0; i < q.size(); ++i) top = std::max(top, q.y[i] + q.r[i]);
    GridMap g = gridMaps(q, 0.0, 0.0, length_, top, cell_);
    g.time = snap.time;
    g.blade_displacement = displacement;
    writeGridMap((dir_ / ("maps_" + stem + ".vti")).string(), g);
    keys.push_back(displacement);
    writeCollections();
  }

  void writeCollections() const {
    std::vector<CollectionEntry> parts, maps;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      parts.push_back({keys[k], fmt::format("particles_{:03d}.vtp", k)});
      maps.push_back({keys[k], fmt::format("maps_{:03d}.vti", k)});
    }
    writeCollection((dir_ / "particles.pvd").string(), parts);
    writeCollection((dir_ / "maps.pvd").string(), maps);
  }

  std::vector<double> keys;  // blade displacement of each snapshot taken

 private:
  fs::path dir_;
  const CuttingSetup& setup_;
  const Start& start_;
  double v_, cell_, length_, height_;
};

void writeSeriesH5(const std::string& path, const std::vector<SeriesRow>& rows, const CuttingReductions& red,
                   const std::map<std::string, std::string>& stamp) {
  const std::string tmp = path + ".tmp";
  try {
    H5::H5File file(tmp, H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    for (const auto& [k, v] : stamp) core::h5::writeAttribute(root, k, v);
    core::h5::writeAttribute(root, "schema", std::int64_t{1});
    H5::Group g = file.createGroup("/series");
    const auto column = [&](auto get) {
      std::vector<double> v;
      for (const auto& r : rows) v.push_back(get(r));
      return v;
    };
    std::vector<std::int64_t> steps;
    for (const auto& r : rows) steps.push_back(r.step);
    core::h5::writeArray(g, "step", steps);
    core::h5::writeArray(g, "time_s", column([](const SeriesRow& r) { return r.time; }));
    core::h5::writeArray(g, "displacement_m", column([](const SeriesRow& r) { return r.displacement; }));
    core::h5::writeArray(g, "fx_N_per_m", column([](const SeriesRow& r) { return r.fx; }));
    core::h5::writeArray(g, "fy_N_per_m", column([](const SeriesRow& r) { return r.fy; }));
    core::h5::writeArray(g, "moment_tip_Nm_per_m", column([](const SeriesRow& r) { return r.moment_tip; }));
    core::h5::writeArray(g, "moment_joint_Nm_per_m", column([](const SeriesRow& r) { return r.moment_joint; }));
    core::h5::writeArray(g, "energy_J_per_m", column([](const SeriesRow& r) { return r.energy; }));
    core::h5::writeArray(g, "kinetic_J_per_m", column([](const SeriesRow& r) { return r.kinetic; }));
    core::h5::writeArray(g, "blade_contacts", column([](const SeriesRow& r) { return static_cast<double>(r.contacts); }));
    core::h5::writeArray(g, "fx_smooth_N_per_m", red.fx_smooth);
    core::h5::writeArray(g, "moment_tip_smooth_Nm_per_m", red.moment_smooth);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot write: {}", path, e.getDetailMsg()));
  }
  fs::rename(tmp, path);
}

}  // namespace

void runCutting(const ParamSet& p, const std::string& consolidated_h5, const JobContext& ctx) {
  CuttingSetup setup;
  core::World w = cuttingWorld(p, consolidated_h5, ctx.threads, setup);
  Start start;
  {
    const auto& q = w.particles();
    std::uint32_t max_id = 0;
    for (auto id : q.id) max_id = std::max(max_id, id);
    start.x.assign(max_id + 1, 0.0);
    start.y.assign(max_id + 1, 0.0);
    start.theta.assign(max_id + 1, 0.0);
    for (std::size_t i = 0; i < q.size(); ++i) {
      start.x[q.id[i]] = q.x[i];
      start.y[q.id[i]] = q.y[i];
      start.theta[q.id[i]] = q.theta[i];
    }
  }
  const double v = getReal(p, "cutting.speed");
  const double out_every = getReal(p, "cutting.output_interval");
  const auto schedule = snapshotSchedule(p);
  SnapshotWriter snapshots(fs::path(ctx.dir) / "snapshots", setup, p, start);

  // The observer's state; all of it travels in the checkpoint.
  std::vector<SeriesRow> rows;
  double energy = 0, last_s = 0;
  std::int64_t next_row = 0;
  std::size_t next_snapshot = 0;

  SteppingLoop loop(ctx, 2000);
  bool resumed = false;
  if (fs::exists(ctx.path("checkpoint.h5"))) {
    const auto attrs = core::readCheckpointAttributes(ctx.path("checkpoint.h5"));
    if (attrs.at("stage") != "cutting") throw std::runtime_error(ctx.path("checkpoint.h5") + ": not a cutting run");
    core::readCheckpoint(w, ctx.path("checkpoint.h5"));
    loop.resume(attrs);
    energy = std::stod(attrs.at("cut.energy"));
    next_row = std::stoll(attrs.at("cut.next_row"));
    snapshots.keys = splitNumbers(attrs.at("cut.snapshots"));
    next_snapshot = snapshots.keys.size();
    rows = readPartialSeries(ctx.path("series.partial.csv"));
    last_s = w.wall(setup.blade).a.x() - setup.tip0.x();
    resumed = true;
  } else {
    w.prepare();
  }
  const auto record = [&](const core::World& ww, double s) {
    const core::Wall& b = ww.wall(setup.blade);
    rows.push_back({ww.stepCount(), ww.time() - setup.start_time, s, -b.force.x(), b.force.y(),
                    b.momentAbout(b.a), b.momentAbout(b.b), energy, ww.energy().kinetic(), b.contacts});
  };
  if (!resumed) {
    record(w, 0.0);
    next_row = 1;
    snapshots.write(w, 0.0);
    next_snapshot = 1;
  }
  // Every step: W = sum F_x ds with the step's own force and travel; rows and snapshots when
  // the blade passes their displacement.
  w.addObserver(1, [&](const core::World& ww) {
    const core::Wall& b = ww.wall(setup.blade);
    const double s = b.a.x() - setup.tip0.x();
    energy += -b.force.x() * (s - last_s);
    last_s = s;
    if (s >= static_cast<double>(next_row) * out_every) {
      record(ww, s);
      next_row = static_cast<std::int64_t>(std::floor(s / out_every)) + 1;
    }
    if (next_snapshot < schedule.size() && s >= schedule[next_snapshot]) {
      snapshots.write(ww, s);
      ++next_snapshot;
    }
  });
  loop.extra_state = [&] {
    std::string text = "step,time_s,displacement_m,fx,fy,moment_tip,moment_joint,energy,kinetic,contacts\n";
    for (const auto& r : rows) text += rowText(r) + "\n";
    tables::writeTextAtomically(ctx.path("series.partial.csv"), text);
    return std::map<std::string, std::string>{{"cut.energy", tables::fmtNumber(energy)},
                                              {"cut.next_row", std::to_string(next_row)},
                                              {"cut.snapshots", joinNumbers(snapshots.keys)}};
  };

  // The blade's travel takes a known number of steps (midpoint velocities integrate the
  // piecewise-linear kinematics exactly, up to one step at the kink).
  const double duration = cuttingDuration(p);
  const auto total_steps = static_cast<std::int64_t>(std::ceil(duration / w.timeStep()));
  const std::int64_t phase_start = setup.start_step;
  loop.run(
      w, phase_start, total_steps, resumed, [](const core::World&) { return false; }, {{"stage", "cutting"}},
      [&](const core::World& ww) {
        const double s = ww.wall(setup.blade).a.x() - setup.tip0.x();
        return Progress{fmt::format("cut {:.1f}/{:.0f} mm", 1e3 * s, 1e3 * getReal(p, "cutting.travel")),
                        std::min(0.99, static_cast<double>(ww.stepCount() - phase_start) / total_steps)};
      });
  w.clearObservers();

  // The end state: a last row and snapshot.
  const double s_end = w.wall(setup.blade).a.x() - setup.tip0.x();
  if (rows.back().step != w.stepCount()) record(w, s_end);
  snapshots.write(w, s_end);

  const CuttingReductions red = reduceSeries(rows, seriesReadingFrom(p));
  writeSeriesCsv(ctx.path("series.csv"), rows, red);
  writeSeriesH5(ctx.path("series.h5"), rows, red, ctx.stamp);

  // The ground at the end: affected zone, heap, coordination.
  const auto& q = w.particles();
  const double threshold = getReal(p, "cutting.affected_speed_ratio") * v;
  int affected = 0;
  double affected_speed = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double speed = std::hypot(q.vx[i], q.vy[i]);
    if (speed > threshold) {
      ++affected;
      affected_speed += speed;
    }
  }
  if (affected) affected_speed /= affected;
  const double length = getReal(p, "specimen.length");
  const double blade_x = std::max(w.wall(setup.blade).a.x(), w.wall(setup.blade).b.x());
  const auto profile = surfaceProfile(q, 0.0, length, 2 * setup.d_mean);
  {
    tables::CsvWriter csv(ctx.path("heap.csv"), {"x_m", "surface_m", "rise_m"});
    for (const auto& pt : profile) csv.row({tables::fmtNumber(pt.x), tables::fmtNumber(pt.y), tables::fmtNumber(pt.y - setup.surface)});
    csv.commit();
  }
  // Heap ahead of the blade: its highest point above the initial surface, and the slope of
  // its front from the crest to where it meets the undisturbed surface (within a diameter).
  double heap = 0, crest_x = blade_x;
  for (const auto& pt : profile)
    if (pt.x > blade_x && pt.y - setup.surface > heap) {
      heap = pt.y - setup.surface;
      crest_x = pt.x;
    }
  std::vector<double> front_x, front_y;
  for (const auto& pt : profile) {
    if (pt.x < crest_x) continue;
    if (pt.y - setup.surface < setup.d_mean) break;
    front_x.push_back(pt.x);
    front_y.push_back(pt.y);
  }
  const tables::LinearFit front = tables::linearFit(front_x, front_y);
  const double front_slope = front_x.size() >= 3 ? std::atan(-front.slope) * 180.0 / std::numbers::pi : NAN;

  core::writeCheckpoint(w, ctx.path("final.h5"), {{"stage", "cutting-final"}});
  std::map<std::string, std::string> columns{{"n_particles", std::to_string(q.size())},
                                             {"coordination_number", tables::fmtNumber(coordinationNumber(w))},
                                             {"affected_particles", std::to_string(affected)},
                                             {"affected_mean_velocity_m_per_s", tables::fmtNumber(affected_speed)},
                                             {"heap_height_m", tables::fmtNumber(heap)},
                                             {"heap_front_slope_deg", tables::fmtNumber(front_slope)},
                                             {"final_displacement_m", tables::fmtNumber(s_end)}};
  columns.merge(reductionColumns(red));
  tables::writeResult(ctx.path("result.json"), columns, loop.particleSteps(), loop.wallSeconds());
  fs::remove(ctx.path("checkpoint.h5"));
  fs::remove(ctx.path("series.partial.csv"));
}

std::vector<std::string> reduceRecordedSeriesAgain(const ParamSet& p, const std::string& run_dir) {
  const std::string series = run_dir + "/series.csv", result = run_dir + "/result.json";
  const tables::CsvTable t = tables::readCsv(series);
  const std::vector<SeriesRow> rows = readPartialSeries(series);
  const CuttingReductions red = reduceSeries(rows, seriesReadingFrom(p));
  const auto smooth = std::find(t.header.begin(), t.header.end(), "fx_smooth_N_per_m") - t.header.begin();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (static_cast<std::size_t>(smooth) >= t.header.size() || t.rows[i].at(smooth) != tables::fmtNumber(red.fx_smooth[i]))
      throw std::runtime_error(fmt::format("{}:{}: the smoothed force is not what this reading of the series gives; "
                                           "rerun the cut rather than reduce it again", series, i + 2));
  tables::JobResult res = tables::readResult(result);
  std::vector<std::string> changed;
  for (const auto& [key, value] : reductionColumns(red)) {
    auto it = res.columns.find(key);
    if (it != res.columns.end() && it->second == value) continue;
    res.columns[key] = value;
    changed.push_back(key);
  }
  if (!changed.empty()) tables::writeResult(result, res.columns, res.particle_steps, res.wall_seconds);
  return changed;
}

}  // namespace regolith::studies
