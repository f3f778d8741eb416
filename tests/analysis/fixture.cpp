#include "tests/analysis/fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "studies/snapshots.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"

namespace fs = std::filesystem;

namespace regolith::fixture {

std::string freshDir(const std::string& tag) {
  const char* tmp = std::getenv("TMPDIR");
  const fs::path base = tmp != nullptr ? tmp : "/tmp";
  static std::random_device rd;
  for (;;) {
    const fs::path p = base / fmt::format("regolith-analysis-{}-{:08x}", tag, rd());
    if (fs::create_directories(p)) return p.string();
  }
}

void writeSnapshotPair(const std::string& dir, double gravity) {
  fs::create_directories(dir);
  const double length = 0.12, ground = 0.05, r = 0.00175, v = 0.05;
  const double blade_x = 0.03;
  studies::ParticleSnapshot s;
  s.time = 0.5;
  s.blade_displacement = 0.0165;
  s.blade_speed = v;
  s.blade[0] = blade_x;
  s.blade[1] = 0.03;
  s.blade[2] = blade_x;
  s.blade[3] = 0.08;
  s.bin[0] = length;
  s.bin[1] = ground;
  std::uint32_t id = 1;
  for (int j = 0;; ++j) {
    const double y = r + j * r * std::sqrt(3.0);
    if (y > ground - r) break;
    for (int i = 0;; ++i) {
      const double x = r + i * 2 * r + (j % 2) * r;
      if (x > length - r) break;
      if (x < blade_x + r && y > 0.03) continue;  // the blade's wake
      s.id.push_back(id++);
      s.x.push_back(x);
      s.y.push_back(y);
      s.radius.push_back(r * (0.9 + 0.1 * ((i + j) % 3)));
      // Speed 1.2 v at the blade falling to 0 within 6 cm: every band is used.
      const double near = std::max(0.0, 1.0 - (x - blade_x) / 0.06) * (y > 0.03 ? 1.0 : 0.3);
      s.vx.push_back(1.2 * v * near);
      s.vy.push_back(0.0);
      s.ux.push_back(0.02 * near * gravity / (1 + gravity));
      s.uy.push_back(0.0);
      s.rotation.push_back(0.0);
      s.coordination.push_back((i + j) % 5);
    }
  }
  studies::writeParticleSnapshot((fs::path(dir) / "particles_000.vtp").string(), s);

  studies::GridMap g;
  g.cell = 0.01;
  g.nx = 12;
  g.ny = 6;
  g.time = s.time;
  g.blade_displacement = s.blade_displacement;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const bool above = j == g.ny - 1;
      const double e = 0.15 + 0.12 * i / (g.nx - 1.0);
      g.solid_fraction.push_back(above ? 0.0 : 1.0 / (1.0 + e));
      g.void_ratio.push_back(above ? std::nan("") : e);
      g.speed.push_back(above ? std::nan("") : 0.01 * i);
    }
  studies::writeGridMap((fs::path(dir) / "maps_000.vti").string(), g);
}

void makeFaceStand(const std::string& study, const std::string& run_id, const std::string& edge_angle) {
  const std::string path = study + "/summary.csv";
  tables::CsvTable t = tables::readCsv(path);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.header.begin(), t.header.end(), name) - t.header.begin());
  };
  bool found = false;
  for (auto& r : t.rows)
    if (r.at(0) == run_id) {
      const bool edge = edge_angle != "nan";
      r.at(col("repose_angle_deg")) = edge_angle;
      r.at(col("repose_fit_r2")) = edge ? "0.45" : "0";
      r.at(col("fit_points")) = edge ? "3" : "0";
      r.at(col("runout_m")) = "1e-06";
      found = true;
    }
  if (!found) throw std::invalid_argument(run_id + ": no such run in " + path);
  rewriteCsv(path, t);
}

void rewriteCsv(const std::string& path, const tables::CsvTable& t) {
  tables::CsvWriter out(path, t.header);
  for (const auto& r : t.rows) out.row(r);
  out.commit();
}

}  // namespace regolith::fixture

namespace regolith::fixture {

std::string writeStudy(const std::string& out, bool two_seeds) {
  const fs::path study = fs::path(out) / "fixture";
  fs::create_directories(study);
  const std::vector<double> gravities{0.1667, 1.0, 5.0};
  const std::vector<std::string> envs{"terrestrial", "lunar"};
  std::vector<int> seeds{1};
  if (two_seeds) seeds.push_back(2);
  tables::writeTextAtomically((study / "manifest.toml").string(),
                      "schema = 1\n[study]\nname = \"fixture\"\nscenario = \"cutting\"\n"
                      "[sweep]\ngravity = [0.1667, 1.0, 5.0]\nenvironment = [\"terrestrial\", "
                      "\"lunar\"]\nseed = [1, 2]\n[cutting]\ndepth = 0.02\nenergy_at = 0.0165\n");
  const std::vector<std::string> header{"run_id",
                                        "scenario",
                                        "gravity",
                                        "environment",
                                        "seed",
                                        "n_particles",
                                        "peak_force_N_per_m",
                                        "peak_displacement_m",
                                        "peak_moment_Nm_per_m",
                                        "moment_arm_m",
                                        "energy_J_per_m",
                                        "coordination_number",
                                        "heap_height_m",
                                        "heap_front_slope_deg",
                                        "peak_found",
                                        "affected_particles",
                                        "affected_mean_velocity_m_per_s"};
  tables::CsvWriter summary((study / "summary.csv").string(), header);
  int k = 0;
  for (const auto& env : envs)
    for (std::size_t gi = 0; gi < gravities.size(); ++gi)
      for (int seed : seeds) {
        const double g = gravities[gi];
        const bool lunar = env == "lunar";
        const double jitter = 1.0 + 0.03 * (seed == 1 ? -1 : 1);
        const double peak = (lunar ? 40 + 110 * g : 115 * g) * jitter;
        const double moment = peak * 0.004, energy = peak * 0.01;
        const std::string id = fmt::format("f{:011d}", ++k);
        const std::string key = fmt::format("c{}{}", lunar ? "l" : "t", gi);
        summary.row({id, "cutting", tables::fmtNumber(g), env, std::to_string(seed), "450", tables::fmtNumber(peak),
                     "0.002", tables::fmtNumber(moment), "0.004", tables::fmtNumber(energy),
                     tables::fmtNumber(2.0 + 0.1 * gi + (lunar ? 0.2 : 0)), "0.018", "15", "true",
                     tables::fmtNumber((lunar ? 500 : 600) - 50 * g), tables::fmtNumber((0.012 + 0.001 * g) * jitter)});
        const fs::path run = study / id;
        fs::create_directories(run);
        tables::writeTextAtomically(
            (run / "run.json").string(),
            fmt::format(
                "{{\"run_id\": \"{}\", \"consolidated\": \"{}\", \"status\": \"done\", "
                "\"provenance\": {{\"git_commit\": \"{}\"}}, "
                "\"swept\": {{\"gravity\": \"{}\", \"environment\": \"{}\", \"seed\": \"{}\"}}, "
                "\"parameters\": {{\"cutting.depth\": 0.02, \"cutting.energy_at\": 0.0165, "
                "\"cutting.speed\": 0.05, \"material.density\": 2600.0}}}}\n",
                id, key, kFixtureBinary, tables::fmtNumber(g), env, seed));
        tables::CsvWriter series((run / "series.csv").string(),
                         {"step", "time_s", "displacement_m", "fx_N_per_m", "fx_smooth_N_per_m",
                          "moment_tip_Nm_per_m", "moment_tip_smooth_Nm_per_m", "moment_arm_smooth_m",
                          "energy_J_per_m"});
        double w = 0;
        for (int i = 0; i <= 200; ++i) {
          const double s = 1e-4 * i;
          const double f = peak * (1 - std::exp(-s / 0.002)) * (1 + 0.3 * std::sin(s / 0.003));
          w += f * 1e-4;
          series.row({std::to_string(i), tables::fmtNumber(0.1 + s / 0.05), tables::fmtNumber(s), tables::fmtNumber(f),
                      tables::fmtNumber(f), tables::fmtNumber(f * 0.004), tables::fmtNumber(f * 0.004),
                      tables::fmtNumber(0.004), tables::fmtNumber(w)});
        }
        series.commit();
        tables::CsvWriter heap((run / "heap.csv").string(), {"x_m", "surface_m", "rise_m"});
        for (int i = 0; i < 17; ++i) {
          const double x = 0.0035 + 0.007 * i;
          const double rise = 0.015 * std::exp(-std::pow((x - 0.045) / 0.015, 2)) / (1 + 0.2 * gi);
          heap.row({tables::fmtNumber(x), tables::fmtNumber(0.05 + rise), tables::fmtNumber(rise)});
        }
        heap.commit();
        writeSnapshotPair((run / "snapshots").string(), g);
        studies::writeCollection((run / "snapshots" / "particles.pvd").string(),
                        {{0.0165, "particles_000.vtp"}});
        studies::writeCollection((run / "snapshots" / "maps.pvd").string(), {{0.0165, "maps_000.vti"}});
        const fs::path cache = fs::path(out) / "cache" / ("consolidated-" + key);
        if (!fs::exists(cache / "profile.csv")) {
          fs::create_directories(cache);
          tables::CsvWriter p((cache / "profile.csv").string(),
                      {"depth_m", "sigma_v_kPa", "sigma_h_kPa", "k0", "void_ratio", "contacts"});
          const double k0 = lunar ? 0.4 : 0.5;
          for (int i = 0; i < 4; ++i) {
            const double z = 0.005 + 0.01 * i;
            p.row({tables::fmtNumber(z), tables::fmtNumber(21 * g * z), tables::fmtNumber(21 * g * z * k0), tables::fmtNumber(k0),
                   "0.21", "100"});
          }
          p.commit();
          tables::writeResult((cache / "result.json").string(),
                      {{"sigma_v_kPa_per_m", tables::fmtNumber(21 * g)},
                       {"sigma_h_kPa_per_m", tables::fmtNumber(21 * g * k0)},
                       {"k0", tables::fmtNumber(k0)},
                       {"void_ratio", "0.21"}},
                      1, 1);
        }
      }
  summary.commit();
  tables::CsvWriter vdw((study / "vdw_fraction.csv").string(),
                {"gravity", "seed", "force_fraction", "moment_fraction", "energy_fraction"});
  for (double g : gravities) {
    const double t = 115 * g, l = 40 + 110 * g, f = (l - t) / l;
    for (int seed : seeds)
      vdw.row({tables::fmtNumber(g), std::to_string(seed), tables::fmtNumber(f), tables::fmtNumber(f), tables::fmtNumber(f)});
    vdw.row({tables::fmtNumber(g), "mean", tables::fmtNumber(f), tables::fmtNumber(f), tables::fmtNumber(f)});
    vdw.row({tables::fmtNumber(g), "sd", two_seeds ? "0.02" : "0", two_seeds ? "0.02" : "0",
             two_seeds ? "0.02" : "0"});
  }
  vdw.commit();
  tables::CsvWriter fits((study / "fits.csv").string(),
                 {"environment", "quantity", "slope", "intercept", "r2", "n"});
  for (const auto& [env, a, b] :
       {std::tuple{"lunar", 110.0, 40.0}, std::tuple{"terrestrial", 115.0, 0.0}}) {
    fits.row({env, "peak_force_N_per_m", tables::fmtNumber(a), tables::fmtNumber(b), "0.999", "6"});
    fits.row(
        {env, "peak_moment_Nm_per_m", tables::fmtNumber(a * 0.004), tables::fmtNumber(b * 0.004), "0.999", "6"});
    fits.row({env, "energy_J_per_m", tables::fmtNumber(a * 0.01), tables::fmtNumber(b * 0.01), "0.999", "6"});
  }
  fits.commit();
  return study.string();
}

}  // namespace regolith::fixture

namespace regolith::fixture {
namespace {

// run.json with what loadStudy reads: the run id, the status and the resolved parameters.
void writeRunJson(const fs::path& run, const std::string& id, const std::string& parameters,
                  const std::string& binary = kFixtureBinary) {
  fs::create_directories(run);
  tables::writeTextAtomically((run / "run.json").string(),
                      fmt::format("{{\"run_id\": \"{}\", \"status\": \"done\", \"provenance\": "
                                  "{{\"git_commit\": \"{}\"}}, \"parameters\": {{{}}}}}\n",
                                  id, binary, parameters));
}

// A biaxial test's curves: q rises to its peak at 2 % axial strain and softens to 40 % of it;
// the sample compresses a little, then dilates, less under more confinement.
void writeBiaxialSeries(const fs::path& run, double sigma3, double peak) {
  const double dilation = 0.5 - sigma3 / 200;  // confinement holds dilation back
  tables::CsvWriter csv((run / "series.csv").string(),
                {"step", "axial_strain", "sigma1_kPa", "sigma3_kPa", "deviator_kPa",
                 "volumetric_strain", "deviator_smooth_kPa"});
  for (int i = 0; i <= 75; ++i) {
    const double ea = 0.002 * i, x = ea / 0.02;
    const double q =
        x < 1 ? peak * (1 - (1 - x) * (1 - x)) : peak * (0.4 + 0.6 * std::exp(-(ea - 0.02) / 0.02));
    const double ev = ea < 0.01 ? 0.3 * ea : 0.003 - dilation * (ea - 0.01);
    csv.row({std::to_string(1000 * i), tables::fmtNumber(ea), tables::fmtNumber(sigma3 + q), tables::fmtNumber(sigma3),
             tables::fmtNumber(q), tables::fmtNumber(ev), tables::fmtNumber(q)});
  }
  csv.commit();
}

}  // namespace

std::string writeBiaxialStudy(const std::string& out, bool stiffness_axis) {
  const fs::path study = fs::path(out) / "biaxial";
  fs::create_directories(study);
  const std::vector<std::string> stiffness =
      stiffness_axis ? std::vector<std::string>{"contact", "per_ball"} : std::vector<std::string>{};
  std::vector<std::string> header{"run_id",      "scenario", "gravity",
                                  "environment", "seed",     "biaxial.confining_kPa"};
  if (stiffness_axis) header.push_back("material.stiffness_is");
  header.insert(header.end(),
                {"n_particles", "confining_kPa", "peak_deviator_kPa", "peak_axial_strain",
                 "residual_deviator_kPa", "peak_volumetric_strain", "final_volumetric_strain",
                 "max_sigma3_error", "inertial_number"});
  tables::CsvWriter summary((study / "summary.csv").string(), header);
  std::vector<std::string> mc_header{"environment"};
  if (stiffness_axis) mc_header.push_back("material.stiffness_is");
  mc_header.insert(mc_header.end(), {"friction_angle_deg", "cohesion_kPa", "r2", "n"});
  tables::CsvWriter mc((study / "mohr_coulomb.csv").string(), mc_header);
  int k = 0;
  for (const std::string env : {"terrestrial", "lunar"})
    for (const std::string& stiff : stiffness_axis ? stiffness : std::vector<std::string>{""}) {
      // The peaks lie on t = s sin(phi) + c cos(phi): t = (sigma_3 sin(phi) + c cos(phi)) /
      // (1 - sin(phi)).
      const double phi = ((env == "lunar" ? 44.0 : 40.0) - (stiff == "per_ball" ? 4 : 0)) *
                         std::numbers::pi / 180,
                   c = env == "lunar" ? 1.0 : 0.0;
      std::vector<std::string> key{env};
      if (stiffness_axis) key.push_back(stiff);
      key.insert(key.end(), {tables::fmtNumber(phi * 180 / std::numbers::pi), tables::fmtNumber(c), "1", "4"});
      mc.row(key);
      for (double sigma3 : {10.0, 40.0})
        for (int seed : {1, 2}) {
          const double t = (sigma3 * std::sin(phi) + c * std::cos(phi)) / (1 - std::sin(phi));
          const double peak = 2 * t * (1 + 0.02 * (seed == 1 ? -1 : 1));
          const std::string id = fmt::format("b{:011d}", ++k);
          std::vector<std::string> row{
              id, "biaxial", "1", env, std::to_string(seed), tables::fmtNumber(sigma3)};
          if (stiffness_axis) row.push_back(stiff);
          row.insert(row.end(), {"600", tables::fmtNumber(sigma3), tables::fmtNumber(peak), "0.02",
                                 tables::fmtNumber(0.4 * peak), "0.003", "-0.06", "0.01", "5e-05"});
          summary.row(row);
          writeRunJson(study / id, id,
                       fmt::format("\"biaxial.confining_kPa\": {}, \"specimen.length\": 0.075",
                                   tables::fmtNumber(sigma3)));
          writeBiaxialSeries(study / id, sigma3, peak);
        }
    }
  summary.commit();
  mc.commit();
  return study.string();
}

std::string writeReposeStudy(const std::string& out, const std::vector<double>& values,
                             bool none_settled, const std::string& axis, const std::string& environment,
                             const std::vector<double>& gravities, const std::vector<std::string>& words) {
  const fs::path study = fs::path(out) / "repose";
  fs::create_directories(study);
  tables::CsvWriter summary(
      (study / "summary.csv").string(),
      {"run_id", "scenario", "gravity", "environment", "seed", axis, "n_particles",
       "repose_angle_deg", "repose_fit_r2", "settle_time_s", "fit_points", "runout_m", "settled"});
  // d_min is every record's (the runs' parameters are resolved): a run-out under it is a stood face.
  const std::string damping = std::string(", \"specimen.d_min\": 0.0015") +
                              (axis == "material.damping_ratio" ? "" : ", \"material.damping_ratio\": 0.4");
  int k = 0;
  for (double g : gravities)
    for (std::size_t vi = 0; vi < values.size(); ++vi)
      for (int seed : {1, 2}) {
        const double v = values[vi];
        const std::string cell = words.empty() ? tables::fmtNumber(v) : words.at(vi);
        const std::string json_value = words.empty() ? cell : "\"" + cell + "\"";
        const double angle = 24 + 15 * v + (seed == 1 ? -0.5 : 0.5) + (g < 1 ? 0.8 : 0);
        const bool settled = !none_settled && !(g == 1.0 && v == values.back() && seed == 2);
        const std::string id = fmt::format("r{:011d}", ++k);
        summary.row({id, "repose", tables::fmtNumber(g), environment, std::to_string(seed), cell,
                     "6800", tables::fmtNumber(angle), "0.98", settled ? "1.5" : "3", "30", "0.24",
                     settled ? "true" : "false"});
        // Seed 2's runs were made by a second binary.
        writeRunJson(study / id, id, fmt::format("\"{}\": {}{}", axis, json_value, damping),
                     seed == 1 ? kFixtureBinary : kFixtureSecondBinary);
      }
  summary.commit();
  return study.string();
}

}  // namespace regolith::fixture
