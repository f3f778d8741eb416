#include "analysis/excavator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "analysis/charts.hpp"
#include "analysis/study_data.hpp"
#include "tables/analytic_cut.hpp"
#include "tables/bodies.hpp"
#include "tables/results.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double availableTraction(double mass_kg, double mu, double gravity_factor) {
  return mu * mass_kg * kStandardGravity * gravity_factor;
}

double smallestMass(double demand_N, double mu, double gravity_factor) {
  return demand_N / (mu * kStandardGravity * gravity_factor);
}

double deepestCutSquareLaw(double z0, double force_per_m, double width, double traction) {
  if (!(z0 > 0) || !(force_per_m > 0) || !(width > 0) || !(traction >= 0)) return kNaN;
  return z0 * std::sqrt(traction / (width * force_per_m));
}

double deepestCutFromDepths(const std::vector<double>& depths,
                            const std::vector<double>& force_per_m, double width, double traction) {
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 0; i < depths.size() && i < force_per_m.size(); ++i)
    if (depths[i] > 0 && std::isfinite(force_per_m[i]))
      p.emplace_back(depths[i], width * force_per_m[i]);
  if (p.empty()) return kNaN;
  std::sort(p.begin(), p.end());
  if (traction <= p.front().second)
    return deepestCutSquareLaw(p.front().first, p.front().second / width, width, traction);
  for (std::size_t i = 1; i < p.size(); ++i)
    if (traction <= p[i].second) {
      const auto [z0, f0] = p[i - 1];
      const auto [z1, f1] = p[i];
      if (f1 <= f0) continue;  // not monotone here: look deeper
      return z0 + (traction - f0) / (f1 - f0) * (z1 - z0);
    }
  return deepestCutSquareLaw(p.back().first, p.back().second / width, width, traction);
}

int runExcavator(const std::string& dir, const ExcavatorOptions& o) {
  if (!(o.mass >= 0) || !(o.mu > 0) || !(o.width > 0) || !(o.safety >= 1.0))
    throw std::invalid_argument(
        "excavator: --traction-coefficient and --blade-width must be > 0, --mass >= 0, --safety-factor >= 1");
  const bool machine = o.mass > 0;
  const auto envelopes = tables::projectEnvelopes();
  const StudyData s = o.only.empty() ? loadStudy(dir) : onlyRuns(loadStudy(dir), o.only);
  if (s.runs.empty()) throw std::runtime_error(dir + ": no runs in summary.csv" + (o.only.empty() ? "" : " match --only " + o.only));
  // Seeds are pooled; any other swept axis would be pooled with them (a blade study's angles as
  // if they were seeds), so the runs read must hold one value of it.
  for (const auto& axis : s.extra_axes) {
    if (axis == "cutting.depth") continue;
    std::set<std::string> values;
    for (const auto& r : s.runs) values.insert(r.summary.count(axis) ? r.summary.at(axis) : "");
    if (values.size() > 1)
      throw std::runtime_error(fmt::format("{}: the study sweeps {} ({} values); pick one with --only {}={}", dir, axis,
                                           values.size(), axis, *values.begin()));
  }
  const bool has_depth_axis =
      std::find(s.extra_axes.begin(), s.extra_axes.end(), "cutting.depth") != s.extra_axes.end();

  std::vector<ExcavatorCase> cases;
  for (const auto& env : s.environments)
    for (double g : s.gravities) {
      // Peak force per depth (mean over seeds): the depth axis when swept, else the one depth.
      std::map<double, std::vector<double>> by_depth;
      for (const StudyRun* r : s.select(env, g)) {
        const double z = has_depth_axis ? std::stod(r->summary.at("cutting.depth"))
                                        : r->parameter("cutting.depth", kNaN);
        const double f = r->number("peak_force_N_per_m");
        if (std::isfinite(z) && std::isfinite(f)) by_depth[z].push_back(f);
      }
      if (by_depth.empty()) continue;
      std::vector<double> zs, fs_mean;
      for (const auto& [z, v] : by_depth) {
        double m = 0;
        for (double x : v) m += x;
        zs.push_back(z);
        fs_mean.push_back(m / v.size());
      }
      // The case reported is at the deepest studied depth (the single depth without an axis).
      const double z0 = zs.back();
      const auto& v0 = by_depth[z0];
      ExcavatorCase c;
      c.environment = env;
      c.gravity = g;
      c.depth = z0;
      c.peak_force = fs_mean.back();
      double ss = 0;
      for (double x : v0) ss += (x - c.peak_force) * (x - c.peak_force);
      c.peak_sd = v0.size() > 1 ? std::sqrt(ss / (v0.size() - 1)) : 0;
      c.demand = o.safety * c.peak_force * o.width;
      c.min_mass = smallestMass(c.demand, o.mu, g);
      c.body = tables::bodyOfGravityFactor(g).value_or("");
      const StudyRun& r0 = *s.select(env, g).front();
      const auto e = envelopes.find(env);
      c.analytic_force = e == envelopes.end() ? kNaN : predictedCutFor(e->second, r0, g, z0).horizontal;
      c.min_mass_analytic = smallestMass(o.safety * c.analytic_force * o.width, o.mu, g);
      c.lower_bound_force = e == envelopes.end()
                                ? kNaN
                                : predictedCutFor(e->second, r0, g, z0, tables::FailureSurface::lower_bound).horizontal;
      c.min_mass_lower_bound = smallestMass(o.safety * c.lower_bound_force * o.width, o.mu, g);
      c.traction = machine ? availableTraction(o.mass, o.mu, g) : kNaN;
      c.margin = c.traction - c.demand;
      c.ratio = c.demand > 0 ? c.traction / c.demand : kNaN;
      c.from_depth_axis = zs.size() > 1;
      // The deepest cut the machine holds, with the safety factor on the resistance.
      c.deepest = !machine ? kNaN
                  : c.from_depth_axis
                      ? deepestCutFromDepths(zs, fs_mean, o.safety * o.width, c.traction)
                      : deepestCutSquareLaw(z0, c.peak_force, o.safety * o.width, c.traction);
      cases.push_back(c);
    }

  std::string text = fmt::format(
      "Excavator check on study '{}' ({}): {}traction coefficient {}, blade width {} m, safety factor {}.\n\n",
      s.name, s.dir, machine ? fmt::format("mass {} kg, ", o.mass) : std::string(), o.mu, o.width, o.safety);
  text += fmt::format("{:<12} {:>14} {:>9} {:>13} {:>12} {:>12} {:>12} {:>14} {:>12} {:>12} {:>12} {:>8} {:>11}  {}\n",
                      "environment", "g", "depth m", "peak F N/m", "equation N/m", "(curved)", "demand N",
                      "min mass kg", "(equation)", "(curved)", "margin N", "T/D", "deepest m", "verdict");
  for (const auto& c : cases)
    text += fmt::format(
        "{:<12} {:>14} {:>9.4g} {:>13} {:>12.4g} {:>12.4g} {:>12.4g} {:>14.4g} {:>12.4g} {:>12.4g} {:>12.4g} {:>8.3g} "
        "{:>11.4g}  {}\n",
        c.environment, c.body.empty() ? gravityLabel(c.gravity) : gravityLabel(c.gravity) + " " + c.body, c.depth,
        c.peak_sd > 0 ? fmt::format("{:.4g}+/-{:.2g}", c.peak_force, c.peak_sd)
                      : fmt::format("{:.4g}", c.peak_force),
        c.analytic_force, c.lower_bound_force, c.demand, c.min_mass, c.min_mass_analytic, c.min_mass_lower_bound,
        c.margin, c.ratio, c.deepest, !machine ? "-" : c.margin >= 0 ? "can cut" : "stalls");
  text += fmt::format(
      "\nAssumptions:\n"
      "- Traction T = mu m g at each gravity of the study (g = factor x {} m/s^2): friction on "
      "the\n"
      "  machine's full weight, no slip, no rolling resistance, no down-force from the blade.\n"
      "- Demand D = safety factor x initial peak cutting resistance per metre of blade (the study's\n"
      "  2D, plane-strain value, mean over seeds) x blade width: no edge or side effects (a real\n"
      "  3D blade meets more),\n"
      "  same soil, depth, blade speed and attack angle as the study.\n"
      "- Margin = T - D; the machine can cut where the margin is >= 0 (T/D >= 1).\n"
      "- Smallest mass = D / (mu g), D with the safety factor; \"(equation)\": the same from the\n"
      "  fundamental earthmoving equation for the study's blade and depth, with the project's\n"
      "  calibrated envelope of the environment (no surcharge, no growing failure zone), on a\n"
      "  planar wedge (an upper bound: it over-predicts a rough blade's passive force); \"(curved)\":\n"
      "  on a curved failure surface (Lancellotta's lower bound on level ground; for a blade leaning\n"
      "  back past (asin(sin delta / sin phi) + delta) / 2, about 34 deg for the calibrated soils and\n"
      "  a blade of mu 0.5, a stress discontinuity in the fan's place). The two masses bracket what\n"
      "  the equation asks for.\n"
      "- Deepest cut: {}.\n",
      kStandardGravity,
      has_depth_axis
          ? "interpolated along the study's cutting.depth axis where width x F(z) reaches T, "
            "beyond "
            "the\n  measured depths F ~ z^2 from the nearest one"
          : fmt::format(
                "F(z) = F(z0) (z / z0)^2 from the study's depth z0 = {} m (Rankine passive\n"
                "  pressure, cohesionless). A cohesive term (~ z) makes this conservative "
                "for z > z0, optimistic for z < z0",
                cases.empty() ? kNaN : cases.front().depth));
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);

  const std::string out = o.out_dir.empty() ? s.dir : o.out_dir;
  fs::create_directories(out);
  tables::CsvWriter csv((fs::path(out) / "excavator.csv").string(),
                {"environment", "gravity", "body", "depth_m", "peak_force_N_per_m", "peak_force_sd_N_per_m",
                 "analytic_force_N_per_m", "safety_factor", "demand_N", "min_mass_kg", "min_mass_analytic_kg",
                 "traction_N", "margin_N", "traction_over_demand", "deepest_cut_m", "deepest_from",
                 "lower_bound_force_N_per_m", "min_mass_lower_bound_kg"});
  for (const auto& c : cases)
    csv.row({c.environment, tables::fmtNumber(c.gravity), c.body, tables::fmtNumber(c.depth), tables::fmtNumber(c.peak_force),
             tables::fmtNumber(c.peak_sd), tables::fmtNumber(c.analytic_force), tables::fmtNumber(o.safety), tables::fmtNumber(c.demand),
             tables::fmtNumber(c.min_mass), tables::fmtNumber(c.min_mass_analytic), tables::fmtNumber(c.traction), tables::fmtNumber(c.margin),
             tables::fmtNumber(c.ratio), tables::fmtNumber(c.deepest), c.from_depth_axis ? "depth_axis" : "square_law",
             tables::fmtNumber(c.lower_bound_force), tables::fmtNumber(c.min_mass_lower_bound)});
  csv.commit();
  tables::writeTextAtomically((fs::path(out) / "excavator.txt").string(), text);

  if (o.plot && !cases.empty()) {
    ChartPanel p;
    p.title = machine ? fmt::format("{} kg, mu = {}, blade {} m: traction against cutting resistance", o.mass,
                                    o.mu, o.width)
                      : fmt::format("blade {} m, safety {}: cutting resistance against gravity", o.width, o.safety);
    p.xlabel = "gravity (multiples of 9.8 m/s^2)";
    p.ylabel = "force (N)";
    const double gmax = s.gravities.back();
    if (machine) {
    PlotSeries t;
    t.label = "available traction mu m g";
    t.colour = {0, 0, 0};
    t.width = 2.5;
    for (int i = 0; i <= 20; ++i) {
      const double g = gmax * 1.05 * i / 20;
      t.x.push_back(g);
      t.y.push_back(availableTraction(o.mass, o.mu, g));
    }
    p.series.push_back(t);
    }
    for (const auto& env : s.environments) {
      PlotSeries d;
      d.label = env + ": peak resistance x width";
      d.colour = environmentColour(env);
      d.markers = true;
      d.dashed = env == "lunar";
      bool sd = false;
      for (const auto& c : cases)
        if (c.environment == env) {
          d.x.push_back(c.gravity);
          d.y.push_back(c.demand);
          d.yerr.push_back(c.peak_sd * o.width);
          sd = sd || c.peak_sd > 0;
        }
      if (!sd) d.yerr.clear();
      if (!d.x.empty()) p.series.push_back(d);
      // The equation on both failure surfaces: the wedge in the environment's colour, the
      // curved surface paler.
      for (const bool curved : {false, true}) {
        PlotSeries a;
        a.label = env + (curved ? ": curved failure surface x width" : ": the earthmoving equation x width");
        a.colour = curved ? lighter(environmentColour(env)) : environmentColour(env);
        a.dashed = true;
        a.width = 1.0;
        for (const auto& c : cases) {
          const double f = curved ? c.lower_bound_force : c.analytic_force;
          if (c.environment == env && std::isfinite(f)) {
            a.x.push_back(c.gravity);
            a.y.push_back(o.safety * f * o.width);
          }
        }
        if (!a.x.empty()) p.series.push_back(a);
      }
    }
    p.fixed_x = true;
    p.x_min = 0;
    p.x_max = gmax * 1.05;
    const std::string png = (fs::path(out) / "excavator.png").string();
    writePng(png, drawCharts({p}, 900, 560, 1));
    spdlog::info("wrote {}", png);
  }
  return 0;
}

}  // namespace regolith::analysis
