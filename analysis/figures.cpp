#include "analysis/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "analysis/charts.hpp"
#include "analysis/colormap.hpp"
#include "analysis/paper_reference.hpp"
#include "analysis/render.hpp"
#include "analysis/run_groups.hpp"
#include "analysis/scenario_views.hpp"
#include "tables/analytic_cut.hpp"
#include "tables/reductions.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every figure, in report order, with its caption.
const std::vector<FigureFile>& catalogue() {
  static const std::vector<FigureFile> c{
      {"evolution_force.png",
       "Cutting resistance F_x (smoothed) against blade displacement, every gravity, one panel per "
       "environment (paper Fig. 13)."},
      {"evolution_moment.png",
       "Bending moment about the blade tip (smoothed) against blade displacement (paper Fig. 17)."},
      {"evolution_moment_arm.png",
       "Moment arm M / F_x (smoothed) against blade displacement (paper Fig. 18)."},
      {"evolution_energy.png", "Energy W = sum F_x ds against blade displacement (paper Fig. 21)."},
      {"gravity_peak_force.png",
       "Initial peak cutting resistance against gravity, both environments with their linear fits "
       "(paper Fig. 14)."},
      {"gravity_analytic.png",
       "Initial peak cutting resistance against gravity (points: mean over seeds, sd bars) beside "
       "the fundamental earthmoving equation for the study's blade and depth (lines: the project's "
       "calibrated envelope, solid; the paper's, dashed; pale: the project's envelope on a curved failure "
       "surface, the lower-bound stress field of Lancellotta 2002, where it reaches the blade's lean), both "
       "environments."},
      {"gravity_peak_moment.png",
       "Bending moment at the initial peak against gravity, with linear fits (paper Fig. 19)."},
      {"gravity_energy.png",
       "Energy at the study's evaluation displacement against gravity, with linear fits (paper "
       "Fig. 22)."},
      {"vdw_share.png",
       "Share of van der Waals attraction, (X_lunar - X_terrestrial) / X_lunar, in peak force, "
       "peak moment and energy (paper Figs. 15, 20, 23)."},
      {"vdw_increment.png",
       "What van der Waals attraction adds, X_lunar - X_terrestrial seed by seed, to the initial peak force, "
       "the peak moment and the energy against gravity (points: mean over the paired seeds, sd bars), the force "
       "beside the earthmoving equation's increment (lines: the project's calibrated envelopes, solid; the "
       "paper's Table 3, dashed; pale: the project's envelopes on a curved failure surface) (paper Figs. 15, "
       "20, 23)."},
      {"coordination.png", "Final coordination number against gravity (paper Fig. 16)."},
      {"affected_zone.png",
       "The cut's affected zone and heap against gravity, both environments (mean over seeds, sd bars): the "
       "disks moving faster than cutting.affected_speed_ratio x the blade speed at the end of the cut, their "
       "mean speed over the blade's, and the heap's front slope (paper Figs. 9 and 12)."},
      {"initial_stress.png",
       "Initial stress of the consolidated ground: sigma_v, sigma_h and K0 against depth (paper "
       "Fig. 7 / Table 2)."},
      {"heap.png", "Surface profile (heap) at the end of the cut, every gravity (paper Fig. 9)."},
      {"fields_displacement.png",
       "Displacement since the cut began, at 1/6, 1 and 5 g in both environments, same blade "
       "displacement (paper Fig. 10)."},
      {"fields_void_ratio.png",
       "Void ratio maps with the e = 0.21 contour, same runs and blade displacement (paper Fig. "
       "11)."},
      {"fields_velocity.png",
       "Velocity / blade speed in five bands, same runs and blade displacement (paper Fig. 12)."},
      {"biaxial_stress_strain.png",
       "Biaxial compression: deviator stress q = sigma_1 - sigma_3 (top) and volumetric strain "
       "(bottom; compression positive, dilation negative) against axial strain, a line per run "
       "coloured by the confining stress sigma_3, a column per environment (and per value of any "
       "other swept parameter). The paper's tests show strong strain softening after the peak in "
       "both environments."},
      {"biaxial_envelope.png",
       "Peak states of the biaxial tests in the s-t plane, s = (sigma_1 + sigma_3) / 2 and "
       "t = (sigma_1 - sigma_3) / 2, with the fitted Mohr-Coulomb envelopes t = s sin(phi) + "
       "c cos(phi) (mohr_coulomb.csv; phi and c in the legend) and the paper's, dashed "
       "(terrestrial phi = 38.8 deg, c = 0; lunar phi = 42.6 deg, c = 0.2 kPa)."},
      {"repose_damping.png",
       "Angle of repose against the viscous damping ratio, a series per gravity and environment "
       "(mean of the settled seeds, bars +/- 1 sd; thin tinted lines: each seed, one packing); "
       "runs that had not settled are crosses, kept out of the means, and runs whose face stood "
       "(no slope formed, so no angle) squares on the floor. The paper's 31.25 deg at "
       "xi = 0.4 (diamond) and the TJ-1 simulant's experimental range, 30-33 deg (dashed)."},
      {"repose_froude.png",
       "Angle of repose against the gate's Froude number v / sqrt(g H), a series per gravity and "
       "environment (mean of the settled seeds, bars +/- 1 sd; thin tinted lines: each seed; "
       "crosses: runs that had not settled; squares on the floor: runs whose face stood, no slope "
       "formed), with the paper's 31.25 deg at xi = 0.4 (it gives no "
       "gate speed) and the TJ-1 simulant's experimental range, 30-33 deg (dashed)."},
      {"repose_gravity.png",
       "Angle of repose against gravity at the study's one damping ratio (mean of the settled "
       "seeds, bars +/- 1 sd; thin tinted lines: each seed; crosses: runs that had not settled; "
       "squares on the floor: runs whose face stood, no slope formed, so no angle), "
       "with the paper's 31.25 deg at xi = 0.4, which it found not to depend on gravity, and the "
       "TJ-1 simulant's experimental range, 30-33 deg (dashed)."},
      {"repose_choices.png",
       "Angle of repose against a model choice (the x axis names it, and a word-valued choice's "
       "values) at the study's one gravity and damping, a series per value of the other choices "
       "(mean of the settled seeds, bars +/- 1 sd; thin tinted lines: each seed, whose packing the "
       "choice may change; crosses: runs that had not settled; squares on the floor: runs whose "
       "face stood, no slope formed), with the paper's 31.25 deg at "
       "xi = 0.4 and the TJ-1 simulant's experimental range, 30-33 deg (dashed)."},
  };
  return c;
}

std::string captionOf(const std::string& name) {
  for (const auto& f : catalogue())
    if (f.name == name) return f.caption;
  return "";
}

bool isLunar(const std::string& env) {
  return env == "lunar";
}

std::string gLegend(double g) {
  return "g = " + gravityLabel(g);
}

// Says what the error bars are, where there are any.
std::string seedNote(const StudyData& s) {
  return s.seeds.size() > 1 ? fmt::format(" (mean, bars +/- 1 sd over {} seeds)", s.seeds.size())
                            : "";
}

// Series of one run read from CSV; NaN-filled when the file or column is missing.
std::vector<double> column(const Columns& c, const std::string& name) {
  auto it = c.find(name);
  return it == c.end() ? std::vector<double>{} : it->second;
}

struct Evolution {
  std::string column, title, ylabel;
  double scale;
  std::string file;
};

// Error bars at about ten places along a curve (every point would hide it).
std::vector<double> sparseErrors(const std::vector<double>& sd) {
  std::vector<double> e(sd.size(), 0.0);
  if (sd.empty()) return e;
  const std::size_t step = std::max<std::size_t>(1, sd.size() / 10);
  for (std::size_t i = step / 2; i < sd.size(); i += step) e[i] = sd[i];
  return e;
}

// One y scale across panels, so they compare at a glance; from 0 when the values are positive.
void shareYScale(std::vector<ChartPanel>& panels) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : panels)
    for (const auto& ps : p.series)
      for (double v : ps.y)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) return;
  for (auto& p : panels) {
    p.fixed_y = true;
    p.y_min = std::min(0.0, lo - 0.03 * (hi - lo));
    p.y_max = hi + 0.05 * (hi - lo);
  }
}

void save(const std::string& out_dir, const std::string& name, const RgbImage& im,
          std::vector<FigureFile>& written) {
  writePng((fs::path(out_dir) / name).string(), im);
  written.push_back({name, captionOf(name)});
  spdlog::info("figure {} ({}x{})", name, im.width, im.height);
}

void evolutionFigures(const StudyData& s, const std::string& out, const FigureOptions& o,
                      std::vector<FigureFile>& written) {
  const std::vector<Evolution> quantities{
      {"fx_smooth_N_per_m", "cutting resistance", "F_x (N/m)", 1.0, "evolution_force.png"},
      {"moment_tip_smooth_Nm_per_m", "bending moment about the tip", "M (N m/m)", 1.0,
       "evolution_moment.png"},
      {"moment_arm_smooth_m", "moment arm M / F_x", "moment arm (mm)", 1e3,
       "evolution_moment_arm.png"},
      {"energy_J_per_m", "energy", "W (J/m)", 1.0, "evolution_energy.png"}};
  // Read each run's series once.
  std::map<std::string, Columns> series;
  for (const auto& r : s.runs) {
    const fs::path p = fs::path(r.dir) / "series.csv";
    if (fs::exists(p)) series[r.id] = readColumns(p.string());
  }
  if (series.empty()) {
    spdlog::warn("figures: no series.csv in the runs; evolution figures skipped");
    return;
  }
  for (const auto& q : quantities) {
    std::vector<ChartPanel> panels;
    for (const auto& env : s.environments) {
      ChartPanel p;
      p.title = fmt::format("{}: {}{}", env, q.title, seedNote(s));
      p.xlabel = "blade displacement (mm)";
      p.ylabel = q.ylabel;
      const int ng = static_cast<int>(s.gravities.size());
      for (int gi = 0; gi < ng; ++gi) {
        const double g = s.gravities[gi];
        std::vector<double> x;
        std::vector<std::vector<double>> ys;
        for (const StudyRun* r : s.select(env, g)) {
          auto it = series.find(r->id);
          if (it == series.end()) continue;
          const auto d = column(it->second, "displacement_m");
          const auto y = column(it->second, q.column);
          if (d.empty() || y.empty()) continue;
          if (x.empty()) x = d;
          std::vector<double> yi(x.size());
          for (std::size_t i = 0; i < x.size(); ++i) yi[i] = q.scale * tables::interpolateAt(d, y, x[i]);
          ys.push_back(std::move(yi));
        }
        if (ys.empty()) continue;
        PlotSeries ps;
        ps.label = gLegend(g);
        ps.colour = seriesColour(gi, ng);
        for (double& v : x) v *= 1e3;
        ps.x = x;
        std::vector<double> sd;
        meanOverSeries(ys, ps.y, sd);
        if (ys.size() > 1) ps.yerr = sparseErrors(sd);
        p.series.push_back(std::move(ps));
      }
      if (!p.series.empty()) panels.push_back(std::move(p));
    }
    if (panels.empty()) continue;
    shareYScale(panels);  // both environments
    save(out, q.file, drawCharts(panels, o.panel_width, o.panel_height, 2), written);
  }
}

// Fit y = a g + b per environment: fits.csv when it has the quantity, else least squares here.
tables::LinearFit fitFor(const StudyData& s, const std::string& env, const std::string& quantity) {
  if (s.fits) {
    const auto& h = s.fits->header;
    auto idx = [&](const char* n) { return std::find(h.begin(), h.end(), n) - h.begin(); };
    const auto ie = idx("environment"), iq = idx("quantity"), ia = idx("slope"),
               ib = idx("intercept"), ir = idx("r2"), in = idx("n");
    if (in < static_cast<long>(h.size()))
      for (const auto& row : s.fits->rows)
        if (row[ie] == env && row[iq] == quantity) {
          tables::LinearFit f;
          f.slope = std::stod(row[ia]);
          f.intercept = std::stod(row[ib]);
          f.r2 = std::stod(row[ir]);
          f.n = static_cast<std::size_t>(std::stod(row[in]));
          return f;
        }
  }
  std::vector<double> x, y;
  for (const auto& r : s.runs)
    if (r.environment == env && std::isfinite(r.number(quantity))) {
      x.push_back(r.gravity);
      y.push_back(r.number(quantity));
    }
  if (x.size() < 2) return {};
  return tables::linearFit(x, y);
}

// A point at the mean with its sd bar; none where there were no values.
void addMean(PlotSeries& ps, double x, const Stat& st) {
  if (st.n == 0) return;
  ps.x.push_back(x);
  ps.y.push_back(st.mean);
  ps.yerr.push_back(st.sd);
}

// No bars at all where no point has a spread (a single seed).
void dropEmptyBars(PlotSeries& ps) {
  if (std::none_of(ps.yerr.begin(), ps.yerr.end(), [](double e) { return e > 0; })) ps.yerr.clear();
}

// Per environment: points (mean over seeds, sd bars) and, when `fit`, the fitted line.
ChartPanel gravityPanel(const StudyData& s, const std::string& column, const std::string& title,
                        const std::string& ylabel, bool fit) {
  ChartPanel p;
  p.title = title;
  p.xlabel = "gravity (multiples of 9.8 m/s^2)";
  p.ylabel = ylabel;
  const double gmax = s.gravities.empty() ? 1.0 : s.gravities.back();
  for (const auto& env : s.environments) {
    PlotSeries pts;
    pts.label = env;
    pts.colour = environmentColour(env);
    pts.line = !fit;
    pts.markers = true;
    pts.dashed = false;
    for (double g : s.gravities) addMean(pts, g, seedStat(s, env, g, column));
    dropEmptyBars(pts);
    if (pts.x.empty()) continue;
    p.series.push_back(pts);
    if (fit) {
      const tables::LinearFit f = fitFor(s, env, column);
      if (f.n >= 2) {
        PlotSeries line;
        line.label = fmt::format("{} fit: {:.4g} g {} {:.3g} (R^2 {:.3f})", env, f.slope,
                                 f.intercept < 0 ? "-" : "+", std::abs(f.intercept), f.r2);
        line.colour = environmentColour(env);
        line.dashed = isLunar(env);
        line.width = 1.5;
        line.x = {0.0, gmax * 1.02};
        line.y = {f.intercept, f.intercept + f.slope * gmax * 1.02};
        p.series.push_back(line);
      }
    }
  }
  p.fixed_x = true;
  p.x_min = 0;
  p.x_max = gmax * 1.05;
  return p;
}

void gravityFigures(const StudyData& s, const std::string& out, const FigureOptions& o,
                    std::vector<FigureFile>& written) {
  if (s.gravities.size() < 2) {
    spdlog::warn("figures: fewer than two gravities; the figures against gravity are skipped");
    return;
  }
  double energy_at = kNaN;
  if (!s.runs.empty()) energy_at = s.runs.front().parameter("cutting.energy_at", kNaN);
  const std::string energy_title =
      std::isfinite(energy_at) ? fmt::format("energy at s = {:.4g} m", energy_at) : "energy";
  struct G {
    const char* column;
    std::string title, ylabel, file;
  };
  for (const auto& q :
       std::vector<G>{{"peak_force_N_per_m", "initial peak cutting resistance", "peak F_x (N/m)",
                       "gravity_peak_force.png"},
                      {"peak_moment_Nm_per_m", "bending moment at the peak", "M (N m/m)",
                       "gravity_peak_moment.png"},
                      {"energy_J_per_m", energy_title, "W (J/m)", "gravity_energy.png"}}) {
    ChartPanel p = gravityPanel(s, q.column, q.title + seedNote(s), q.ylabel, true);
    if (p.series.empty()) continue;
    save(out, q.file, drawCharts({p}, o.panel_width, o.panel_height, 1), written);
  }
  if (!s.runs.empty()) {
    // The DEM's peaks beside the earthmoving equation, for the first run's blade and depth.
    ChartPanel a;
    a.title = "initial peak beside the earthmoving equation" + seedNote(s);
    a.xlabel = "gravity (multiples of 9.8 m/s^2)";
    a.ylabel = "peak F_x (N/m)";
    const StudyRun& r0 = s.runs.front();
    const double gmax = s.gravities.back();
    const auto ours = tables::projectEnvelopes(), paper = paperEnvelopes(o.reference_dir);
    for (const auto& env : s.environments) {
      PlotSeries pts;
      pts.label = env + " DEM";
      pts.colour = environmentColour(env);
      pts.line = false;
      pts.markers = true;
      for (double g : s.gravities) addMean(pts, g, seedStat(s, env, g, "peak_force_N_per_m"));
      dropEmptyBars(pts);
      if (pts.x.empty()) continue;
      a.series.push_back(pts);
      using tables::FailureSurface;
      for (const auto& [envelopes, which, dashed, surface] :
           {std::tuple{&ours, "equation, our envelope", false, FailureSurface::planar_wedge},
            std::tuple{&paper, "equation, paper's envelope", true, FailureSurface::planar_wedge},
            std::tuple{&ours, "curved failure (lower bound), our envelope", false, FailureSurface::lower_bound}}) {
        const auto it = envelopes->find(env);
        if (it == envelopes->end()) continue;
        const bool curved = surface == FailureSurface::lower_bound;
        PlotSeries line;
        line.label = fmt::format("{} {} (phi {:.1f}, c {:.2g} kPa)", env, which, it->second.phi_deg, it->second.c_kPa);
        line.colour = curved ? lighter(environmentColour(env)) : environmentColour(env);
        line.dashed = dashed;
        line.width = curved ? 2.5 : 1.5;
        for (int k = 0; k <= 40; ++k) {
          const double g = gmax * 1.02 * k / 40.0;
          line.x.push_back(g);
          line.y.push_back(predictedCutFor(it->second, r0, g, kNaN, surface).horizontal);
        }
        if (std::isfinite(line.y.front())) a.series.push_back(line);
      }
    }
    a.fixed_x = true;
    a.x_min = 0;
    a.x_max = gmax * 1.05;
    if (!a.series.empty()) save(out, "gravity_analytic.png", drawCharts({a}, o.panel_width, o.panel_height, 1), written);
  }
  ChartPanel z = gravityPanel(s, "coordination_number", "final coordination number" + seedNote(s),
                              "coordination number Z", false);
  if (!z.series.empty())
    save(out, "coordination.png", drawCharts({z}, o.panel_width, o.panel_height, 1), written);
  // The affected zone (paper Fig. 12: larger at low g and without vdW, faster at high g and with
  // it) and the heap's slope (Fig. 9: steeper at low g). The mean speed is read over the blade's.
  const double v = s.runs.empty() ? kNaN : s.runs.front().parameter("cutting.speed", kNaN);
  std::vector<ChartPanel> zone;
  zone.push_back(gravityPanel(s, "affected_particles", "affected disks at the end" + seedNote(s), "disks", false));
  ChartPanel speed = gravityPanel(s, "affected_mean_velocity_m_per_s", "their mean speed" + seedNote(s),
                                  std::isfinite(v) ? "speed / blade speed" : "speed (m/s)", false);
  if (std::isfinite(v))
    for (auto& ps : speed.series) {
      for (double& y : ps.y) y /= v;
      for (double& e : ps.yerr) e /= v;
    }
  zone.push_back(speed);
  zone.push_back(gravityPanel(s, "heap_front_slope_deg", "heap front slope" + seedNote(s), "slope (deg)", false));
  std::erase_if(zone, [](const ChartPanel& p) { return p.series.empty(); });
  if (!zone.empty())
    save(out, "affected_zone.png", drawCharts(zone, o.panel_width * 3 / 4, o.panel_height, static_cast<int>(zone.size())),
         written);
}

void vdwFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
               std::vector<FigureFile>& written) {
  if (!s.vdw) {
    spdlog::warn("figures: no vdw_fraction.csv; the vdW share figure is skipped");
    return;
  }
  const auto& h = s.vdw->header;
  auto idx = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), n) - h.begin());
  };
  const std::size_t ig = idx("gravity"), is = idx("seed");
  if (ig >= h.size() || is >= h.size()) return;
  std::vector<ChartPanel> panels;
  int qi = 0;
  for (const auto& [col, title] : std::vector<std::pair<std::string, std::string>>{
           {"force_fraction", "vdW share of the peak force"},
           {"moment_fraction", "vdW share of the peak moment"},
           {"energy_fraction", "vdW share of the energy"}}) {
    const std::size_t ic = idx(col);
    if (ic >= h.size()) continue;
    ChartPanel p;
    p.title = title;
    p.xlabel = "gravity (multiples of 9.8 m/s^2)";
    p.ylabel = "share (%)";
    p.bars = true;
    p.legend = false;
    p.zero_line = true;
    PlotSeries b;
    b.colour = viridis(0.2 + 0.3 * qi++);
    bool any_sd = false;
    for (std::size_t gi = 0; gi < s.gravities.size(); ++gi) {
      double mean = kNaN, sd = 0;
      for (const auto& row : s.vdw->rows) {
        if (std::abs(std::stod(row[ig]) - s.gravities[gi]) > 1e-9) continue;
        if (row[is] == "mean") mean = 100 * std::stod(row[ic]);
        if (row[is] == "sd") sd = 100 * std::stod(row[ic]);
      }
      if (!std::isfinite(mean)) continue;
      b.x.push_back(static_cast<double>(gi));
      b.y.push_back(mean);
      b.yerr.push_back(s.seeds.size() > 1 ? sd : 0);
      any_sd = any_sd || (s.seeds.size() > 1 && sd > 0);
      p.ticks.push_back(static_cast<double>(gi));
      p.tick_labels.push_back(gravityLabel(s.gravities[gi]));
    }
    if (!any_sd) b.yerr.clear();
    if (b.x.empty()) continue;
    p.fixed_x = true;
    p.x_min = -0.6;
    p.x_max = s.gravities.size() - 0.4;
    p.series.push_back(b);
    panels.push_back(p);
  }
  if (!panels.empty())
    save(out, "vdw_share.png", drawCharts(panels, o.panel_width * 3 / 4, o.panel_height, 3),
         written);
}

// lunar - terrestrial against gravity, seed-paired, as the paper draws its "additional" force,
// moment and energy; the force with the equation's increment beside it.
void vdwIncrementFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                        std::vector<FigureFile>& written) {
  if (s.gravities.size() < 2 || s.runs.empty()) return;
  const double gmax = s.gravities.back();
  double energy_at = s.runs.front().parameter("cutting.energy_at", kNaN);
  std::vector<ChartPanel> panels;
  for (const auto& [column, title, ylabel] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"peak_force_N_per_m", "added to the initial peak force", "lunar - terrestrial F_x (N/m)"},
           {"peak_moment_Nm_per_m", "added to the peak moment", "lunar - terrestrial M (N m/m)"},
           {"energy_J_per_m",
            std::isfinite(energy_at) ? fmt::format("added to W at s = {:.4g} m", energy_at) : "added to W",
            "lunar - terrestrial W (J/m)"}}) {
    ChartPanel p;
    p.title = title + seedNote(s);
    p.xlabel = "gravity (multiples of 9.8 m/s^2)";
    p.ylabel = ylabel;
    p.zero_line = true;
    PlotSeries pts;
    pts.label = "DEM";
    pts.colour = environmentColour("lunar");
    pts.markers = true;
    for (double g : s.gravities) {
      const std::vector<double> d = pairedIncrements(s, g, column);
      if (d.empty()) continue;
      const tables::MeanSpread m = tables::meanSpread(d);
      addMean(pts, g, Stat{m.mean, m.sd, m.n});
    }
    dropEmptyBars(pts);
    if (pts.x.size() < 2) continue;
    p.series.push_back(pts);
    if (column == "peak_force_N_per_m") {
      const auto ours = tables::projectEnvelopes(), paper = paperEnvelopes(o.reference_dir);
      const CutInputs in = cutInputsOf(s.runs.front());
      using tables::FailureSurface;
      for (const auto& [envelopes, which, dashed, surface] :
           {std::tuple{&ours, "equation, our envelopes", false, FailureSurface::planar_wedge},
            std::tuple{&paper, "equation, paper's Table 3", true, FailureSurface::planar_wedge},
            std::tuple{&ours, "curved failure (lower bound), our envelopes", false, FailureSurface::lower_bound}}) {
        if (!envelopes->count("terrestrial") || !envelopes->count("lunar")) continue;
        PlotSeries line;
        line.label = which;
        line.colour = surface == FailureSurface::lower_bound ? lighter(environmentColour("lunar"))
                                                             : environmentColour("lunar");
        line.dashed = dashed;
        line.width = surface == FailureSurface::lower_bound ? 2.5 : 1.5;
        for (int k = 0; k <= 40; ++k) {
          const double g = gmax * 1.02 * k / 40.0;
          line.x.push_back(g);
          line.y.push_back(tables::predictedIncrement(envelopes->at("terrestrial"), envelopes->at("lunar"), in.density,
                                                      g, in.void_ratio, in.depth, in.attack_deg, in.blade_mu, surface)
                               .increment);
        }
        if (std::isfinite(line.y.front())) p.series.push_back(line);
      }
    }
    p.fixed_x = true;
    p.x_min = 0;
    p.x_max = gmax * 1.05;
    panels.push_back(p);
  }
  if (!panels.empty())
    save(out, "vdw_increment.png", drawCharts(panels, o.panel_width * 3 / 4, o.panel_height, 3), written);
}

void stressFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                  std::vector<FigureFile>& written) {
  struct Q {
    const char* column;
    const char* title;
    const char* xlabel;
  };
  const std::vector<Q> qs{{"sigma_v_kPa", "vertical stress", "sigma_v (kPa)"},
                          {"sigma_h_kPa", "horizontal stress", "sigma_h (kPa)"},
                          {"k0", "K0 = sigma_h / sigma_v", "K0"}};
  std::vector<ChartPanel> panels(qs.size());
  double zmax = 0;
  const int ng = static_cast<int>(s.gravities.size());
  for (std::size_t k = 0; k < qs.size(); ++k) {
    panels[k].title = qs[k].title;
    panels[k].xlabel = qs[k].xlabel;
    panels[k].ylabel = "depth below the surface (m)";
    panels[k].legend_right = true;  // shallow and stressed: the top right stays empty
  }
  for (const auto& env : s.environments)
    for (int gi = 0; gi < ng; ++gi) {
      std::vector<Columns> profiles;
      for (const StudyRun* r : s.select(env, s.gravities[gi])) {
        const fs::path p =
            fs::path(s.cacheDir()) / ("consolidated-" + r->consolidated) / "profile.csv";
        if (!r->consolidated.empty() && fs::exists(p)) profiles.push_back(readColumns(p.string()));
      }
      if (profiles.empty()) continue;
      const auto depth = column(profiles.front(), "depth_m");
      for (std::size_t k = 0; k < qs.size(); ++k) {
        std::vector<std::vector<double>> v;
        for (const auto& pr : profiles) {
          auto c = column(pr, qs[k].column);
          if (c.size() == depth.size()) v.push_back(c);
        }
        if (v.empty()) continue;
        // Plotted as (value, depth): the depth axis runs downwards.
        PlotSeries ps;
        ps.label = k == 0 ? fmt::format("{}, {}", env, gLegend(s.gravities[gi])) : "";
        ps.colour = seriesColour(gi, ng);
        ps.dashed = isLunar(env);
        ps.markers = true;
        ps.width = 1.5;
        std::vector<double> sd;
        meanOverSeries(v, ps.x, sd);
        ps.y = depth;
        for (double z : depth) zmax = std::max(zmax, z);
        panels[k].series.push_back(ps);
      }
    }
  if (panels.front().series.empty()) {
    spdlog::warn("figures: no consolidation profiles in {}; initial stress skipped", s.cacheDir());
    return;
  }
  for (auto& p : panels) {
    p.fixed_y = true;
    p.y_min = zmax * 1.05;
    p.y_max = 0;
  }
  save(out, "initial_stress.png",
       drawCharts(panels, o.panel_width * 3 / 4, o.panel_height * 5 / 4, 3), written);
}

void heapFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                std::vector<FigureFile>& written) {
  std::vector<ChartPanel> panels;
  const int ng = static_cast<int>(s.gravities.size());
  for (const auto& env : s.environments) {
    ChartPanel p;
    p.title = env + ": surface after the cut";
    p.xlabel = "x (mm)";
    p.ylabel = "surface height (mm)";
    p.legend_right = true;  // the heap is near the blade, on the left
    for (int gi = 0; gi < ng; ++gi) {
      std::vector<std::vector<double>> ys;
      std::vector<double> x;
      for (const StudyRun* r : s.select(env, s.gravities[gi])) {
        const fs::path hp = fs::path(r->dir) / "heap.csv";
        if (!fs::exists(hp)) continue;
        const Columns c = readColumns(hp.string());
        auto xs = column(c, "x_m"), ys1 = column(c, "surface_m");
        if (xs.empty() || ys1.size() != xs.size()) continue;
        if (x.empty()) x = xs;
        if (xs.size() == x.size()) ys.push_back(ys1);
      }
      if (ys.empty()) continue;
      PlotSeries ps;
      ps.label = gLegend(s.gravities[gi]);
      ps.colour = seriesColour(gi, ng);
      ps.markers = true;
      for (double v : x) ps.x.push_back(1e3 * v);
      std::vector<double> m, sd;
      meanOverSeries(ys, m, sd);
      for (double v : m) ps.y.push_back(1e3 * v);
      if (ys.size() > 1) {
        for (double v : sd) ps.yerr.push_back(1e3 * v);
      }
      p.series.push_back(ps);
    }
    if (!p.series.empty()) panels.push_back(p);
  }
  if (panels.empty()) {
    spdlog::warn("figures: no heap.csv in the runs; heap figure skipped");
    return;
  }
  save(out, "heap.png", drawCharts(panels, o.panel_width, o.panel_height, 2), written);
}

// The gravities of Figs. 10-12 (1/6, 1, 5 g), or the nearest the study has.
std::vector<double> fieldGravities(const StudyData& s) {
  std::vector<double> out;
  for (double want : {1.0 / 6.0, 1.0, 5.0}) {
    double best = kNaN;
    for (double g : s.gravities)
      if (!std::isfinite(best) || std::abs(std::log(g / want)) < std::abs(std::log(best / want)))
        best = g;
    if (std::isfinite(best) && std::find(out.begin(), out.end(), best) == out.end())
      out.push_back(best);
  }
  return out;
}

fs::path snapshotCollection(const StudyRun& r) { return fs::path(r.dir) / "snapshots" / "particles.pvd"; }
bool keptSnapshots(const StudyRun& r) { return !r.dir.empty() && fs::exists(snapshotCollection(r)); }

void fieldFigures(const StudyData& s, const std::string& out, const FigureOptions& o,
                  std::vector<FigureFile>& written) {
  const std::vector<double> gs = fieldGravities(s);
  // Snapshot of each tile (fieldMapRuns), at the displacement all runs share nearest to the
  // energy point.
  struct Tile {
    const StudyRun* run;
    std::vector<std::pair<double, std::string>> snaps;
  };
  std::vector<Tile> tiles;
  for (double g : gs)
    for (const StudyRun* r : fieldMapRuns(s, g)) tiles.push_back({r, readCollection(snapshotCollection(*r).string())});
  if (tiles.empty()) {
    spdlog::warn("figures: no snapshots; field maps skipped");
    return;
  }
  const double target = tiles.front().run->parameter("cutting.energy_at", 1e9);
  double chosen = kNaN;  // the snapshot displacement of the first tile nearest the target
  for (const auto& [key, file] : tiles.front().snaps)
    if (!std::isfinite(chosen) || std::abs(key - target) < std::abs(chosen - target)) chosen = key;
  std::vector<SnapshotFiles> files;
  for (const auto& t : tiles) {
    std::string best;
    double bd = std::numeric_limits<double>::infinity();
    for (const auto& [key, file] : t.snaps)
      if (std::abs(key - chosen) < bd) bd = std::abs(key - chosen), best = file;
    if (!best.empty() && fs::exists(best)) files.push_back(locateSnapshot(best));
  }
  if (files.empty()) return;
  const int columns = static_cast<int>(std::max<std::size_t>(1, s.environments.size()));
  for (Field f : {Field::displacement, Field::void_ratio, Field::velocity}) {
    RenderOptions ro;
    ro.field = f;
    ro.width = o.tile_width;
    ro.height = o.tile_height;
    if (f == Field::displacement) {
      // One colour scale across the tiles.
      double hi = 0;
      for (const auto& sf : files) {
        double l, h;
        fieldDataRange(sf, f, l, h);
        hi = std::max(hi, h);
      }
      ro.has_range = true;
      ro.lo = 0;
      ro.hi = hi > 0 ? hi : 1;  // already in the bar's units (mm)
    }
    if (f == Field::void_ratio) {
      ro.contour = true;
      ro.contour_value = 0.21;
    }
    std::vector<RgbImage> images;
    try {
      for (const auto& sf : files) images.push_back(renderSnapshot(sf, ro));
    } catch (const std::exception& e) {
      spdlog::warn("figures: {} maps skipped: {}", fieldName(f), e.what());
      continue;
    }
    save(out, "fields_" + fieldName(f) + ".png", tileImages(images, columns), written);
  }
}

// ---- Calibration studies: biaxial compression and angle of repose ----

const Rgb kExperimentColour{0.45, 0.45, 0.45};  // measured ranges: grey, under our colours

// A group a colour: the environment's where each group is one environment, else viridis.
Rgb groupColour(const std::vector<RunGroup>& groups, std::size_t i) {
  std::vector<std::string> envs;
  for (const auto& g : groups)
    if (std::find(envs.begin(), envs.end(), g.environment) == envs.end())
      envs.push_back(g.environment);
  if (envs.size() == groups.size()) return environmentColour(groups[i].environment);
  return seriesColour(static_cast<int>(i), static_cast<int>(groups.size()));
}

std::vector<double> percent(std::vector<double> v) {
  for (double& x : v) x *= 100;
  return v;
}

void biaxialStressStrainFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                               std::vector<FigureFile>& written) {
  std::vector<double> sigma3;  // each confining stress its colour
  for (const auto& r : s.runs)
    if (std::isfinite(r.number("confining_kPa"))) sigma3.push_back(r.number("confining_kPa"));
  std::sort(sigma3.begin(), sigma3.end());
  sigma3.erase(std::unique(sigma3.begin(), sigma3.end()), sigma3.end());
  const std::string seeds = s.seeds.size() > 1 ? " (a line per seed)" : "";
  std::vector<ChartPanel> deviator, volumetric;
  for (const RunGroup& g : groupRuns(s, {kConfiningAxis}, false)) {
    ChartPanel q, ev;
    q.title = fmt::format("{}: deviator stress{}", g.label, seeds);
    ev.title = fmt::format("{}: volumetric strain", g.label);
    q.xlabel = ev.xlabel = "axial strain (%)";
    q.ylabel = "q = sigma_1 - sigma_3 (kPa)";
    ev.ylabel = "volumetric strain (%; + compression, - dilation)";
    q.legend_right = true;  // the curves soften after an early peak
    ev.legend = false;      // the same lines as above
    ev.zero_line = true;
    auto runs = g.runs;
    std::stable_sort(runs.begin(), runs.end(), [](const StudyRun* a, const StudyRun* b) {
      return a->number("confining_kPa") < b->number("confining_kPa");
    });
    std::vector<double> labelled;
    for (const StudyRun* r : runs) {
      const fs::path p = fs::path(r->dir) / "series.csv";
      if (!fs::exists(p)) continue;
      const Columns c = readColumns(p.string());
      const auto strain = column(c, "axial_strain");
      if (strain.empty()) continue;
      const double s3 = r->number("confining_kPa");
      const auto k = std::lower_bound(sigma3.begin(), sigma3.end(), s3) - sigma3.begin();
      PlotSeries line;
      line.colour = seriesColour(static_cast<int>(k), static_cast<int>(sigma3.size()));
      line.width = 1.5;
      if (std::find(labelled.begin(), labelled.end(), s3) == labelled.end()) {
        line.label = fmt::format("sigma_3 = {:g} kPa", s3);
        labelled.push_back(s3);
      }
      line.x = percent(strain);
      line.y = column(c, "deviator_kPa");
      q.series.push_back(line);
      line.y = percent(column(c, "volumetric_strain"));
      ev.series.push_back(line);
    }
    if (q.series.empty()) continue;
    deviator.push_back(std::move(q));
    volumetric.push_back(std::move(ev));
  }
  if (deviator.empty()) {
    spdlog::warn("figures: no series.csv in the biaxial runs; stress-strain figure skipped");
    return;
  }
  shareYScale(deviator);
  shareYScale(volumetric);
  // A row of deviators above its row of volumetric strains, at most four groups wide (the
  // choices study has eight), in whole rows.
  std::size_t columns = deviator.size();
  if (columns > 4) {
    columns = 4;
    while (deviator.size() % columns != 0) --columns;
  }
  std::vector<ChartPanel> panels;
  for (std::size_t first = 0; first < deviator.size(); first += columns) {
    panels.insert(panels.end(), deviator.begin() + first, deviator.begin() + first + columns);
    panels.insert(panels.end(), volumetric.begin() + first, volumetric.begin() + first + columns);
  }
  save(out, "biaxial_stress_strain.png",
       drawCharts(panels, o.panel_width, o.panel_height, static_cast<int>(columns)), written);
}

// The peak of a biaxial run in the s-t plane (kPa), with sigma_1 = sigma_3 + peak deviator.
std::pair<double, double> peakState(const StudyRun& r) {
  const double s3 = r.number("confining_kPa"), q = r.number("peak_deviator_kPa");
  return {s3 + 0.5 * q, 0.5 * q};
}

// t = s sin(phi) + c cos(phi), for s from 0 to s_max.
PlotSeries envelopeLine(double phi_deg, double cohesion_kPa, double s_max) {
  const double phi = phi_deg * std::numbers::pi / 180.0;
  PlotSeries e;
  e.x = {0.0, s_max};
  e.y = {cohesion_kPa * std::cos(phi), s_max * std::sin(phi) + cohesion_kPa * std::cos(phi)};
  e.width = 1.5;
  return e;
}

// The group's fitted envelope from mohr_coulomb.csv, as a labelled line; no points if none.
PlotSeries fittedEnvelope(const StudyData& s, const RunGroup& g, double s_max) {
  if (!s.mohr_coulomb) return {};
  const auto& h = s.mohr_coulomb->header;
  auto idx = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), n) - h.begin());
  };
  const std::size_t ie = idx("environment"), iphi = idx("friction_angle_deg"),
                    ic = idx("cohesion_kPa"), ir = idx("r2");
  if (std::max({ie, iphi, ic, ir}) >= h.size()) return {};
  for (const auto& row : s.mohr_coulomb->rows) {
    bool match = row[ie] == g.environment;
    for (const auto& [axis, value] : g.axes)
      match = match && idx(axis) < h.size() && row[idx(axis)] == value;
    const double phi = toNumber(row[iphi]), c = toNumber(row[ic]);
    if (!match || !std::isfinite(phi) || !std::isfinite(c)) continue;
    PlotSeries e = envelopeLine(phi, c, s_max);
    e.label = fmt::format("{} fit: phi = {:.1f} deg, c = {:.2g} kPa (R^2 {:.3f})", g.label, phi, c,
                          toNumber(row[ir]));
    return e;
  }
  return {};
}

void biaxialEnvelopeFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                           std::vector<FigureFile>& written) {
  const auto groups = groupRuns(s, {kConfiningAxis}, false);
  ChartPanel p;
  p.title = "peak states and Mohr-Coulomb envelopes";
  p.xlabel = "s = (sigma_1 + sigma_3) / 2 (kPa)";
  p.ylabel = "t = (sigma_1 - sigma_3) / 2 (kPa)";
  double s_max = 0;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    PlotSeries peaks;  // every run its marker: the fit spans seeds and confinements alike
    peaks.label = groups[i].label;
    peaks.colour = groupColour(groups, i);
    peaks.line = false;
    for (const StudyRun* r : groups[i].runs) {
      const auto [ps, pt] = peakState(*r);
      if (!std::isfinite(ps) || !std::isfinite(pt)) continue;
      peaks.x.push_back(ps);
      peaks.y.push_back(pt);
      s_max = std::max(s_max, ps);
    }
    if (!peaks.x.empty()) p.series.push_back(peaks);
  }
  if (p.series.empty()) {
    spdlog::warn("figures: no peak deviator in the biaxial summary; envelope figure skipped");
    return;
  }
  s_max *= 1.05;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    PlotSeries fit = fittedEnvelope(s, groups[i], s_max);
    fit.colour = groupColour(groups, i);
    if (!fit.x.empty()) p.series.push_back(fit);
  }
  const PaperCalibration paper = readPaperCalibration(o.reference_dir);
  for (const auto& env : s.environments) {
    if (env != "terrestrial" && env != "lunar") continue;
    PlotSeries e = envelopeLine(paper.frictionAngle(env), paper.cohesion(env), s_max);
    e.label = fmt::format("paper, {}: phi = {:g} deg, c = {:g} kPa", env, paper.frictionAngle(env),
                          paper.cohesion(env));
    e.colour = paperColour(env);
    e.dashed = true;
    p.series.push_back(e);
  }
  p.fixed_x = true;
  p.x_min = 0;
  p.x_max = s_max;
  save(out, "biaxial_envelope.png", drawCharts({p}, o.panel_width, o.panel_height, 1), written);
}

// Mean and sd over the runs whose angle counts (settled, face not stood) at each x.
PlotSeries settledMeans(const std::vector<const StudyRun*>& runs, const ReposeAxis& axis) {
  std::map<double, std::vector<const StudyRun*>> at;
  for (const StudyRun* r : runs)
    if (angleCounts(*r)) at[axis.at(*r)].push_back(r);
  PlotSeries m;
  m.markers = true;
  for (const auto& [x, rs] : at) addMean(m, x, runStat(rs, "repose_angle_deg"));
  dropEmptyBars(m);
  return m;
}

// A thin line per seed through its settled runs, where a seed has more than one x: each seed is
// one packing, so these show the pairing that the mean hides.
std::vector<PlotSeries> seedLines(const std::vector<const StudyRun*>& runs,
                                  const ReposeAxis& axis) {
  std::map<std::string, std::map<double, double>> by_seed;
  for (const StudyRun* r : runs)
    if (angleCounts(*r)) by_seed[r->seed][axis.at(*r)] = r->number("repose_angle_deg");
  std::vector<PlotSeries> out;
  if (by_seed.size() < 2) return out;  // one seed: its line is the mean's
  for (const auto& [seed, points] : by_seed) {
    if (points.size() < 2) continue;
    PlotSeries line;
    line.width = 1.0;
    for (const auto& [x, y] : points) line.x.push_back(x), line.y.push_back(y);
    out.push_back(std::move(line));
  }
  return out;
}

// Runs kept out of the means but shown, a marker each at their angle: those that had not
// settled (crosses) and those whose face stood (squares; no slope, so no angle: their y, on the
// plot's floor, is set once the panel's range is known).
PlotSeries markedRuns(const std::vector<const StudyRun*>& runs, const ReposeAxis& axis,
                      bool (*marked)(const StudyRun&), PlotSeries::Marker marker) {
  PlotSeries m;
  m.line = false;
  m.marker = marker;
  m.width = 2.5;
  for (const StudyRun* r : runs)
    if (marked(*r)) {
      m.x.push_back(axis.at(*r));
      // A stood face's record may carry an angle fitted to its top's edge: not a y to draw.
      m.y.push_back(faceStood(*r) ? std::numeric_limits<double>::quiet_NaN() : r->number("repose_angle_deg"));
    }
  return m;
}
bool notSettled(const StudyRun& r) { return !settled(r); }

// The paper's angle (a diamond at its damping; otherwise a line, as it found no gravity
// dependence and gives no gate speed) and the TJ-1 experiments' range, over x in [x_min, x_max].
void addReposeReferences(ChartPanel& p, const PaperCalibration& paper, const ReposeAxis& axis,
                         double x_min, double x_max) {
  PlotSeries ours;
  ours.colour = paperColour("terrestrial");
  ours.label = fmt::format("paper: {:g} deg at xi = {:g}", paper.repose_deg, paper.repose_damping);
  if (axis.kind == ReposeAxis::Kind::damping) {
    ours.line = false;
    ours.marker = PlotSeries::Marker::diamond;
    ours.width = 3.5;
    ours.x = {paper.repose_damping};
    ours.y = {paper.repose_deg};
  } else {
    if (axis.kind == ReposeAxis::Kind::gravity) ours.label += ", no gravity dependence";
    if (axis.kind == ReposeAxis::Kind::froude) ours.label += ", gate speed not given";
    ours.width = 1.5;
    ours.x = {x_min, x_max};
    ours.y = {paper.repose_deg, paper.repose_deg};
  }
  p.series.push_back(ours);
  for (double a : {paper.repose_experiment_min_deg, paper.repose_experiment_max_deg}) {
    PlotSeries range;
    if (a == paper.repose_experiment_min_deg)
      range.label = fmt::format("TJ-1 experiments: {:g}-{:g} deg", paper.repose_experiment_min_deg,
                                paper.repose_experiment_max_deg);
    range.colour = kExperimentColour;
    range.dashed = true;
    range.width = 1.0;
    range.x = {x_min, x_max};
    range.y = {a, a};
    p.series.push_back(range);
  }
}

// A y range over every series and its error bars, with room above and below, so that a
// reference line at the extreme does not sit on the frame.
void padYRange(ChartPanel& p, double pad) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& ps : p.series)
    for (std::size_t i = 0; i < ps.y.size(); ++i) {
      const double e = i < ps.yerr.size() && ps.yerr[i] > 0 ? ps.yerr[i] : 0.0;
      if (std::isfinite(ps.y[i])) lo = std::min(lo, ps.y[i] - e), hi = std::max(hi, ps.y[i] + e);
    }
  if (!(hi > lo)) return;
  p.fixed_y = true;
  p.y_min = lo - pad * (hi - lo);
  p.y_max = hi + pad * (hi - lo);
}

// The legend sits in the plot's top-left corner, about 4.5 % of its height an entry: the y range
// grows upwards so that no point is drawn under it.
void reserveLegendRoom(ChartPanel& p) {
  if (!p.fixed_y || !p.legend) return;
  const auto entries = std::count_if(p.series.begin(), p.series.end(), [](const PlotSeries& ps) { return !ps.label.empty(); });
  const double room = std::min(0.45, 0.03 + 0.045 * static_cast<double>(entries));
  p.y_max = p.y_min + (p.y_max - p.y_min) / (1 - room);
}

// Half way from c to white: a seed's line under its group's mean.
Rgb tint(const Rgb& c) {
  return {0.5 + 0.5 * c[0], 0.5 + 0.5 * c[1], 0.5 + 0.5 * c[2]};
}

void reposeFigure(const StudyData& s, const std::string& out, const FigureOptions& o,
                  std::vector<FigureFile>& written) {
  const ReposeAxis axis = reposeAxis(s);
  const ChartPanel p = reposePanel(s, axis, readPaperCalibration(o.reference_dir));
  if (p.series.empty()) {
    spdlog::warn("figures: no repose angle in the summary; repose figure skipped");
    return;
  }
  save(out, axis.file, drawCharts({p}, o.panel_width, o.panel_height, 1), written);
}

}  // namespace

std::vector<const StudyRun*> fieldMapRuns(const StudyData& s, double g) {
  std::vector<std::vector<const StudyRun*>> by_env;
  for (const auto& env : s.environments)
    if (auto runs = s.select(env, g); !runs.empty()) by_env.push_back(std::move(runs));
  // Each environment's first run that kept its snapshots and that `also` accepts.
  const auto first = [&](const std::function<bool(const StudyRun&)>& also) {
    std::vector<const StudyRun*> out;
    for (const auto& runs : by_env) {
      const auto it = std::find_if(runs.begin(), runs.end(), [&](const StudyRun* r) {
        return keptSnapshots(*r) && also(*r);
      });
      if (it != runs.end()) out.push_back(*it);
    }
    return out;
  };
  for (const auto& seed : s.seeds)
    if (auto pair = first([&](const StudyRun& r) { return r.seed == seed; });
        !pair.empty() && pair.size() == by_env.size())
      return pair;
  return first([](const StudyRun&) { return true; });
}

ReposeAxis reposeAxis(const StudyData& s) {
  const std::string damping = dampingAxis(s);
  if (distinctValues(s, damping).size() > 1)
    return {ReposeAxis::Kind::damping, damping, "damping ratio xi", "repose_damping.png", {}};
  if (distinctValues(s, kLiftFroudeAxis).size() > 1)
    return {ReposeAxis::Kind::froude, kLiftFroudeAxis, "gate's Froude number v / sqrt(g H)",
            "repose_froude.png", {}};
  if (s.gravities.size() < 2)
    for (const auto& a : otherAxes(s, {damping, kLiftFroudeAxis})) {
      const auto values = distinctValues(s, a);
      ReposeAxis choice{ReposeAxis::Kind::choice, a, a, "repose_choices.png", {}};
      if (!std::all_of(values.begin(), values.end(), [](const std::string& v) { return std::isfinite(toNumber(v)); }))
        choice.words = values;
      return choice;
    }
  return {ReposeAxis::Kind::gravity, "", "gravity (multiples of 9.8 m/s^2)", "repose_gravity.png", {}};
}

double ReposeAxis::at(const StudyRun& r) const {
  switch (kind) {
    case Kind::damping:
      return slumpDamping(r);
    case Kind::choice:
      if (!words.empty()) {
        const auto it = r.summary.find(column);
        const auto w = it == r.summary.end() ? words.end() : std::find(words.begin(), words.end(), it->second);
        return w == words.end() ? kNaN : static_cast<double>(w - words.begin());
      }
      [[fallthrough]];  // a numeric choice is read from its column, as the Froude number is
    case Kind::froude:
      return r.number(column);
    case Kind::gravity:
      break;
  }
  return r.gravity;
}

ChartPanel reposePanel(const StudyData& s, const ReposeAxis& axis, const PaperCalibration& paper) {
  const bool by_gravity = axis.kind != ReposeAxis::Kind::gravity;
  const auto groups = groupRuns(s, {axis.column}, by_gravity);
  ChartPanel p;
  p.xlabel = axis.label;
  p.ylabel = "angle of repose (deg)";
  double x_max = axis.kind == ReposeAxis::Kind::damping ? paper.repose_damping : 0.0;
  double x_lo = std::numeric_limits<double>::infinity();
  bool seeds_drawn = false;
  std::vector<std::size_t> on_floor;  // the series of stood runs, placed once the y range is set
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Rgb colour = groupColour(groups, i);
    for (PlotSeries& line : seedLines(groups[i].runs, axis)) {
      line.colour = tint(colour);
      // A choice that acts from the specimen or the ground on (kappa, the lever) joins packings of
      // one seed, not one packing.
      if (!seeds_drawn) line.label = axis.kind == ReposeAxis::Kind::choice ? "one seed" : "one seed (one packing)";
      seeds_drawn = true;
      p.series.push_back(std::move(line));
    }
    PlotSeries mean = settledMeans(groups[i].runs, axis);
    PlotSeries loose = markedRuns(groups[i].runs, axis, notSettled, PlotSeries::Marker::cross);
    PlotSeries stood = markedRuns(groups[i].runs, axis, faceStood, PlotSeries::Marker::square);
    mean.label = groups[i].label;
    loose.label = groups[i].label + ": not settled";
    stood.label = groups[i].label + ": face stood, no slope (on the floor)";
    mean.colour = loose.colour = stood.colour = colour;
    for (const PlotSeries* ps : {&mean, &loose, &stood})
      if (!ps->x.empty()) {
        if (ps == &stood) on_floor.push_back(p.series.size());
        x_max = std::max(x_max, *std::max_element(ps->x.begin(), ps->x.end()));
        x_lo = std::min(x_lo, *std::min_element(ps->x.begin(), ps->x.end()));
        p.series.push_back(*ps);
      }
  }
  if (p.series.empty()) return p;
  p.title = fmt::format("angle of repose{}",
                        s.seeds.size() > 1 ? " (mean of the settled seeds, bars +/- 1 sd)" : "");
  // Damping, gravity and the Froude number from 0; a model choice (kappa: 0.5 and 1) spans its
  // values, which 0 would crowd into the right half.
  double x_min = 0;
  if (!axis.words.empty()) {  // words at 0, 1, ..., half a step of room either side
    for (std::size_t i = 0; i < axis.words.size(); ++i) {
      p.ticks.push_back(static_cast<double>(i));
      p.tick_labels.push_back(axis.words[i]);
    }
    x_min = -0.5;
    x_max = static_cast<double>(axis.words.size()) - 0.5;
  } else if (axis.kind == ReposeAxis::Kind::choice) {
    const double pad = 0.1 * (x_max > x_lo ? x_max - x_lo : std::abs(x_max));
    x_min = x_lo - pad;
    x_max += pad;
  } else {
    x_max *= 1.08;
  }
  addReposeReferences(p, paper, axis, x_min, x_max);
  padYRange(p, 0.08);
  reserveLegendRoom(p);
  for (std::size_t k : on_floor) std::fill(p.series[k].y.begin(), p.series[k].y.end(), p.y_min + 0.03 * (p.y_max - p.y_min));
  p.fixed_x = true;
  p.x_min = x_min;
  p.x_max = x_max;
  return p;
}

void meanOverSeries(const std::vector<std::vector<double>>& series, std::vector<double>& mean,
                    std::vector<double>& sd) {
  mean.clear();
  sd.clear();
  if (series.empty()) return;
  const std::size_t n = series.front().size();
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> v;
    for (const auto& s : series)
      if (i < s.size() && std::isfinite(s[i])) v.push_back(s[i]);
    if (v.empty()) {
      mean.push_back(kNaN);
      sd.push_back(kNaN);
      continue;
    }
    const tables::MeanSpread m = tables::meanSpread(v);
    mean.push_back(m.mean);
    sd.push_back(m.sd);
  }
}

namespace {

// Draws one figure (or set); one that fails is skipped with a warning, never an error.
template <typename Draw>
void guarded(const char* what, Draw&& draw) {
  try {
    draw();
  } catch (const std::exception& e) {
    spdlog::warn("figures: {} skipped: {}", what, e.what());
  }
}

}  // namespace

void cuttingFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                    std::vector<FigureFile>& written) {
  guarded("evolution", [&] { evolutionFigures(s, out_dir, o, written); });
  guarded("gravity", [&] { gravityFigures(s, out_dir, o, written); });
  guarded("vdW share", [&] { vdwFigure(s, out_dir, o, written); });
  guarded("vdW increment", [&] { vdwIncrementFigure(s, out_dir, o, written); });
  guarded("initial stress", [&] { stressFigure(s, out_dir, o, written); });
  guarded("heap", [&] { heapFigure(s, out_dir, o, written); });
  if (o.fields) guarded("field maps", [&] { fieldFigures(s, out_dir, o, written); });
}

void reposeFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                   std::vector<FigureFile>& written) {
  guarded("repose", [&] { reposeFigure(s, out_dir, o, written); });
}

void biaxialFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                    std::vector<FigureFile>& written) {
  guarded("biaxial stress-strain", [&] { biaxialStressStrainFigure(s, out_dir, o, written); });
  guarded("biaxial envelope", [&] { biaxialEnvelopeFigure(s, out_dir, o, written); });
}

std::vector<FigureFile> writeFigures(const StudyData& s, const std::string& out_dir,
                                     const FigureOptions& o) {
  fs::create_directories(out_dir);
  std::vector<FigureFile> written;
  scenarioView(s.scenario).figures(s, out_dir, o, written);
  // Report order, not drawing order.
  std::vector<FigureFile> ordered;
  for (const auto& c : catalogue())
    for (const auto& w : written)
      if (w.name == c.name) ordered.push_back(w);
  return ordered;
}

std::vector<FigureFile> listFigures(const std::string& figures_dir) {
  std::vector<FigureFile> out;
  for (const auto& c : catalogue())
    if (fs::exists(fs::path(figures_dir) / c.name)) out.push_back(c);
  return out;
}

int runFigures(const std::string& dir, const std::string& out_dir, const FigureOptions& options) {
  const StudyData s = onlyRuns(loadStudy(dir), options.only);
  if (!options.only.empty() && s.runs.empty())
    throw std::runtime_error(fmt::format("{}: no finished run matches --only {}", dir, options.only));
  if (!findScenarioView(s.scenario))
    spdlog::warn("figures: scenario '{}' has no figures of its own; the cutting study's are tried",
                 s.scenario);
  const std::string out = out_dir.empty() ? (fs::path(s.dir) / "figures").string() : out_dir;
  const auto written = writeFigures(s, out, options);
  spdlog::info("{} figures in {}", written.size(), out);
  return written.empty() ? 1 : 0;
}

}  // namespace regolith::analysis
