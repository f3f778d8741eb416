#include "studies/peer.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/checkpoint.hpp"
#include "core/lammps_data.hpp"
#include "studies/consolidation.hpp"
#include "studies/cutting.hpp"
#include "studies/manifest.hpp"
#include "studies/measure.hpp"
#include "studies/scenario.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"

namespace regolith::studies {

namespace fs = std::filesystem;

CuttingRunRecord loadCuttingRun(const fs::path& run_dir) {
  const fs::path record = run_dir / "run.json";
  std::ifstream in(record);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open (not a run folder of a study)", record.string()));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON: {}", record.string(), e.what()));
  }
  if (j.value("scenario", "") != kCuttingScenario)
    throw std::runtime_error(fmt::format("{}: scenario '{}', not a cutting run", record.string(), j.value("scenario", "")));
  if (!j.contains("parameters") || !j.contains("consolidated"))
    throw std::runtime_error(fmt::format("{}: no parameters or consolidated ground recorded", record.string()));
  CuttingRunRecord r;
  r.dir = run_dir;
  r.run_id = j.value("run_id", run_dir.filename().string());
  r.params = withParametersAddedSince(fromJson(j["parameters"]));
  // The study's cache sits beside the study folder (Study::cache).
  r.consolidated_h5 = fs::absolute(run_dir).lexically_normal().parent_path().parent_path() / "cache" /
                      ("consolidated-" + j["consolidated"].get<std::string>()) / "consolidated.h5";
  return r;
}

double tsujiInputForDampingRatio(double xi) {
  const auto alpha = [](double e) {
    return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
           18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
  };
  const double target = 2 * xi;
  if (!(xi > 0) || target > alpha(0.0))
    throw std::invalid_argument(fmt::format("damping ratio {}: LAMMPS's tsuji damping reaches 2 xi only for 0 < xi <= {}",
                                            xi, alpha(0.0) / 2));
  double lo = 0, hi = 1;  // alpha falls from 1.2728 at e = 0 to ~0 at e = 1
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (alpha(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::string lammpsCutVariables(const ParamSet& p, const core::World& w, std::size_t blade_wall, double duration) {
  const auto refuse = [](const std::string& why) {
    throw std::runtime_error("LAMMPS's granular model cannot express this run: " + why);
  };
  if (getBool(p, "environment.vdw")) refuse("van der Waals attraction (lunar environment)");
  if (getReal(p, "cutting.attack_angle") != 0.0) refuse("a blade at an angle (the export draws a vertical blade)");
  if (getReal(p, "material.rolling_damping") != 0.0) refuse("a rolling dashpot");
  if (getString(p, "material.stiffness_is") != "contact") refuse("stiffness not given as the contact's");
  if (getString(p, "material.common_radius") != "harmonic") refuse("a common radius other than the harmonic one");
  if (getBool(p, "walls.blade_rolling") || getBool(p, "walls.blade_vdw")) refuse("blade rolling or vdW");
  const core::Wall& blade = w.wall(blade_wall);
  const double kn = getReal(p, "material.kn"), ks = getReal(p, "material.ks");
  const double xi_n = getReal(p, "material.damping_ratio"), xi_s = getReal(p, "material.shear_damping_ratio");
  const double beta = getReal(p, "material.rolling_beta"), kappa = getReal(p, "material.rolling_kappa");
  const double v = getReal(p, "cutting.speed"), out_every = getReal(p, "cutting.output_interval");
  const double dt = w.timeStep();
  std::string s = "# regolith's cutting run, as LAMMPS variables (regolith peer export); SI units\n";
  const auto var = [&](const std::string& name, double value, const std::string& why) {
    s += fmt::format("variable {} equal {:.17g}  # {}\n", name, value, why);
  };
  var("length", getReal(p, "specimen.length"), "bin length, m (floor y = 0, sides x = 0 and x = length)");
  var("tip_y", blade.a.y(), "blade tip height = top of the left wall, m (blade at x = 0 at the start)");
  var("top_y", blade.b.y(), "blade top end, m");
  var("height", getReal(p, "specimen.height"), "ground height the specimen was made for, m");
  var("n_disks", static_cast<double>(w.particles().size()), "disks in the ground");
  var("d_min", getReal(p, "specimen.d_min"), "smallest diameter of the specimen's uniform distribution, m");
  var("d_max", getReal(p, "specimen.d_max"), "largest diameter, m");
  var("speed", v, "blade speed, m/s");
  var("accel_time", getReal(p, "cutting.acceleration_time"), "uniform acceleration to the speed, s");
  var("duration", duration, "simulated time of the cut, s");
  var("dt", dt, "time step, s");
  var("steps", std::ceil(duration / dt), "steps of the cut");
  var("out_steps", std::max(1.0, std::round(out_every / v / dt)), "steps between series rows (one output interval at full speed)");
  var("gravity", gravityAcceleration(p), "m/s^2, -y");
  var("density", getReal(p, "material.density"), "kg/m^3 (discs, unit thickness)");
  var("kn", kn, "normal stiffness, N/m");
  var("tsuji_e", tsujiInputForDampingRatio(xi_n), "tsuji input giving eta_n = 2 xi_n sqrt(m_eff kn)");
  var("xgammat", xi_s / xi_n * std::sqrt(ks / kn), "eta_t / eta_n = (xi_s / xi_n) sqrt(ks / kn)");
  var("ks", ks, "tangential stiffness, N/m");
  var("mu", getReal(p, "material.friction"), "disk-disk friction");
  var("mu_floor", getReal(p, "walls.floor_friction"), "floor friction");
  var("mu_side", getReal(p, "walls.side_friction"), "side wall friction");
  var("mu_blade", getReal(p, "walls.blade_friction"), "blade friction");
  // Rolling (docs/model.md §2; tests/bench/lammps/README.md): LAMMPS's sds moment is
  // kr R_eff^2 theta with R_eff = rbar / 2; ours kappa kn (beta rbar)^2 / 12 theta.
  s += beta > 0 ? fmt::format("variable rolling string \"rolling sds {:.17g} 0 {:.17g}\"  # kr = kappa kn beta^2 / 3 (N/m), "
                              "mur = beta / 3: M = kr R_eff^2 theta, M_max = mur F_n R_eff\n",
                              kappa * kn * beta * beta / 3.0, beta / 3.0)
                : "variable rolling string \"\"  # no rolling resistance (beta = 0)\n";
  const double r_min = w.particles().minRadius();
  var("skin", 0.1 * r_min, "neighbour skin, m (as ours: 0.1 r_min)");
  var("blade_thickness", 0.05 * r_min, "the blade as a thin block whose right face is our segment, m");
  const double ta = getReal(p, "cutting.acceleration_time");
  // Our blade moves with the step's midpoint speed: x(t) of the piecewise-linear speed, exactly.
  if (ta > 0) {
    s += fmt::format("variable blade_x equal \"(time < {0:.17g}) * {1:.17g} * time * time / (2 * {0:.17g}) + "
                     "(time >= {0:.17g}) * {1:.17g} * (time - 0.5 * {0:.17g})\"\n", ta, v);
    s += fmt::format("variable blade_v equal \"{1:.17g} * ((time < {0:.17g}) * time / {0:.17g} + (time >= {0:.17g}))\"\n", ta, v);
  } else {
    s += fmt::format("variable blade_x equal \"{:.17g} * time\"\nvariable blade_v equal {:.17g}\n", v, v);
  }
  s += fmt::format("variable clamp string \"{}\"  # the normal force clamped at >= 0 (terrestrial)\n",
                   getBool(p, "material.damping_clamp") ? "limit_damping" : "");
  return s;
}

namespace {

core::World cutStartWorld(const ParamSet& p, const std::string& ground_h5, CuttingSetup& setup) {
  return cuttingWorld(p, ground_h5, 1, setup);
}

// The disks as a LAMMPS data file in the box in.cutting reads (the bin with a margin of a
// diameter, three ground heights tall).
void writeDisksForLammps(const fs::path& path, const ParamSet& p, const core::Particles& q, const std::string& title) {
  const double length = getReal(p, "specimen.length"), height = getReal(p, "specimen.height");
  const double margin = 2 * q.maxRadius();
  core::writeLammpsData(path.string(), q, getReal(p, "material.density"),
                        {.xlo = -margin, .xhi = length + margin, .ylo = -margin,
                         .yhi = 3.0 * height, .zlo = -margin, .zhi = margin},
                        title);
}

}  // namespace

void groundFromLammps(const ParamSet& p, const std::string& data_file, const std::string& checkpoint_out) {
  const core::LammpsData d = core::readLammpsData(data_file);
  const core::Material m = materialFrom(p);
  core::World w(m, environmentFrom(p));
  auto& q = w.particles();
  q.reserve(d.disks.size());
  const double length = getReal(p, "specimen.length"), height = getReal(p, "specimen.height");
  for (const core::LammpsDisk& k : d.disks) {
    if (std::abs(k.density - m.density) > 1e-9 * m.density)
      throw std::runtime_error(fmt::format("{}: atom {} has density {}, the run's is {}", data_file, k.id, k.density, m.density));
    if (!(k.x >= 0 && k.x <= length && k.y >= 0 && k.y <= 3 * height))
      throw std::runtime_error(fmt::format("{}: atom {} at ({}, {}) lies outside the {} m bin", data_file, k.id, k.x, k.y, length));
    const std::size_t i = q.add(k.id, k.x, k.y, k.diameter / 2, m.density, m.thickness);
    q.vx[i] = k.vx;
    q.vy[i] = k.vy;
    q.w[i] = k.wz;
  }
  w.setGravity({0.0, -gravityAcceleration(p)});
  w.setTimeStep(timeStepFrom(p, q.minMass(), w.diskContactLaw().kn));
  w.setSkin(0.1 * q.minRadius());
  const double margin = 2 * q.maxRadius();
  addBin(w, length, 3.0 * height, getReal(p, "walls.floor_friction"), getReal(p, "walls.side_friction"));
  w.setDomain({-margin, -margin}, {length + margin, 3.0 * height});
  w.prepare();
  core::writeCheckpoint(w, checkpoint_out, {{"stage", "consolidated"}, {"source", data_file}});
}

namespace {

ParamSet withOverrides(ParamSet p, const ParamSet& overrides) {
  for (const auto& [k, v] : overrides) p[k] = v;
  return p;
}

}  // namespace

void exportCutForLammps(const CuttingRunRecord& run, const std::string& ground, const ParamSet& overrides,
                        const fs::path& out) {
  fs::create_directories(out);
  const ParamSet p = withOverrides(run.params, overrides);
  std::string ground_h5 = run.consolidated_h5.string();
  if (!ground.empty()) {
    ground_h5 = (out / "ground.h5").string();
    groundFromLammps(p, ground, ground_h5);
  } else if (!fs::exists(ground_h5)) {
    throw std::runtime_error(fmt::format("{}: the run's consolidated ground is not there (run the study first)", ground_h5));
  }
  CuttingSetup setup;
  const core::World w = cutStartWorld(p, ground_h5, setup);
  const auto& q = w.particles();
  const double length = getReal(p, "specimen.length");
  writeDisksForLammps(out / "ground.data", p, q,
                      fmt::format("run {} of {} at the start of the cut", run.run_id, run.dir.parent_path().filename().string()));
  const std::string vars = lammpsCutVariables(p, w, setup.blade, cuttingDuration(p));
  tables::writeTextAtomically((out / "cut.vars").string(), vars);
  // The ground as the consolidation measures it, so that packings made two ways are compared.
  const double void_ratio = stripVoidRatios(q, length, 0.0, setup.surface, 1)[0];
  const nlohmann::json g = {{"source", ground.empty() ? ground_h5 : ground}, {"n_particles", q.size()},
                            {"surface_m", setup.surface}, {"void_ratio", void_ratio},
                            {"blade_tip_y_m", setup.tip0.y()}};
  tables::writeTextAtomically((out / "ground.json").string(), g.dump(2) + "\n");
  spdlog::info("{}: {} disks (surface {:.4f} m, void ratio {:.4f}) and the cut's set-up (cut.vars) for LAMMPS",
               out.string(), q.size(), setup.surface, void_ratio);
}

void runPeerCut(const CuttingRunRecord& run, const std::string& ground, const ParamSet& overrides,
                const fs::path& out, int threads) {
  if (fs::exists(out / "result.json"))
    throw std::runtime_error(fmt::format("{}: holds a finished cut; choose another folder", out.string()));
  fs::create_directories(out);
  const ParamSet p = withOverrides(run.params, overrides);
  std::string ground_h5 = run.consolidated_h5.string();
  if (!ground.empty()) {
    ground_h5 = (out / "ground.h5").string();
    groundFromLammps(p, ground, ground_h5);
  }
  JobContext ctx;
  ctx.dir = out.string();
  ctx.threads = threads;
  ctx.checkpoint_interval_s = getReal(p, "output.checkpoint_interval");
  ctx.stamp = {{"program", "regolith"}, {"run_id", run.run_id}, {"peer_ground", ground.empty() ? "consolidated" : ground}};
  nlohmann::json rec = {{"source_run", fs::absolute(run.dir).string()},
                        {"ground", ground.empty() ? ground_h5 : ground},
                        {"overrides", toJson(overrides)}};
  tables::writeTextAtomically((out / "peer.json").string(), rec.dump(2) + "\n");
  runCutting(p, ground_h5, ctx);
  // The end state in LAMMPS's form too, beside in.cutting's, so the two codes' disks can be
  // set side by side (tests/peer/lockstep.py).
  writeDisksForLammps(out / "final.data", p, core::readCheckpointParticles(ctx.path("final.h5")),
                      fmt::format("regolith's cut of run {} at its end", run.run_id));
}

void importLammpsSeries(const CuttingRunRecord& run, const std::string& lammps_csv, const fs::path& out) {
  const tables::CsvTable t = tables::readCsv(lammps_csv);
  if (t.header != seriesColumns())
    throw std::runtime_error(fmt::format("{}:1: expected the columns {}", lammps_csv, fmt::join(seriesColumns(), ",")));
  std::vector<SeriesRow> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& f = t.rows[i];
    try {
      rows.push_back({std::stoll(f.at(0)), std::stod(f.at(1)), std::stod(f.at(2)), std::stod(f.at(3)), std::stod(f.at(4)),
                      std::stod(f.at(5)), std::stod(f.at(6)), std::stod(f.at(7)), std::stod(f.at(8)),
                      static_cast<int>(std::stod(f.at(9)))});
    } catch (const std::exception&) {
      throw std::runtime_error(fmt::format("{}:{}: expected {} numbers", lammps_csv, i + 2, seriesColumns().size()));
    }
  }
  if (rows.size() < 2) throw std::runtime_error(fmt::format("{}: fewer than two rows: the LAMMPS cut did not run", lammps_csv));
  fs::create_directories(out);
  const CuttingReductions red = reduceSeries(rows, seriesReadingFrom(run.params));
  writeSeriesCsv((out / "series.csv").string(), rows, red);
  auto columns = reductionColumns(red);
  columns["final_displacement_m"] = tables::fmtNumber(rows.back().displacement);
  tables::writeResult((out / "result.json").string(), columns, 0, 0);
}

std::vector<std::string> reducePeerCutAgain(const CuttingRunRecord& run, const fs::path& cut_dir) {
  ParamSet p = run.params;
  const fs::path record = cut_dir / "peer.json";
  if (fs::exists(record)) {
    std::ifstream in(record);
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("overrides")) p = withOverrides(p, fromJson(j["overrides"]));
  }
  return reduceRecordedSeriesAgain(p, cut_dir.string());
}

}  // namespace regolith::studies
