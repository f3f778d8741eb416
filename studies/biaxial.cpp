#include "studies/biaxial.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "core/checkpoint.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kBottom = 0, kTop = 1, kLeft = 2, kRight = 3;

struct Row {
  std::int64_t step = 0;
  double axial_strain = 0, sigma1 = 0, sigma3 = 0, deviator = 0, volumetric_strain = 0;  // kPa
};

std::string rowText(const Row& r) {
  return fmt::format("{},{},{},{},{},{}", r.step, tables::fmtNumber(r.axial_strain), tables::fmtNumber(r.sigma1), tables::fmtNumber(r.sigma3),
                     tables::fmtNumber(r.deviator), tables::fmtNumber(r.volumetric_strain));
}

// The rows recorded before a checkpoint, read back exactly (shortest round-trip numbers).
std::vector<Row> readRows(const std::string& path) {
  std::vector<Row> rows;
  for (const auto& f : tables::readCsv(path).rows)
    rows.push_back({std::stoll(f.at(0)), std::stod(f.at(1)), std::stod(f.at(2)), std::stod(f.at(3)),
                    std::stod(f.at(4)), std::stod(f.at(5))});
  return rows;
}
}  // namespace

double servoSpeed(double sigma, double target, double area, double kn, int contacts, double dt, double gain,
                  double cap) {
  const double g = gain * area / (kn * std::max(1, contacts) * dt);
  return std::clamp(g * (sigma - target), -cap, cap);
}

MohrCoulomb fitMohrCoulomb(const std::vector<double>& s1, const std::vector<double>& s3) {
  MohrCoulomb mc;
  std::vector<double> s, t;
  for (std::size_t i = 0; i < s1.size() && i < s3.size(); ++i) {
    s.push_back(0.5 * (s1[i] + s3[i]));
    t.push_back(0.5 * (s1[i] - s3[i]));
  }
  double st = 0, ss = 0;
  for (std::size_t i = 0; i < s.size(); ++i) st += s[i] * t[i], ss += s[i] * s[i];
  if (ss > 0 && std::abs(st / ss) < 1) mc.cohesionless_angle_deg = std::asin(st / ss) * 180.0 / std::numbers::pi;
  const tables::LinearFit f = tables::linearFit(s, t);
  mc.n = f.n;
  if (f.n < 2 || std::abs(f.slope) >= 1) return mc;
  const double phi = std::asin(f.slope);
  mc.friction_angle_deg = phi * 180.0 / std::numbers::pi;
  mc.cohesion_kPa = f.intercept / std::cos(phi);
  mc.r2 = f.r2;
  return mc;
}

const std::vector<std::string>& biaxialColumns() {
  static const std::vector<std::string> c = {"n_particles",        "confining_kPa",        "peak_deviator_kPa",
                                             "peak_axial_strain",  "residual_deviator_kPa", "peak_volumetric_strain",
                                             "final_volumetric_strain", "max_sigma3_error",  "inertial_number",
                                             "isotropic_settled", "void_ratio"};
  return c;
}

void runBiaxial(const ParamSet& p, const std::string& specimen_h5, const JobContext& ctx) {
  const core::Material m = materialFrom(p);
  core::World w(m, environmentFrom(p));
  const core::Particles stored = core::readCheckpointParticles(specimen_h5);
  auto& q = w.particles();
  double d_mean = 0, top = 0;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    q.add(stored.id[i], stored.x[i], stored.y[i], stored.r[i], m.density, m.thickness);
    d_mean += 2 * stored.r[i] / static_cast<double>(stored.size());
    top = std::max(top, stored.y[i] + stored.r[i]);
  }
  // No gravity: the confinement, not the weight, sets the stress.
  w.setGravity({0, 0});
  w.setThreads(ctx.threads);
  const double dt = timeStepFrom(p, q.minMass(), w.diskContactLaw().kn);
  w.setTimeStep(dt);
  w.setSkin(0.1 * q.minRadius());
  const double w0 = getReal(p, "specimen.length"), h0 = top;
  const double mu_p = getReal(p, "biaxial.platen_friction");
  w.addWall({.name = "bottom", .a = {-w0, 0}, .b = {2 * w0, 0}, .surface = {.friction = mu_p}});
  w.addWall({.name = "top", .a = {2 * w0, h0}, .b = {-w0, h0}, .surface = {.friction = mu_p}});
  w.addWall({.name = "left", .a = {0, -0.2 * h0}, .b = {0, 1.2 * h0}, .surface = {}});
  w.addWall({.name = "right", .a = {w0, -0.2 * h0}, .b = {w0, 1.2 * h0}, .surface = {}});
  w.setDomain({-w0, -0.5 * h0}, {2 * w0, 1.5 * h0});

  const double target = 1e3 * getReal(p, "biaxial.confining_kPa");
  const double rate = getReal(p, "biaxial.strain_rate"), gain = getReal(p, "biaxial.servo_gain");
  const double cap = getReal(p, "biaxial.servo_speed_cap"), t = m.thickness, kn = w.diskContactLaw().kn;
  // Current sample size and wall stresses (compression positive), from the last forces.
  const auto height = [](const core::World& ww) { return ww.wall(kTop).a.y() - ww.wall(kBottom).a.y(); };
  const auto width = [](const core::World& ww) { return ww.wall(kRight).a.x() - ww.wall(kLeft).a.x(); };
  const auto sigmaLeft = [&](const core::World& ww) { return -ww.wall(kLeft).force.x() / (height(ww) * t); };
  const auto sigmaRight = [&](const core::World& ww) { return ww.wall(kRight).force.x() / (height(ww) * t); };
  const auto sigmaTop = [&](const core::World& ww) { return ww.wall(kTop).force.y() / (width(ww) * t); };

  bool shearing = false;
  double shear_h0 = h0, shear_w0 = w0;
  // Proportional-integral servo: the proportional part alone lags a dilating sample by a
  // steady error (the wall must keep moving); the integral part, with time constant T_i,
  // takes that speed over. Its state travels in the checkpoint.
  const double ti = getReal(p, "biaxial.servo_integral_time");
  double integral[4] = {0, 0, 0, 0};
  const auto servo = [&](const core::World& ww, std::size_t wall, double sigma, double area) {
    const double v = servoSpeed(sigma, target, area, kn, ww.wall(wall).contacts, dt, gain, cap);
    integral[wall] = std::clamp(integral[wall] + v * dt / ti, -cap, cap);
    return std::clamp(v + integral[wall], -cap, cap);
  };
  w.setWallDriver(kLeft, [&](const core::World& ww, std::size_t, double) {
    return core::Vec2(-servo(ww, kLeft, sigmaLeft(ww), height(ww) * t), 0);
  });
  w.setWallDriver(kRight, [&](const core::World& ww, std::size_t, double) {
    return core::Vec2(servo(ww, kRight, sigmaRight(ww), height(ww) * t), 0);
  });
  w.setWallDriver(kTop, [&](const core::World& ww, std::size_t, double) {
    if (shearing) return core::Vec2(0, -rate * shear_h0);
    return core::Vec2(0, servo(ww, kTop, sigmaTop(ww), width(ww) * t));
  });

  SteppingLoop loop(ctx, 1000);
  std::vector<Row> rows;
  std::int64_t shear_start = -1, next_row = 0;
  bool resumed = false, iso_settled = true;
  if (fs::exists(ctx.path("checkpoint.h5"))) {
    const auto a = core::readCheckpointAttributes(ctx.path("checkpoint.h5"));
    core::readCheckpoint(w, ctx.path("checkpoint.h5"));
    loop.resume(a);
    shear_start = std::stoll(a.at("biaxial.shear_start"));
    for (std::size_t k : {kTop, kLeft, kRight}) integral[k] = std::stod(a.at(fmt::format("biaxial.integral{}", k)));
    if (shear_start >= 0) {
      shearing = true;
      shear_h0 = std::stod(a.at("biaxial.h0"));
      shear_w0 = std::stod(a.at("biaxial.w0"));
      next_row = std::stoll(a.at("biaxial.next_row"));
      iso_settled = a.at("biaxial.iso_settled") == "true";
      rows = readRows(ctx.path("series.partial.csv"));
    }
    resumed = true;
  } else {
    w.prepare();
  }
  loop.extra_state = [&] {
    std::string text = "step,axial_strain,sigma1_kPa,sigma3_kPa,deviator_kPa,volumetric_strain\n";
    for (const auto& r : rows) text += rowText(r) + "\n";
    tables::writeTextAtomically(ctx.path("series.partial.csv"), text);
    std::map<std::string, std::string> a;
    for (std::size_t k : {kTop, kLeft, kRight}) a[fmt::format("biaxial.integral{}", k)] = tables::fmtNumber(integral[k]);
    a.merge(std::map<std::string, std::string>{{"biaxial.shear_start", std::to_string(shear_start)},
                                              {"biaxial.h0", tables::fmtNumber(shear_h0)},
                                              {"biaxial.w0", tables::fmtNumber(shear_w0)},
                                              {"biaxial.next_row", std::to_string(next_row)},
                                              {"biaxial.iso_settled", iso_settled ? "true" : "false"}});
    return a;
  };

  // 1. Isotropic confinement: every wall within 1 % of sigma_3 and the disks at rest.
  if (!shearing) {
    double weight_scale = target * w0 * t * d_mean;  // a stress x area x length: energy scale
    const auto max_steps = static_cast<std::int64_t>(std::ceil(getReal(p, "biaxial.isotropic_max_time") / dt));
    iso_settled = loop.run(
        w, 0, max_steps, resumed,
        [&](const core::World& ww) {
          for (double s : {sigmaLeft(ww), sigmaRight(ww), sigmaTop(ww)})
            if (std::abs(s - target) > 0.01 * target) return false;
          return ww.energy().kinetic() < 1e-6 * weight_scale && ww.maxUnbalancedForceRatio() < 1e-2;
        },
        {{"stage", "biaxial"}},
        [&](const core::World& ww) {
          return Progress{"isotropic", 0.1 * std::min(1.0, static_cast<double>(ww.stepCount()) / max_steps)};
        });
    shearing = true;
    shear_start = w.stepCount();
    shear_h0 = height(w);
    shear_w0 = width(w);
    resumed = false;
  }

  // 2. Axial compression at a constant rate; a row every output interval of strain.
  const double every = getReal(p, "biaxial.output_interval"), max_strain = getReal(p, "biaxial.max_strain");
  const auto record = [&](const core::World& ww) {
    const double s3 = 0.5 * (sigmaLeft(ww) + sigmaRight(ww)), s1 = sigmaTop(ww);
    rows.push_back({ww.stepCount(), (shear_h0 - height(ww)) / shear_h0, s1 / 1e3, s3 / 1e3, (s1 - s3) / 1e3,
                    1.0 - height(ww) * width(ww) / (shear_h0 * shear_w0)});
  };
  w.addObserver(1, [&](const core::World& ww) {
    const double strain = (shear_h0 - height(ww)) / shear_h0;
    if (strain >= static_cast<double>(next_row) * every) {
      record(ww);
      next_row = static_cast<std::int64_t>(std::floor(strain / every)) + 1;
    }
  });
  if (rows.empty()) {
    record(w);
    next_row = 1;
  }
  const auto shear_steps = static_cast<std::int64_t>(std::ceil(max_strain / (rate * dt)));
  loop.run(
      w, shear_start, shear_steps, resumed, [](const core::World&) { return false; }, {{"stage", "biaxial"}},
      [&](const core::World& ww) {
        const double strain = (shear_h0 - height(ww)) / shear_h0;
        return Progress{fmt::format("shear {:.1f}/{:.0f} %", 100 * strain, 100 * max_strain),
                        0.1 + 0.9 * std::min(0.99, strain / max_strain)};
      });
  w.clearObservers();
  if (rows.back().step != w.stepCount()) record(w);

  // Reductions: the peak of the smoothed deviator, the residual over the last 2 % of strain,
  // and how far the servo let sigma_3 stray during shearing.
  std::vector<double> ea, qd, ev;
  double max_error = 0;
  for (const auto& r : rows) {
    ea.push_back(r.axial_strain);
    qd.push_back(r.deviator);
    ev.push_back(r.volumetric_strain);
    if (r.axial_strain > 0.002) max_error = std::max(max_error, std::abs(r.sigma3 * 1e3 - target) / target);
  }
  const auto qs = tables::movingAverage(ea, qd, getReal(p, "biaxial.smoothing"));
  const std::size_t ip = static_cast<std::size_t>(std::max_element(qs.begin(), qs.end()) - qs.begin());
  std::vector<double> tail;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (ea[i] >= ea.back() - 0.02) tail.push_back(qd[i]);
  const double residual = tables::meanSpread(tail).mean;
  const double inertial = rate * d_mean * std::sqrt(m.density / target);
  double solid = 0;  // the sample's void ratio when shearing began
  for (std::size_t i = 0; i < q.size(); ++i) solid += std::numbers::pi * q.r[i] * q.r[i];
  const double void_ratio = shear_h0 * shear_w0 / solid - 1.0;
  {
    tables::CsvWriter csv(ctx.path("series.csv"), {"step", "axial_strain", "sigma1_kPa", "sigma3_kPa", "deviator_kPa",
                                           "volumetric_strain", "deviator_smooth_kPa"});
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      csv.row({std::to_string(r.step), tables::fmtNumber(r.axial_strain), tables::fmtNumber(r.sigma1), tables::fmtNumber(r.sigma3),
               tables::fmtNumber(r.deviator), tables::fmtNumber(r.volumetric_strain), tables::fmtNumber(qs[i])});
    }
    csv.commit();
  }
  core::writeCheckpoint(w, ctx.path("final.h5"), {{"stage", "biaxial-final"}});
  tables::writeResult(ctx.path("result.json"),
              {{"n_particles", std::to_string(q.size())},
               {"confining_kPa", tables::fmtNumber(target / 1e3)},
               {"peak_deviator_kPa", tables::fmtNumber(qs[ip])},
               {"peak_axial_strain", tables::fmtNumber(ea[ip])},
               {"residual_deviator_kPa", tables::fmtNumber(residual)},
               {"peak_volumetric_strain", tables::fmtNumber(ev[ip])},
               {"final_volumetric_strain", tables::fmtNumber(ev.back())},
               {"max_sigma3_error", tables::fmtNumber(max_error)},
               {"inertial_number", tables::fmtNumber(inertial)},
               {"isotropic_settled", iso_settled ? "true" : "false"},
               {"void_ratio", tables::fmtNumber(void_ratio)}},
              loop.particleSteps(), loop.wallSeconds());
  fs::remove(ctx.path("checkpoint.h5"));
  fs::remove(ctx.path("series.partial.csv"));
}

}  // namespace regolith::studies
