#include "analysis/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "analysis/calibration.hpp"
#include "analysis/figures.hpp"
#include "analysis/paper_claims.hpp"
#include "analysis/paper_reference.hpp"
#include "analysis/run_groups.hpp"
#include "analysis/scenario_views.hpp"
#include "analysis/study_data.hpp"
#include "tables/analytic_cut.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG = 9.8;  // m/s^2 per gravity factor, as in the paper

std::string num(double v, int sig = 4) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}g}", v, sig);
}

std::string escapeHtml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string mdCell(std::string s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

ReportBlock heading(const std::string& t, int level) {
  ReportBlock b;
  b.kind = ReportBlock::heading;
  b.level = level;
  b.text = t;
  return b;
}
ReportBlock para(const std::string& t) {
  ReportBlock b;
  b.kind = ReportBlock::paragraph;
  b.text = t;
  return b;
}
ReportBlock table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  ReportBlock b;
  b.kind = ReportBlock::table;
  b.header = std::move(header);
  b.rows = std::move(rows);
  return b;
}


namespace {

// Which binaries made the runs. Run ids leave out the code version, so runs of several
// binaries belong in one table only if those share the physics: the report says so.
std::string madeBy(const StudyData& s) {
  const auto binaries = runBinaries(s);
  std::vector<std::string> parts;
  for (const auto& [commit, n] : binaries)
    parts.push_back(fmt::format("{} ({} run{})", commit == "unknown" ? "not recorded" : "`" + commit.substr(0, 7) + "`", n,
                                n == 1 ? "" : "s"));
  std::string line = fmt::format("Made by regolith at commit {}.", fmt::join(parts, ", "));
  if (binaries.size() > 1)
    line += " Run ids leave out the code version: these runs belong together only if those binaries share the physics.";
  return line;
}

}  // namespace

// The runs table: the columns a reader judges a cutting study by.
ReportBlock runsTable(const StudyData& s) {
  struct C {
    const char* column;
    const char* title;
    double scale;
  };
  const std::vector<C> cols{{"peak_force_N_per_m", "peak F_x (N/m)", 1},
                            {"peak_displacement_m", "at s (mm)", 1e3},
                            {"peak_moment_Nm_per_m", "M at peak (N m/m)", 1},
                            {"moment_arm_m", "arm (mm)", 1e3},
                            {"peak_moment_joint_Nm_per_m", "M joint at peak (N m/m)", 1},
                            {"moment_arm_joint_m", "arm from joint (mm)", 1e3},
                            {"mean_force_N_per_m", "mean F_x (N/m)", 1},
                            {"force_sd_N_per_m", "sd F_x (N/m)", 1},
                            {"energy_J_per_m", "W (J/m)", 1},
                            {"coordination_number", "Z", 1},
                            {"heap_height_m", "heap (mm)", 1e3},
                            {"peak_found", "peak found", 0},
                            {"confining_kPa", "sigma_3 (kPa)", 1},
                            {"peak_deviator_kPa", "peak q (kPa)", 1},
                            {"peak_axial_strain", "at strain (%)", 100},
                            {"residual_deviator_kPa", "residual q (kPa)", 1},
                            {"repose_angle_deg", "repose angle (deg)", 1},
                            {"repose_fit_r2", "fit R^2", 1},
                            {"settle_time_s", "settled at (s)", 1},
                            {"settled", "settled", 0},
                            {"n_particles", "disks", 0},
                            {"wall_time_s", "wall (s)", 1}};
  const bool gravity = scenarioView(s.scenario).feels_gravity;
  std::vector<std::string> header{"run", "environment", "g", "seed"};
  if (!gravity) header.erase(header.begin() + 2);
  std::vector<const C*> present;
  for (const auto& c : cols)
    if (std::find(s.summary.header.begin(), s.summary.header.end(), c.column) !=
        s.summary.header.end()) {
      header.push_back(c.title);
      present.push_back(&c);
    }
  header.insert(header.begin() + (gravity ? 4 : 3), s.extra_axes.begin(), s.extra_axes.end());  // in row order
  std::vector<const StudyRun*> runs;
  for (const auto& r : s.runs) runs.push_back(&r);
  auto rank = [&](const std::string& e) {
    return std::find(s.environments.begin(), s.environments.end(), e) - s.environments.begin();
  };
  std::stable_sort(runs.begin(), runs.end(), [&](const StudyRun* a, const StudyRun* b) {
    if (rank(a->environment) != rank(b->environment))
      return rank(a->environment) < rank(b->environment);
    return a->gravity < b->gravity;
  });
  std::vector<std::vector<std::string>> rows;
  for (const StudyRun* r : runs) {
    std::vector<std::string> row{r->id, r->environment, gravityLabel(r->gravity), r->seed};
    if (!gravity) row.erase(row.begin() + 2);
    for (const auto& a : s.extra_axes) row.push_back(r->summary.at(a));
    // A stood face has no slope: no angle and no fit (an older record's, on the top's edge, is not one).
    const bool stood = faceStood(*r);
    for (const C* c : present) {
      const std::string_view col = c->column;
      row.push_back(stood && col == "repose_angle_deg" ? "stood"
                    : stood && col == "repose_fit_r2"  ? "-"
                    : c->scale == 0                    ? r->summary.at(c->column)
                                                       : num(c->scale * r->number(c->column)));
    }
    rows.push_back(std::move(row));
  }
  return table(header, rows);
}

// Cutting runs with no initial peak: named, with what their peak columns hold instead.
std::optional<ReportBlock> peaksNotFoundNote(const StudyData& s) {
  std::vector<std::string> runs;
  for (const auto& r : s.runs)
    if (r.summary.count("peak_found") && r.summary.at("peak_found") == "false")
      runs.push_back(fmt::format("{} ({}, {} g, seed {})", r.id, r.environment, gravityLabel(r.gravity), r.seed));
  if (runs.empty()) return std::nullopt;
  return para(fmt::format(
      "**{} of {} runs show no initial peak** (\"peak found\" false: no maximum of the smoothed F_x was "
      "followed by a fall of `cutting.peak_drop`): {}. Their peak columns hold the largest smoothed F_x "
      "of the whole travel instead, with its displacement and the moments there.",
      runs.size(), s.runs.size(), fmt::join(runs, ", ")));
}

// Repose runs whose face stood: named, with how far their disks spread and why they give no angle.
std::optional<ReportBlock> stoodRunsNote(const StudyData& s) {
  std::vector<std::string> runs;
  for (const auto& r : s.runs)
    if (faceStood(r))
      runs.push_back(fmt::format("{} ({}, {} g, seed {}: {} m)", r.id, r.environment, gravityLabel(r.gravity), r.seed,
                                 num(r.number("runout_m"), 2)));
  if (runs.empty()) return std::nullopt;
  return para(fmt::format(
      "**{} of {} runs formed no slope: the face stood** as the gate rose, and their disks spread less "
      "than one smallest diameter past it ({}). Such a slump gives no angle of repose (\"stood\" above), "
      "and the means, fits and trends leave it out. A cohesive soil stands up to a critical height, "
      "4c / gamma tan(45 deg + phi / 2) by Rankine, which grows as gravity falls, and a lower face "
      "stands.",
      runs.size(), s.runs.size(), fmt::join(runs, "; ")));
}

namespace {

ReportBlock csvTable(const tables::CsvTable& t, double percent_from = -1) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : t.rows) {
    std::vector<std::string> row;
    for (std::size_t j = 0; j < r.size(); ++j) {
      const double v = toNumber(r[j]);
      const bool pct = percent_from >= 0 && j >= static_cast<std::size_t>(percent_from);
      row.push_back(std::isfinite(v) ? (pct ? num(100 * v, 3) + " %" : num(v, 5)) : r[j]);
    }
    rows.push_back(row);
  }
  return table(t.header, rows);
}

// Our consolidated ground's stress coefficients (mean over seeds) per environment x gravity.
struct Stress {
  double sv = kNaN, sh = kNaN, k0 = kNaN, e = kNaN;
};
Stress ourStress(const StudyData& s, const std::string& env, double g) {
  std::vector<double> sv, sh, k0, e;
  for (const StudyRun* r : s.select(env, g)) {
    const fs::path p = fs::path(s.cacheDir()) / ("consolidated-" + r->consolidated) / "result.json";
    if (r->consolidated.empty() || !fs::exists(p)) continue;
    try {
      const tables::JobResult jr = tables::readResult(p.string());
      auto get = [&](const char* k) {
        auto it = jr.columns.find(k);
        return it == jr.columns.end() ? kNaN : toNumber(it->second);
      };
      sv.push_back(get("sigma_v_kPa_per_m"));
      sh.push_back(get("sigma_h_kPa_per_m"));
      k0.push_back(get("k0"));
      e.push_back(get("void_ratio"));
    } catch (const std::exception& ex) {
      spdlog::warn("{}: {}", p.string(), ex.what());
    }
  }
  Stress st;
  auto mean = [](const std::vector<double>& v) { return v.empty() ? kNaN : tables::meanSpread(v).mean; };
  st.sv = mean(sv), st.sh = mean(sh), st.k0 = mean(k0), st.e = mean(e);
  return st;
}

}  // namespace

std::vector<ReportBlock> paperSection(const StudyData& s, const std::string& ref) {
  std::vector<ReportBlock> out;
  out.push_back(heading("Against the paper (Jiang et al. 2017)"));
  if (!fs::exists(ref)) {
    out.push_back(para(fmt::format("The paper's values were not found (looked in `{}`).", ref)));
    return out;
  }
  out.push_back(para(fmt::format(
      "Published values we hold, from `{}`. Differences are (ours - paper) / paper. "
      "The paper prints its cutting forces, moments and energies only as figures; what it states "
      "in numbers or words about them is set beside ours row by row below, and the peak force "
      "is also compared with the analytic Rankine band (docs/procedures.md §5: order and trend "
      "should agree, not the values).",
      ref)));

  // Parameters.
  const fs::path pp = fs::path(ref) / "paper_parameters.csv";
  if (fs::exists(pp) && !s.runs.empty()) {
    const tables::CsvTable t = tables::readCsv(pp.string());
    const std::map<std::string, std::string> ours{{"e", "specimen.void_ratio"},
                                                  {"rho", "material.density"},
                                                  {"kn", "material.kn"},
                                                  {"ks", "material.ks"},
                                                  {"mu", "material.friction"},
                                                  {"beta", "material.rolling_beta"},
                                                  {"D", "environment.layer_thickness"},
                                                  {"A", "environment.hamaker"},
                                                  {"xi", "material.damping_ratio"},
                                                  {"d_min", "specimen.d_min"},
                                                  {"d_max", "specimen.d_max"},
                                                  {"L", "specimen.length"},
                                                  {"H", "specimen.height"},
                                                  {"z", "cutting.depth"},
                                                  {"alpha", "cutting.attack_angle"},
                                                  {"v", "cutting.speed"},
                                                  {"t_acc", "cutting.acceleration_time"},
                                                  {"s_W", "cutting.energy_at"}};
    // The Hamaker constant only acts in the lunar runs; read it there.
    const StudyRun* lunar = nullptr;
    for (const auto& r : s.runs)
      if (r.environment == "lunar") lunar = &r;
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : t.rows) {
      if (row.size() < 4) continue;
      const std::string& sym = row[1];
      auto it = ours.find(sym);
      if (it == ours.end()) continue;
      const StudyRun& r = sym == "A" && lunar != nullptr ? *lunar : s.runs.front();
      const double o = r.parameter(it->second, kNaN);
      const double p = toNumber(row[2]);
      std::string diff = "-";
      if (std::isfinite(o) && std::isfinite(p)) {
        if (o == p)
          diff = "same";
        else if (p != 0 && o / p > 0)
          diff = fmt::format("x {:.3g}", o / p);
        else
          diff = fmt::format("{:+.3g}", o - p);
      }
      rows.push_back({row[0], sym, num(o, 5), row[2], row.size() > 3 ? row[3] : "", diff});
    }
    out.push_back(heading("Set-up", 3));
    out.push_back(
        table({"parameter", "symbol", "this study", "paper", "unit", "difference"}, rows));
  }

  // Table 2: initial stress.
  const fs::path ps = fs::path(ref) / "paper_initial_stress.csv";
  if (fs::exists(ps)) {
    const Columns c = readColumns(ps.string());
    const tables::CsvTable t = tables::readCsv(ps.string());
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const std::string env = t.rows[i][0];
      const double g = c.at("g_factor")[i];
      double match = kNaN;
      for (double sg : s.gravities)
        if (std::abs(sg - g) < 1e-3) match = sg;
      if (!std::isfinite(match)) continue;
      const Stress st = ourStress(s, env, match);
      if (!std::isfinite(st.sv)) continue;
      const double psv = c.at("sigma_v_kPa_per_m")[i], psh = c.at("sigma_h_kPa_per_m")[i],
                   pk = c.at("k0")[i];
      rows.push_back({env, gravityLabel(match), num(st.sv) + " / " + num(psv),
                      percentDifference(st.sv, psv), num(st.sh) + " / " + num(psh),
                      percentDifference(st.sh, psh), num(st.k0, 3) + " / " + num(pk, 3),
                      percentDifference(st.k0, pk), num(st.e, 4)});
    }
    out.push_back(heading("Initial stress (paper Table 2)", 3));
    if (rows.empty()) {
      out.push_back(para("No consolidation results of this study's grounds were found in " +
                         s.cacheDir() + "."));
    } else {
      out.push_back(
          para("Least-squares slopes through the origin of the consolidated ground's stress "
               "profiles, ours / paper (kPa per m of depth); K0 = sigma_h / sigma_v."));
      out.push_back(table(
          {"environment", "g", "sigma_v", "diff", "sigma_h", "diff", "K0", "diff", "e (ours)"},
          rows));
    }
  }

  // The paper's cutting results, row by row.
  const fs::path pcut = fs::path(ref) / "paper_cutting.csv";
  if (fs::exists(pcut) && !s.runs.empty()) {
    const std::vector<ClaimRow> claims = judgePaperCutting(cuttingOutcomes(s), tables::readCsv(pcut.string()));
    int holds = 0, fails = 0;
    std::vector<std::vector<std::string>> rows;
    for (const ClaimRow& c : claims) {
      holds += c.verdict == Verdict::Holds;
      fails += c.verdict == Verdict::DoesNotHold;
      rows.push_back({c.quantity, c.gravity.empty() ? "-" : c.gravity, c.environment.empty() ? "-" : c.environment,
                      c.paper, c.ours.empty() ? "-" : c.ours, std::string(name(c.verdict)), c.basis});
    }
    const double n_particles = s.runs.front().number("n_particles");
    out.push_back(heading("The paper's cutting results (paper Section 5)", 3));
    out.push_back(para(fmt::format(
        "Each row of `paper_cutting.csv` beside this study: {} hold, {} do not, {} are not measured "
        "here. Numbers agree when the paper's lies within two standard deviations over seeds of "
        "ours or within {:.0f} % of itself, whichever is wider; a trend holds when the "
        "least-squares slope against g has the paper's sign. This study's grounds have {} disks "
        "and its blade moves at {} m/s (the paper: about 25,400 disks, 0.01 m/s): at another "
        "scale the verdicts are those of a proxy.",
        holds, fails, claims.size() - holds - fails, 100 * kRelativeAgreement, num(n_particles, 5),
        num(s.runs.front().parameter("cutting.speed", kNaN)))));
    out.push_back(table({"quantity", "g", "environment", "paper", "ours", "verdict", "rule"}, rows));
  }

  // Rankine band for the peak force.
  const fs::path pc = fs::path(ref) / "paper_calibration.csv";
  if (fs::exists(pc) && !s.runs.empty()) {
    const PaperCalibration paper = readPaperCalibration(ref);
    const double phi_t = paper.phi_terrestrial_deg, phi_l = paper.phi_lunar_deg;
    const double c_l = 1e3 * paper.cohesion_lunar_kPa;  // Pa
    const double z = s.runs.front().parameter("cutting.depth", kNaN);
    const double rho = s.runs.front().parameter("material.density", 2600);
    std::vector<std::vector<std::string>> rows;
    for (const auto& env : s.environments)
      for (double g : s.gravities) {
        const Stat f = seedStat(s, env, g, "peak_force_N_per_m");
        if (f.n == 0) continue;
        const double e = ourStress(s, env, g).e;
        const double gamma = rho * kG * g / (1 + (std::isfinite(e) ? e : 0.22));
        const bool lunar = env == "lunar";
        const double p = rankinePassive(gamma, z, lunar ? phi_l : phi_t, lunar ? c_l : 0.0);
        rows.push_back({env, gravityLabel(g), num(f.mean), num(p), num(f.mean / p, 3)});
      }
    out.push_back(heading("Peak force beside the Rankine band", 3));
    out.push_back(para(fmt::format(
        "P = 1/2 gamma z^2 Kp + 2 c z sqrt(Kp), Kp = tan^2(45 + phi/2), smooth vertical blade, "
        "z = {} m, gamma = rho g / (1 + e) with this study's e; phi = {} deg (terrestrial), {} deg "
        "and c = {} kPa (lunar) from the paper's biaxial tests. A rough blade gives about 2.2x "
        "the terrestrial value; heap surcharge and dilatancy raise the DEM's force further.",
        num(z), num(phi_t), num(phi_l), num(c_l / 1e3))));
    out.push_back(
        table({"environment", "g", "peak F_x (N/m)", "Rankine P (N/m)", "ours / P"}, rows));
  }
  return out;
}

// Rows of a per-blade table (members env, g, attack, depth) in the study's environment order,
// then by gravity, blade angle and depth.
template <class Row>
void sortByEnvironmentGravityBlade(const StudyData& s, std::vector<Row>& rows) {
  const auto rank = [&](const std::string& e) {
    return std::find(s.environments.begin(), s.environments.end(), e) - s.environments.begin();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) {
    return std::tuple(rank(a.env), a.g, a.attack, a.depth) < std::tuple(rank(b.env), b.g, b.attack, b.depth);
  });
}

// The peak force beside the earthmoving equation (earthmoving.hpp) for the blade and depth of
// each run, with two envelopes: the project's own biaxial calibration and the paper's.
std::vector<ReportBlock> earthmovingSection(const StudyData& s, const std::string& ref) {
  std::vector<ReportBlock> out;
  if (s.runs.empty()) return out;
  std::string source;
  const std::map<std::string, tables::Envelope> ours = tables::projectEnvelopes(&source), paper = paperEnvelopes(ref);
  const std::string ours_note = ours.empty() ? "not found" : "`" + source + "`";
  // One row per environment, gravity, blade angle, depth and blade friction: the seeds' peaks
  // against the equation for that blade.
  struct Group {
    std::string env;
    double g, attack, depth, blade_mu;
    std::vector<const StudyRun*> runs;
  };
  std::vector<Group> groups;
  for (const auto& r : s.runs) {
    const CutInputs in = cutInputsOf(r);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& gr) {
      return gr.env == r.environment && gr.g == r.gravity && gr.attack == in.attack_deg && gr.depth == in.depth &&
             gr.blade_mu == in.blade_mu;
    });
    if (it == groups.end())
      it = groups.insert(groups.end(), Group{r.environment, r.gravity, in.attack_deg, in.depth, in.blade_mu, {}});
    it->runs.push_back(&r);
  }
  sortByEnvironmentGravityBlade(s, groups);
  std::vector<std::vector<std::string>> rows;
  std::set<std::string> blades;
  for (const Group& gr : groups) {
    const Stat f = runStat(gr.runs, "peak_force_N_per_m");
    if (f.n == 0) continue;
    const Stat m = runStat(gr.runs, "mean_force_N_per_m");
    const double rake = 90.0 - gr.attack, delta = std::atan(gr.blade_mu) * 180.0 / std::numbers::pi;
    blades.insert(fmt::format("depth {} m, rake {} deg, delta = atan(mu_blade) = {} deg", num(gr.depth), num(rake),
                              num(delta, 3)));
    std::vector<std::string> row{gr.env, gravityLabel(gr.g), num(gr.attack), num(gr.depth),
                                 f.n > 1 ? fmt::format("{} ± {}", num(f.mean), num(f.sd, 2)) : num(f.mean),
                                 m.n ? num(m.mean) : "-"};
    // Per prediction: the force (weight + cohesion) and the DEM's peak over it; "-" where the
    // envelope is missing or the surface does not apply.
    using tables::FailureSurface;
    for (const auto& [envelopes, surface] : {std::pair{&ours, FailureSurface::planar_wedge},
                                             std::pair{&paper, FailureSurface::planar_wedge},
                                             std::pair{&ours, FailureSurface::lower_bound}}) {
      const auto it = envelopes->find(gr.env);
      const tables::EarthmovingForce p =
          it == envelopes->end() ? tables::EarthmovingForce{}
                                 : predictedCutFor(it->second, *gr.runs.front(), gr.g, kNaN, surface);
      if (it == envelopes->end() || std::isnan(p.horizontal)) {
        row.insert(row.end(), {"-", "-"});
        continue;
      }
      row.push_back(fmt::format("{} ({} + {})", num(p.horizontal), num(p.weight_part), num(p.cohesion_part)));
      row.push_back(num(f.mean / p.horizontal, 3));
    }
    rows.push_back(std::move(row));
  }
  out.push_back(heading("Peak force beside the earthmoving equation", 3));
  std::vector<std::string> env_text;
  for (const char* env : {"terrestrial", "lunar"}) {
    const auto o = ours.find(env);
    env_text.push_back(fmt::format("{}: ours phi {} deg, c {} kPa; paper phi {} deg, c {} kPa", env,
                                   o == ours.end() ? "-" : num(o->second.phi_deg, 3),
                                   o == ours.end() ? "-" : num(o->second.c_kPa, 2), num(paper.at(env).phi_deg, 3),
                                   num(paper.at(env).c_kPa, 2)));
  }
  out.push_back(para(fmt::format(
      "The horizontal force of the fundamental earthmoving equation (Reece; McKyes 1985) on each "
      "run's blade ({}), no adhesion or surcharge, gamma = rho g / (1 + e), the failure plane "
      "chosen to minimise the force. Envelopes (peak Mohr-Coulomb; ours from the project's biaxial "
      "calibration, {}, a negative intercept read as c = 0 with the envelope through the origin): "
      "{}. Predicted force as total (weight part + cohesion part), N/m; ratios are the DEM's "
      "initial peak (mean over seeds) over it; e is the ground's target void ratio. The equation knows neither the heap's surcharge nor "
      "a failure zone that grows at low gravity. Its failure surface is a plane, which a rough blade's friction "
      "curves: the last two columns set our envelope on a curved one, the lower-bound stress field of Lancellotta "
      "(2002), turned for a leaning blade as Mylonakis et al. (2007) (normal force on the face Kp gamma d^2 / "
      "(2 cos lean); cohesion by corresponding states, (Kp - 1) c cot(phi) d / cos lean; for a blade leaning back "
      "past (asin(sin delta / sin phi) + delta) / 2, where the fan would turn back, a stress discontinuity "
      "from the blade's top in its place), which the planar wedge "
      "exceeds most where the soil is dense, the blade rough and upright; where the field's fan closes the two "
      "meet.",
      fmt::join(blades, "; "), ours_note, fmt::join(env_text, "; "))));
  out.push_back(table({"environment", "g", "attack angle (deg)", "depth (m)", "DEM peak F_x (N/m)", "DEM mean F_x",
                       "equation, our envelope", "peak / it", "equation, paper's envelope", "peak / it",
                       "curved failure (lower bound), our envelope", "peak / it"},
                      rows));
  return out;
}

// The vdW increment of the initial peak, lunar - terrestrial, and its share of the lunar peak:
// the DEM's (seed by seed) beside the earthmoving equation's under three pairs of envelopes —
// the project's calibration, the paper's Table 3 (terrestrial c = 0), and the paper's
// Section 5.1 reading (the terrestrial soil carrying the apparent cohesion it states, the lunar
// that plus Table 3's vdW cohesion). The equation's increment is its cohesion term (the same
// at every g) plus a weight term from the lunar envelope's steeper angle (in proportion to g):
// which pair the DEM's numbers follow says which reading of the paper they support.
std::vector<ReportBlock> cohesionReadingsSection(const StudyData& s, const std::string& ref) {
  std::vector<ReportBlock> out;
  const std::map<std::string, tables::Envelope> ours = tables::projectEnvelopes(), paper = paperEnvelopes(ref);
  // From the paper's cutting table: its shares of the initial peak by gravity, and the terrestrial
  // apparent cohesion (kPa) its text states and its calibration table does not.
  double stated = kNaN;
  std::map<double, double> paper_share;
  if (const fs::path pcut = fs::path(ref) / "paper_cutting.csv"; fs::exists(pcut))
    for (const auto& row : tables::readCsv(pcut.string()).rows) {
      if (row.size() < 4) continue;
      if (row[0] == "vdw_share_peak_force") paper_share[toNumber(row[1])] = toNumber(row[3]);
      if (row[0] == "terrestrial_apparent_cohesion") stated = toNumber(row[3]);
    }
  struct Reading {
    std::string name;
    tables::Envelope terrestrial, lunar;
    tables::FailureSurface surface = tables::FailureSurface::planar_wedge;
  };
  std::vector<Reading> readings;
  if (ours.count("terrestrial") && ours.count("lunar")) {
    readings.push_back({"ours", ours.at("terrestrial"), ours.at("lunar")});
    readings.push_back({"ours on a curved failure (lower bound)", ours.at("terrestrial"), ours.at("lunar"),
                        tables::FailureSurface::lower_bound});
  }
  const tables::Envelope pt = paper.at("terrestrial"), pl = paper.at("lunar");
  readings.push_back({"paper, Table 3", pt, pl});
  if (std::isfinite(stated))
    readings.push_back({"paper, Section 5.1", {pt.phi_deg, stated}, {pl.phi_deg, stated + pl.c_kPa - pt.c_kPa}});
  const auto paperShareAt = [&](double g) {
    for (const auto& [pg, v] : paper_share)
      if (std::abs(pg - g) < 1e-3) return v;
    return kNaN;
  };
  // One row per gravity, blade angle, depth and blade friction where both environments ran.
  struct Group {
    double g, attack, depth, blade_mu;
    std::map<std::string, const StudyRun*> terrestrial, lunar;  // by seed
  };
  std::vector<Group> groups;
  for (const auto& r : s.runs) {
    if (r.environment != "terrestrial" && r.environment != "lunar") continue;
    const CutInputs in = cutInputsOf(r);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& gr) {
      return gr.g == r.gravity && gr.attack == in.attack_deg && gr.depth == in.depth && gr.blade_mu == in.blade_mu;
    });
    if (it == groups.end()) it = groups.insert(groups.end(), Group{r.gravity, in.attack_deg, in.depth, in.blade_mu, {}, {}});
    (r.environment == "lunar" ? it->lunar : it->terrestrial)[r.seed] = &r;
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    return std::tuple(a.attack, a.depth, a.blade_mu, a.g) < std::tuple(b.attack, b.depth, b.blade_mu, b.g);
  });
  std::vector<std::vector<std::string>> rows;
  // Per blade: the increments at its lowest and highest gravity, DEM first, then each reading.
  std::map<std::tuple<double, double, double>, std::vector<std::pair<double, std::vector<double>>>> growth;
  // The DEM's share of the initial peak, seed by seed (the seeds in both environments).
  const auto seedShares = [](const Group& gr) {
    std::vector<double> shares;
    for (const auto& [seed, l] : gr.lunar) {
      const auto t = gr.terrestrial.find(seed);
      if (t == gr.terrestrial.end()) continue;
      const double pl = l->number("peak_force_N_per_m"), ptr = t->second->number("peak_force_N_per_m");
      if (std::isfinite(pl) && std::isfinite(ptr)) shares.push_back((pl - ptr) / pl);
    }
    return shares;
  };
  for (const Group& gr : groups) {
    const std::vector<double> shares = seedShares(gr);
    if (shares.empty()) continue;
    std::vector<const StudyRun*> lr, tr;
    for (const auto& [seed, r] : gr.lunar) lr.push_back(r);
    for (const auto& [seed, r] : gr.terrestrial) tr.push_back(r);
    const double dem_increment = runStat(lr, "peak_force_N_per_m").mean - runStat(tr, "peak_force_N_per_m").mean;
    const tables::MeanSpread share = tables::meanSpread(shares);
    std::vector<std::string> row{gravityLabel(gr.g), num(gr.attack), num(gr.depth), num(gr.blade_mu),
                                 std::to_string(shares.size()),
                                 share.n > 1 ? fmt::format("{} ± {}", num(share.mean, 3), num(share.sd, 2))
                                             : num(share.mean, 3),
                                 num(dem_increment, 4), num(paperShareAt(gr.g), 3)};
    std::vector<double> increments{dem_increment};
    const CutInputs in = cutInputsOf(*tr.front());
    for (const Reading& rd : readings) {
      const tables::EnvironmentIncrement e = tables::predictedIncrement(
          rd.terrestrial, rd.lunar, in.density, gr.g, in.void_ratio, in.depth, in.attack_deg, in.blade_mu, rd.surface);
      row.push_back(fmt::format("{} ({})", num(e.share, 3), num(e.increment, 4)));
      increments.push_back(e.increment);
    }
    growth[{gr.attack, gr.depth, gr.blade_mu}].emplace_back(gr.g, std::move(increments));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return out;
  std::vector<std::string> header{"g", "attack angle (deg)", "depth (m)", "blade mu", "seeds paired",
                                  "DEM share of the initial peak", "DEM lunar - terrestrial (N/m)", "paper's share"};
  std::vector<std::string> envelopes;
  for (const Reading& rd : readings) {
    header.push_back("equation, " + rd.name + ": share (increment, N/m)");
    envelopes.push_back(fmt::format("{}: terrestrial phi {} deg, c {} kPa; lunar phi {} deg, c {} kPa", rd.name,
                                    num(rd.terrestrial.phi_deg, 3), num(rd.terrestrial.c_kPa, 3),
                                    num(rd.lunar.phi_deg, 3), num(rd.lunar.c_kPa, 3)));
  }
  out.push_back(heading("The vdW increment by the earthmoving equation: which reading of the paper", 3));
  out.push_back(para(fmt::format(
      "The initial peak's vdW share, (lunar - terrestrial) / lunar seed by seed (mean ± sd over the paired seeds), "
      "and the increment lunar - terrestrial of the seeds' mean peaks, beside the same from the earthmoving "
      "equation (previous section) for the run's blade and ground under three pairs of envelopes, ours also on "
      "the curved failure surface of the previous section: {}. The paper's "
      "Table 3 gives its terrestrial soil no cohesion; its Section 5.1 states an apparent cohesion of {} kPa, read "
      "here as carried by both soils, the lunar one adding Table 3's vdW cohesion on top. The equation's "
      "increment is a cohesion term, the same at every g, plus a weight term from the lunar envelope's steeper "
      "friction angle that grows in proportion to g.",
      fmt::join(envelopes, "; "), num(stated, 3))));
  out.push_back(table(header, rows));
  std::vector<std::string> growth_text;
  for (const auto& [blade, by_g] : growth) {
    if (by_g.size() < 2) continue;
    const auto lo = std::min_element(by_g.begin(), by_g.end()), hi = std::max_element(by_g.begin(), by_g.end());
    std::vector<std::string> parts{fmt::format("DEM x{}", num(hi->second[0] / lo->second[0], 3))};
    for (std::size_t k = 0; k < readings.size(); ++k)
      parts.push_back(fmt::format("{} x{}", readings[k].name, num(hi->second[k + 1] / lo->second[k + 1], 3)));
    growth_text.push_back(fmt::format("attack {} deg, depth {} m, blade mu {}: from {} g to {} g the increment grows {}",
                                      num(std::get<0>(blade)), num(std::get<1>(blade)), num(std::get<2>(blade)),
                                      gravityLabel(lo->first), gravityLabel(hi->first), fmt::join(parts, ", ")));
  }
  if (!growth_text.empty()) out.push_back(para(fmt::format("{}.", fmt::join(growth_text, "; "))));
  // Read backwards: the terrestrial cohesion at which the equation gives a share, the lunar soil
  // carrying it plus the reading's vdW cohesion.
  std::vector<std::vector<std::string>> implied;
  const tables::Envelope one_angle{pt.phi_deg, pl.c_kPa};  // the terrestrial angle, the lunar cohesion
  for (const Group& gr : groups) {
    const double target = paperShareAt(gr.g);
    if (!std::isfinite(target) || gr.terrestrial.empty() || gr.lunar.empty()) continue;
    const CutInputs in = cutInputsOf(*gr.terrestrial.begin()->second);
    const auto cohesionFor = [&](const tables::Envelope& t, const tables::Envelope& l, double share) {
      const double c = tables::impliedTerrestrialCohesion(t, l, share, in.density, gr.g, in.void_ratio, in.depth,
                                                          in.attack_deg, in.blade_mu);
      return std::isnan(c) ? std::string("none") : num(c, 3);
    };
    const std::vector<double> shares = seedShares(gr);
    const double dem = shares.empty() ? kNaN : tables::meanSpread(shares).mean;
    implied.push_back({gravityLabel(gr.g), num(gr.attack), num(gr.depth), num(gr.blade_mu), num(target, 3),
                       cohesionFor(pt, pl, target), cohesionFor(pt, one_angle, target),
                       num(dem, 3),
                       ours.count("terrestrial") && ours.count("lunar")
                           ? cohesionFor(ours.at("terrestrial"), ours.at("lunar"), dem)
                           : std::string("-")});
  }
  if (!implied.empty()) {
    out.push_back(para(fmt::format(
        "Read backwards, the terrestrial cohesion c_T (kPa) at which the equation gives a share, the lunar soil "
        "carrying c_T + {} kPa (Table 3's vdW cohesion; \"none\": no c_T from 0 to 100 kPa gives it): for the "
        "paper's share with Table 3's friction angles ({} and {} deg), and with one angle in both ({} deg: vdW as "
        "cohesion alone); for the DEM's share with our calibrated envelopes (whose terrestrial c is 0).",
        num(pl.c_kPa - pt.c_kPa, 3), num(pt.phi_deg, 3), num(pl.phi_deg, 3), num(pt.phi_deg, 3))));
    out.push_back(table({"g", "attack angle (deg)", "depth (m)", "blade mu", "paper's share",
                         "c_T, Table 3's angles", "c_T, one angle", "DEM share", "c_T, our envelopes"},
                        implied));
  }
  return out;
}

// The row of `rows` for run r's environment, gravity, blade angle and depth, added if new. Row
// has those four members first; the reference lasts until the next call.
template <typename Row>
Row& cutGroupOf(std::vector<Row>& rows, const StudyRun& r, const CutInputs& in) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& x) {
    return x.env == r.environment && x.g == r.gravity && x.attack == in.attack_deg && x.depth == in.depth;
  });
  if (it != rows.end()) return *it;
  Row row{};
  row.env = r.environment;
  row.g = r.gravity;
  row.attack = in.attack_deg;
  row.depth = in.depth;
  return rows.emplace_back(std::move(row));
}

std::vector<ReportBlock> heapSurchargeSection(const StudyData& s, const std::string&) {
  std::vector<ReportBlock> out;
  const std::map<std::string, tables::Envelope> ours = tables::projectEnvelopes();
  // Per environment, gravity, blade and depth: the seeds' late force, heap and the equation
  // with and without it, each run with its own heap.
  struct Row {
    std::string env;
    double g, attack, depth;
    std::vector<double> late, rise, q, without, with, curved_without, curved_with;
  };
  std::vector<Row> rows;
  for (const auto& r : s.runs) {
    const fs::path heap = fs::path(r.dir) / "heap.csv", series = fs::path(r.dir) / "series.csv";
    const auto e = ours.find(r.environment);
    if (e == ours.end() || !fs::exists(heap) || !fs::exists(series)) continue;
    const Columns h = readColumns(heap.string()), f = readColumns(series.string());
    if (!h.count("x_m") || !h.count("rise_m") || !f.count("displacement_m") || !f.count("fx_N_per_m")) continue;
    const auto& sx = f.at("displacement_m");
    if (sx.empty()) continue;
    const tables::MeanSpread late = tables::windowStat(sx, f.at("fx_N_per_m"), sx.back() - kLateTravel, sx.back());
    const CutInputs in = cutInputsOf(r);
    const tables::HeapCut cut =
        tables::predictedCutWithHeap(e->second, in.density, r.gravity, in.void_ratio, in.depth, in.attack_deg,
                                     in.blade_mu, sx.back(), h.at("x_m"), h.at("rise_m"));
    const double without = predictedCutFor(e->second, r, r.gravity).horizontal;
    const tables::HeapCut curved = tables::predictedCutWithHeap(
        e->second, in.density, r.gravity, in.void_ratio, in.depth, in.attack_deg, in.blade_mu, sx.back(), h.at("x_m"),
        h.at("rise_m"), tables::FailureSurface::lower_bound);
    Row& row = cutGroupOf(rows, r, in);
    row.late.push_back(late.n ? late.mean : kNaN);
    row.rise.push_back(cut.mean_rise);
    row.q.push_back(cut.q);
    row.without.push_back(without);
    row.with.push_back(cut.force.horizontal);
    row.curved_without.push_back(
        predictedCutFor(e->second, r, r.gravity, kNaN, tables::FailureSurface::lower_bound).horizontal);
    row.curved_with.push_back(curved.force.horizontal);
  }
  if (rows.empty()) return out;
  sortByEnvironmentGravityBlade(s, rows);
  std::vector<std::vector<std::string>> cells;
  for (const Row& x : rows) {
    const tables::MeanSpread late = tables::meanSpread(x.late);
    std::vector<std::string> row{x.env, gravityLabel(x.g), num(x.attack), num(x.depth), std::to_string(x.late.size()),
                                 x.late.size() > 1 ? fmt::format("{} ± {}", num(late.mean), num(late.sd, 2))
                                                   : num(late.mean),
                                 num(1e3 * tables::meanSpread(x.rise).mean, 3), num(tables::meanSpread(x.q).mean, 3)};
    // Each prediction and the late force over it (NaN where the curved field does not reach: "-").
    for (const auto* v : {&x.without, &x.with, &x.curved_without, &x.curved_with}) {
      const double m = tables::meanSpread(*v).mean;
      row.push_back(num(m));
      row.push_back(num(late.mean / m, 3));
    }
    cells.push_back(std::move(row));
  }
  out.push_back(heading("The heap as surcharge, at the end of the cut", 3));
  out.push_back(para(fmt::format(
      "Each run's heap (heap.csv, the surface at the end of the cut) as the earthmoving equation's surcharge "
      "q = gamma x the mean rise above the initial surface over the failure wedge's top (from where the blade "
      "meets the surface to where the failure plane does, the plane chosen with that q), the trapezium load the "
      "paper suggests. Beside it the DEM's force where that heap stands: the unsmoothed F_x over the last {} mm "
      "of travel (mean over seeds of each run's mean; ± the sd over seeds). Our envelope, as above, on the "
      "planar wedge and on the curved failure surface (its lower bound; q over the span its slip line from the "
      "tip reaches, which q does not move; the mean rise and q shown are the wedge's). A ratio nearer 1 with q "
      "than without says the heap accounts for the force's rise through the cut.",
      num(1e3 * kLateTravel))));
  out.push_back(table({"environment", "g", "attack angle (deg)", "depth (m)", "n", "DEM late F_x (N/m)",
                       "heap mean rise (mm)", "q (Pa)", "equation", "late / it", "equation with q", "late / it",
                       "curved failure", "late / it", "curved failure with q", "late / it"},
                      cells));
  return out;
}

// M_tip / F_x as the ratio of their means over a window of travel: before the heap has built
// (10-50 % of the travel) and with it (the second half). Beside it, where the curved failure's
// pressure on the blade acts (tables::lowerBoundResultantHeight).
std::vector<ReportBlock> momentArmSection(const StudyData& s, const std::string&) {
  std::vector<ReportBlock> out;
  const std::map<std::string, tables::Envelope> ours = tables::projectEnvelopes();
  struct Row {
    std::string env;
    double g, attack, depth;
    std::vector<double> early, late;
    double resultant = kNaN;
  };
  std::vector<Row> rows;
  for (const auto& r : s.runs) {
    const fs::path series = fs::path(r.dir) / "series.csv";
    if (!fs::exists(series)) continue;
    const Columns f = readColumns(series.string());
    if (!f.count("displacement_m") || !f.count("fx_N_per_m") || !f.count("moment_tip_Nm_per_m")) continue;
    const auto& sx = f.at("displacement_m");
    if (sx.empty() || !(sx.back() > 0)) continue;
    const auto arm = [&](double from, double to) {
      const tables::MeanSpread fx = tables::windowStat(sx, f.at("fx_N_per_m"), from, to),
                               m = tables::windowStat(sx, f.at("moment_tip_Nm_per_m"), from, to);
      return fx.n && m.n && fx.mean != 0 ? m.mean / fx.mean : kNaN;
    };
    const double travel = sx.back();
    const CutInputs in = cutInputsOf(r);
    Row& row = cutGroupOf(rows, r, in);
    if (row.early.empty()) {
      if (const auto e = ours.find(r.environment); e != ours.end()) {
        const tables::EarthmovingForce lb =
            predictedCutFor(e->second, r, r.gravity, kNaN, tables::FailureSurface::lower_bound);
        row.resultant = tables::lowerBoundResultantHeight(lb, in.depth);
      }
    }
    row.early.push_back(arm(0.1 * travel, 0.5 * travel));
    row.late.push_back(arm(0.5 * travel, travel));
  }
  if (rows.empty()) return out;
  sortByEnvironmentGravityBlade(s, rows);
  const auto mm = [](const std::vector<double>& v) {
    const tables::MeanSpread m = tables::meanSpread(v);
    return m.n > 1 ? fmt::format("{} ± {}", num(1e3 * m.mean, 3), num(1e3 * m.sd, 2)) : num(1e3 * m.mean, 3);
  };
  std::vector<std::vector<std::string>> cells;
  for (const Row& x : rows)
    cells.push_back({x.env, gravityLabel(x.g), num(x.attack), num(x.depth), std::to_string(x.early.size()),
                     mm(x.early), mm(x.late), num(1e3 * x.resultant, 3)});
  out.push_back(heading("The moment arm through the cut", 3));
  out.push_back(para(
      "M_tip / F_x as the ratio of the unsmoothed moment's and force's means over a window of travel: from 10 % "
      "to 50 % of it, before the heap has built, and over the second half (mean over seeds; ± the sd over "
      "seeds). Beside it, the height above the tip where the curved failure's pressure (the earthmoving "
      "section's lower bound, our envelope) acts: its weight part rises with depth and "
      "acts at a third of the depth, its cohesion part is uniform and acts at half, so a cohesive soil's arm "
      "falls toward d/3 as gravity grows."));
  out.push_back(table({"environment", "g", "attack angle (deg)", "depth (m)", "n", "arm, 10-50 % of travel (mm)",
                       "arm, second half (mm)", "curved failure's resultant (mm)"},
                      cells));
  return out;
}

// Biaxial and repose studies: each choice of the swept model parameters beside the paper's
// envelope and angle, and which comes closest.
std::vector<ReportBlock> calibrationSection(const StudyData& s, const std::string& ref) {
  std::vector<ReportBlock> out;
  out.push_back(heading("Against the paper (Jiang et al. 2013, 2017)"));
  const PaperCalibration paper = readPaperCalibration(ref);
  const bool repose = scenarioView(s.scenario).calibrates == Calibrates::repose_angle;
  if (repose && std::find(s.environments.begin(), s.environments.end(), "terrestrial") == s.environments.end()) {
    out.push_back(para(fmt::format(
        "This study has no terrestrial runs. The paper's {} deg at xi = {} is terrestrial, and it "
        "gives no angle of repose in vacuum; compare with a terrestrial study on the same "
        "specimens.",
        num(paper.repose_deg), num(paper.repose_damping))));
    return out;
  }
  const auto scores = repose ? scoreRepose(s, paper) : scoreBiaxial(s, paper);
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : scores) {
    if (repose) {
      rows.push_back({c.label, std::to_string(c.n), c.n ? num(c.angle_deg, 3) : "-",
                      c.n > 1 ? num(c.angle_sd, 2) : "-",
                      c.n ? fmt::format("{:+.1f}", c.angle_deg - paper.repose_deg) : "-",
                      std::isfinite(c.min_deg) ? num(c.min_deg, 3) + " - " + num(c.max_deg, 3) : "-"});
      continue;
    }
    std::vector<std::string> row{c.label, std::to_string(c.n)};
    for (const auto& env : s.environments) {
      auto it = c.rms_by_environment.find(env);
      row.push_back(it == c.rms_by_environment.end() ? "-" : num(100 * it->second, 3) + " %");
    }
    row.push_back(c.n ? num(100 * c.rms, 3) + " %" : "-");
    rows.push_back(std::move(row));
  }
  if (repose) {
    out.push_back(para(fmt::format(
        "Settled terrestrial runs at the paper's damping ratio xi = {} (every gravity together: "
        "the paper found no dependence), against its {} deg; the range is over every damping "
        "ratio of the study.",
        num(paper.repose_damping), num(paper.repose_deg))));
    out.push_back(table({"choice", "runs at xi", "angle (deg)", "sd", "- paper", "range (deg)"}, rows));
  } else {
    out.push_back(para(fmt::format(
        "Each run's peak deviator against the paper's envelope at its confining stress, "
        "(q - q_paper) / q_paper, root mean square over the runs: phi = {} deg, c = {} kPa "
        "(terrestrial); phi = {} deg, c = {} kPa (lunar). The fitted envelopes are in "
        "mohr_coulomb.csv.",
        num(paper.phi_terrestrial_deg), num(paper.cohesion_terrestrial_kPa),
        num(paper.phi_lunar_deg), num(paper.cohesion_lunar_kPa))));
    std::vector<std::string> header{"choice", "runs"};
    for (const auto& env : s.environments) header.push_back(env);
    header.push_back("all");
    out.push_back(table(header, rows));
    if (s.mohr_coulomb) {
      const auto& h = s.mohr_coulomb->header;
      const bool c0 = std::find(h.begin(), h.end(), "friction_angle_c0_deg") != h.end();  // tables from 2026-12-17 on
      out.push_back(para(fmt::format("The peak envelopes fitted to this study's runs (mohr_coulomb.csv{}):",
                                     c0 ? "; friction_angle_c0_deg is the envelope with c held at 0, through the "
                                          "origin, the reading of a cohesionless soil, as the paper gives its "
                                          "terrestrial one"
                                        : "")));
      out.push_back(csvTable(*s.mohr_coulomb));
    }
  }
  // The runner-up with it: with few seeds a margin of a point or two is within the scatter.
  auto score = [&](const ChoiceScore& c) {
    return repose ? fmt::format("{:+.1f} deg", c.angle_deg - paper.repose_deg) : num(100 * c.rms, 3) + " %";
  };
  const ClosestChoices closest = closestChoices(scores, repose, paper);
  if (closest.best >= 0 && scores.size() > 1) {
    const ChoiceScore& best = scores[closest.best];
    if (closest.level)
      out.push_back(para(fmt::format("Closest to the paper, level: {} and {} ({}).", best.label,
                                     scores[closest.next].label, score(best))));
    else
      out.push_back(para(fmt::format(
          "Closest to the paper: {} ({}){}.", best.label, score(best),
          closest.next < 0 ? ""
                           : fmt::format("; next {} ({})", scores[closest.next].label, score(scores[closest.next])))));
  }
  return out;
}

namespace {

std::string meanSd(const tables::MeanSpread& m, int decimals) {
  if (m.n == 0) return "";
  if (m.n == 1) return fmt::format("{:.{}f}", m.mean, decimals);
  return fmt::format("{:.{}f} +/- {:.{}f}", m.mean, decimals, m.sd, decimals);
}

// A seed's angle at x, to 0.1 deg; blank where it has none.
std::string angleCell(const std::map<double, double>& angle_by_x, double x) {
  const auto it = angle_by_x.find(x);
  return it == angle_by_x.end() ? "" : fmt::format("{:.1f}", it->second);
}

// A trend's table under its heading (none where `label` is empty: the caller wrote it), then the
// seeds' mean slope (in `slope`'s unit) with its t test and verdict; with one seed, a line
// saying there is no scatter to weigh it against.
void trendBlocks(std::vector<ReportBlock>& out, const std::string& label, const std::vector<std::string>& header,
                 const std::vector<std::vector<std::string>>& rows, const tables::MeanSpread& slope, const std::string& unit,
                 const std::string& test, const std::string& verdict) {
  if (!label.empty()) out.push_back(heading(label, 3));
  out.push_back(table(header, rows));
  if (slope.n >= 2)
    out.push_back(para(fmt::format("Mean slope {:+.2f} +/- {:.2f} {} over {} seeds (standard error {:.2f}; {}): {}.",
                                   slope.mean, slope.sd, unit, slope.n,
                                   slope.sd / std::sqrt(static_cast<double>(slope.n)), test, verdict)));
  else if (slope.n == 1)
    out.push_back(para("One seed has a slope: no scatter between seeds to weigh it against."));
}

// Whether a trend rises; where it was not detected, how steep a rise is still ruled out (the
// one-sided upper bound of the seeds' mean slope; `slope` in deg per 0.1 of damping).
std::string riseVerdict(bool rises, const tables::MeanSpread& slope) {
  if (rises) return "it rises with damping";
  std::string v = fmt::format("no rise at {:.0f} % confidence", 100 * DampingTrend::kConfidence);
  if (slope.n >= 2)
    v += fmt::format("; a rise steeper than {:+.2f} deg per 0.1 is ruled out at that confidence (one-sided upper bound)",
                     slopeUpperBound(slope));
  return v;
}

}  // namespace

std::vector<ReportBlock> dampingTrendSection(const StudyData& s) {
  std::vector<ReportBlock> out;
  const auto trends = dampingTrends(s);
  if (std::none_of(trends.begin(), trends.end(), [](const DampingTrend& t) { return t.dampings.size() > 1; }))
    return out;
  out.push_back(heading("Angle against damping, seed by seed"));
  out.push_back(para(fmt::format(
      "Settled runs' angles (deg) against `{}`; the slope is the least-squares line through a "
      "seed's angles (at least {} dampings), in degrees per 0.1 of the damping ratio. The slump "
      "is chaotic, so a trend counts only against the scatter between seeds: it rises where the "
      "seeds' mean slope is above zero at one-sided {:.0f} % confidence (Student's t over the "
      "seeds, n - 1 degrees of freedom).",
      dampingAxis(s), SeedTrend::kMinDampings, 100 * DampingTrend::kConfidence)));
  for (const auto& t : trends) {
    if (t.dampings.size() < 2) continue;
    std::vector<std::string> header{"seed"};
    for (double xi : t.dampings) header.push_back(fmt::format("xi {:g}", xi));
    for (const char* h : {"mean +/- sd over dampings", "slope per 0.1", "fit R^2"}) header.push_back(h);
    std::vector<std::vector<std::string>> rows;
    for (const auto& st : t.seeds) {
      std::vector<std::string> row{st.seed};
      for (double xi : t.dampings) row.push_back(angleCell(st.angle_by_damping, xi));
      row.push_back(meanSd(st.angle, 1));
      row.push_back(st.has_fit() ? fmt::format("{:+.2f}", 0.1 * st.fit.slope) : "");
      row.push_back(st.has_fit() ? fmt::format("{:.2f}", st.fit.r2) : "");
      rows.push_back(std::move(row));
    }
    std::vector<std::string> across{"mean +/- sd"};
    for (double xi : t.dampings) across.push_back(meanSd(t.angle_by_damping.at(xi), 1));
    tables::MeanSpread slope = t.slope;
    slope.mean *= 0.1;
    slope.sd *= 0.1;
    across.insert(across.end(), {"", meanSd(slope, 2), ""});
    rows.push_back(std::move(across));
    trendBlocks(out, t.label, header, rows, slope, "deg per 0.1 of damping",
                fmt::format("t = {:.2f} against {:.2f}", t.slopeT(), slopeTCritical(t.slope.n)),
                riseVerdict(t.rises(), slope));
  }
  for (const auto& t : pooledDampingTrends(s)) {
    std::vector<std::string> header{"seed"};
    for (double g : t.gravities) header.push_back("slope at g = " + gravityLabel(g));
    header.push_back("mean slope per 0.1");
    std::vector<std::vector<std::string>> rows;
    for (const auto& ps : t.seeds) {
      std::vector<std::string> row{ps.seed};
      for (double g : t.gravities) {
        const auto it = ps.slope_by_gravity.find(g);
        row.push_back(it == ps.slope_by_gravity.end() ? "" : fmt::format("{:+.2f}", 0.1 * it->second));
      }
      row.push_back(fmt::format("{:+.2f}", 0.1 * ps.mean));
      rows.push_back(std::move(row));
    }
    tables::MeanSpread slope = t.slope;
    slope.mean *= 0.1;
    slope.sd *= 0.1;
    const std::string label = t.label + ", every gravity together";
    out.push_back(heading(label, 3));
    out.push_back(para(fmt::format(
        "The paper's angle does not depend on gravity, so its rise with damping is one effect at every "
        "gravity: each seed's slopes above ({} in all), averaged over its gravities. A seed's packings "
        "come from its one specimen, so the seeds are the sample.",
        t.series)));
    trendBlocks(out, "", header, rows, slope, "deg per 0.1 of damping",
                fmt::format("t = {:.2f} against {:.2f}", t.slopeT(), slopeTCritical(t.slope.n)),
                riseVerdict(t.rises(), slope));
  }
  return out;
}

namespace {

std::string nowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

}  // namespace

double rankinePassive(double gamma, double depth, double phi_deg, double cohesion) {
  const double t = std::tan((45.0 + 0.5 * phi_deg) * std::numbers::pi / 180.0);
  const double kp = t * t;
  return 0.5 * gamma * depth * depth * kp + 2.0 * cohesion * depth * std::sqrt(kp);
}

std::string percentDifference(double ours, double paper) {
  if (!std::isfinite(ours) || !std::isfinite(paper) || paper == 0) return "-";
  return fmt::format("{:+.1f} %", 100.0 * (ours - paper) / paper);
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += t[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string toMarkdown(const std::vector<ReportBlock>& blocks) {
  std::string o;
  for (const auto& b : blocks) {
    switch (b.kind) {
      case ReportBlock::heading:
        o += std::string(b.level, '#') + " " + b.text + "\n\n";
        break;
      case ReportBlock::paragraph:
        o += b.text + "\n\n";
        break;
      case ReportBlock::code:
        o += "```" + b.lang + "\n" + b.text + (b.text.ends_with('\n') ? "" : "\n") + "```\n\n";
        break;
      case ReportBlock::image:
        o += fmt::format("![{}]({})\n\n*{}*\n\n", b.path, b.path, b.text);
        break;
      case ReportBlock::table: {
        o += "|";
        for (const auto& h : b.header) o.append(" ").append(mdCell(h)).append(" |");
        o += "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) o += "---|";
        o += "\n";
        for (const auto& r : b.rows) {
          o += "|";
          for (const auto& c : r) o.append(" ").append(mdCell(c)).append(" |");
          o += "\n";
        }
        o += "\n";
        break;
      }
    }
  }
  return o;
}

std::string toHtml(const std::vector<ReportBlock>& blocks, const std::string& base) {
  std::string o =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>regolith report</title>\n"
      "<style>body{font-family:sans-serif;max-width:1700px;margin:2em auto;padding:0 1em}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
      "text-align:right}th{background:#f2f2f2}td:first-child,th:first-child{text-align:left}"
      "img{max-width:100%;border:1px solid #eee}pre{background:#f6f6f6;padding:1em;overflow:auto}"
      "figcaption{font-style:italic;margin-bottom:2em}</style></head><body>\n";
  for (const auto& b : blocks) {
    switch (b.kind) {
      case ReportBlock::heading:
        o += fmt::format("<h{0}>{1}</h{0}>\n", b.level, escapeHtml(b.text));
        break;
      case ReportBlock::paragraph: {
        // `code` spans, as in the Markdown.
        std::string t = escapeHtml(b.text), h;
        bool in = false;
        for (char c : t) {
          if (c == '`') {
            h += in ? "</code>" : "<code>";
            in = !in;
          } else {
            h += c;
          }
        }
        if (in) h += "</code>";
        o += "<p>" + h + "</p>\n";
        break;
      }
      case ReportBlock::code:
        o += "<pre>" + escapeHtml(b.text) + "</pre>\n";
        break;
      case ReportBlock::image: {
        const std::string bytes = readFile(fs::path(base) / b.path);
        o += fmt::format(
            "<figure><img alt=\"{}\" "
            "src=\"data:image/png;base64,{}\"><figcaption>{}</figcaption></figure>\n",
            escapeHtml(b.path), base64(bytes), escapeHtml(b.text));
        break;
      }
      case ReportBlock::table:
        o += "<table><tr>";
        for (const auto& h : b.header) o += "<th>" + escapeHtml(h) + "</th>";
        o += "</tr>\n";
        for (const auto& r : b.rows) {
          o += "<tr>";
          for (const auto& c : r) o += "<td>" + escapeHtml(c) + "</td>";
          o += "</tr>\n";
        }
        o += "</table>\n";
        break;
    }
  }
  return o + "</body></html>\n";
}

std::vector<ReportBlock> gravityTrendSection(const StudyData& s) {
  std::vector<ReportBlock> out;
  const auto trends = gravityTrends(s);
  if (trends.empty()) return out;
  out.push_back(heading("Angle against gravity, seed by seed"));
  out.push_back(para(
      "Each seed's settled angle (deg) at each gravity, averaged over the dampings it has at every "
      "one of its gravities (the same packing and dampings at each), and the least-squares slope "
      "of that against log10 g, in degrees per decade of g. The paper found no significant change "
      "from 1/6 to 5 g; the angle depends on gravity where the seeds' mean slope differs from zero "
      "at two-sided 95 % confidence (Student's t over the seeds, n - 1 degrees of freedom)."));
  for (const auto& t : trends) {
    std::vector<std::string> header{"seed"};
    for (double g : t.gravities) header.push_back("g = " + gravityLabel(g));
    for (const char* h : {"dampings averaged", "slope per decade of g"}) header.push_back(h);
    std::vector<std::vector<std::string>> rows;
    for (const auto& st : t.seeds) {
      std::vector<std::string> row{st.seed};
      for (double g : t.gravities) row.push_back(angleCell(st.angle_by_gravity, g));
      std::string xs;
      for (double xi : st.dampings) xs += (xs.empty() ? "" : ", ") + fmt::format("{:g}", xi);
      row.push_back(xs);
      row.push_back(fmt::format("{:+.2f}", st.fit.slope));
      rows.push_back(std::move(row));
    }
    std::vector<std::string> across{"mean +/- sd"};
    for (double g : t.gravities) across.push_back(meanSd(t.angle_by_gravity.at(g), 1));
    across.insert(across.end(), {"", meanSd(t.slope, 2)});
    rows.push_back(std::move(across));
    trendBlocks(out, t.label, header, rows, t.slope, "deg per decade of g",
                t.slope.n >= 2 ? fmt::format("|t| = {:.2f} against {:.2f}", std::abs(t.slopeT()), t.slopeTCritical())
                               : "",
                t.depends() ? "the angle depends on gravity" : "no dependence on gravity at 95 % confidence");
  }
  return out;
}

std::vector<ReportBlock> choiceEffectSection(const StudyData& s) {
  std::vector<ReportBlock> out;
  const auto effects = choiceEffects(s);
  if (effects.empty()) return out;
  const bool biaxial = scenarioView(s.scenario).calibrates == Calibrates::biaxial_strength;
  const std::string what = biaxial ? "peak deviator" : "angle", unit = biaxial ? "kPa" : "deg", du = biaxial ? "%" : "deg";
  out.push_back(heading("Model choices, run by run"));
  out.push_back(para(fmt::format(
      "Each {} beside the {} at the axis's first value that matches it in everything else "
      "(environment, gravity, seed, damping, confining stress and the other axes): the same "
      "specimen where the choice acts after the specimen stage. The difference is in {}. The "
      "choice moves the {} where the pairs' mean difference differs from zero at two-sided "
      "95 % confidence (Student's t over the pairs, n - 1 degrees of freedom) and so does the "
      "mean of the seeds' means: a seed's pairs share its specimen(s), so they are not "
      "independent of one another.",
      biaxial ? "run's peak deviator" : "settled run's angle", biaxial ? "run's" : "settled run's",
      biaxial ? "% of the reference's peak (it scales with the confining stress)" : "degrees", what)));
  for (const auto& e : effects) {
    const std::string ref = axisLabel(e.axis, e.reference), val = axisLabel(e.axis, e.value);
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : e.pairs)
      rows.push_back({p.context, p.seed, fmt::format("{:.1f}", p.at_reference), fmt::format("{:.1f}", p.at_value),
                      fmt::format("{:+.1f}", p.difference)});
    out.push_back(heading(fmt::format("{} against {}", val, ref), 3));
    out.push_back(table({"runs", "seed", fmt::format("{} ({})", ref, unit), fmt::format("{} ({})", val, unit),
                         fmt::format("difference ({})", du)},
                        rows));
    const tables::MeanSpread& d = e.difference;
    const tables::MeanSpread& sd = e.seed_difference;
    const std::string by_seed =
        sd.n >= 2 ? fmt::format("; seed by seed {:+.2f} +/- {:.2f} {} over {} seeds (|t| = {:.2f} against {:.2f})",
                                sd.mean, sd.sd, du, sd.n, std::abs(e.seedT()), e.seedTCritical())
                  : "; one seed";
    const std::string verdict =
        e.differs()      ? "the choice moves the " + what
        : e.pairsAlone() ? "the pairs alone would count it, the seeds do not: no effect on the " + what +
                               " detected at 95 % confidence"
                         : "no effect on the " + what + " detected at 95 % confidence";
    if (d.n >= 2)
      out.push_back(para(fmt::format(
          "Mean difference {:+.2f} +/- {:.2f} {} over {} pairs (standard error {:.2f}; |t| = {:.2f} against {:.2f}){}: {}.",
          d.mean, d.sd, du, d.n, d.sd / std::sqrt(static_cast<double>(d.n)), std::abs(e.t()), e.tCritical(), by_seed,
          verdict)));
    else
      out.push_back(para("One pair: no scatter to weigh its difference against."));
  }
  return out;
}

std::optional<ReportBlock> cutSetupNote(const StudyData& s) {
  if (s.runs.empty()) return std::nullopt;
  const StudyRun& r = s.runs.front();
  return para(fmt::format(
      "Cut: depth {} m, blade speed {} m/s, energy evaluated at s = {} m, bin {} m x {} m, disks "
      "{}-{} mm.",
      num(r.parameter("cutting.depth", kNaN)), num(r.parameter("cutting.speed", kNaN)),
      num(r.parameter("cutting.energy_at", kNaN)), num(r.parameter("specimen.length", kNaN)),
      num(r.parameter("specimen.height", kNaN)), num(1e3 * r.parameter("specimen.d_min", kNaN)),
      num(1e3 * r.parameter("specimen.d_max", kNaN))));
}

int runReport(const std::string& dir, const ReportOptions& options) {
  const StudyData s = loadStudy(dir);
  const std::string ref = referenceDir(options.reference_dir);
  const fs::path figdir = fs::path(s.dir) / "figures";
  auto figures = listFigures(figdir.string());
  if (figures.empty() && options.draw_missing_figures) {
    FigureOptions fo;
    fo.reference_dir = ref;
    figures = writeFigures(s, figdir.string(), fo);
  }

  const ScenarioView& view = scenarioView(s.scenario);
  std::vector<ReportBlock> b;
  b.push_back(heading(fmt::format("Study `{}`", s.name), 1));
  std::vector<std::string> gl;
  for (double g : s.gravities) gl.push_back(gravityLabel(g));
  b.push_back(para(fmt::format(
      "Scenario `{}`, {} runs: {} x environment {} x {} "
      "seed(s){}. "
      "Folder `{}`; report written {} by `regolith report`. Error bars in the figures are +/- one "
      "sample standard deviation over the seeds (none with one seed).",
      s.scenario, s.runs.size(),
      view.feels_gravity
          ? fmt::format("gravity {} (multiples of 9.8 m/s^2)", fmt::join(gl, ", "))
          : std::string("no gravity (the walls hold the sample)"),
      fmt::join(s.environments, ", "),
      s.seeds.size(),
      s.extra_axes.empty() ? "" : fmt::format(", other axes {}", fmt::join(s.extra_axes, ", ")),
      s.dir, nowUtc())));
  b.push_back(para(madeBy(s)));
  // Calibrating another material against one's own values (--reference): say whose they are.
  if (fs::weakly_canonical(ref) != fs::weakly_canonical(referenceDir("")))
    b.push_back(para(fmt::format("The values called the paper's below and in the figures are read from `{}` "
                                 "(`--reference`), not the paper's own (`data/paper`).",
                                 ref)));
  if (view.setup)
    if (auto blk = view.setup(s)) b.push_back(std::move(*blk));
  if (!s.manifest_text.empty()) {
    b.push_back(heading("Manifest"));
    ReportBlock c;
    c.kind = ReportBlock::code;
    c.text = s.manifest_text;
    c.lang = "toml";
    b.push_back(c);
  }
  b.push_back(heading("Runs"));
  b.push_back(para(view.runs_note));
  b.push_back(runsTable(s));
  if (view.runs_caveat)
    if (auto blk = view.runs_caveat(s)) b.push_back(std::move(*blk));
  if (s.vdw) {
    b.push_back(heading("vdW share"));
    b.push_back(
        para("From `vdw_fraction.csv`: (X_lunar - X_terrestrial) / X_lunar at the same gravity and "
             "seed."));
    b.push_back(csvTable(*s.vdw, 2));
  }
  if (s.fits) {
    b.push_back(heading("Linear fits against gravity"));
    b.push_back(para("From `fits.csv`: X = slope x g + intercept, g in multiples of 9.8 m/s^2."));
    b.push_back(csvTable(*s.fits));
  }
  b.push_back(heading("Figures"));
  if (figures.empty()) b.push_back(para("No figures (run `regolith figures " + s.dir + "`)."));
  for (const auto& f : figures) {
    ReportBlock im;
    im.kind = ReportBlock::image;
    im.path = "figures/" + f.name;
    im.text = f.caption;
    b.push_back(im);
  }
  if (view.sections)
    for (auto& blk : view.sections(s, ref)) b.push_back(std::move(blk));
  for (auto& blk : choiceEffectSection(s)) b.push_back(std::move(blk));
  // The last `regolith excavator` check of this study, when one was run into DIR.
  const fs::path exc = fs::path(s.dir) / "excavator.txt";
  if (fs::exists(exc)) {
    b.push_back(heading("Excavator check"));
    ReportBlock c;
    c.kind = ReportBlock::code;
    c.text = readFile(exc);
    b.push_back(c);
    if (fs::exists(fs::path(s.dir) / "excavator.png")) {
      ReportBlock im;
      im.kind = ReportBlock::image;
      im.path = "excavator.png";
      im.text = "Available traction against the peak cutting resistance x blade width.";
      b.push_back(im);
    }
  }

  const std::string md = (fs::path(s.dir) / "report.md").string();
  const std::string html = (fs::path(s.dir) / "report.html").string();
  tables::writeTextAtomically(md, toMarkdown(b));
  tables::writeTextAtomically(html, toHtml(b, s.dir));
  spdlog::info("wrote {} and {} ({} figures)", md, html, figures.size());
  return 0;
}

}  // namespace regolith::analysis
