#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "charts.hpp"
#include "colormap.hpp"
#include "reductions.hpp"
#include "render.hpp"

namespace fs = std::filesystem;

namespace regolith {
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
      {"gravity_peak_moment.png",
       "Bending moment at the initial peak against gravity, with linear fits (paper Fig. 19)."},
      {"gravity_energy.png",
       "Energy at the study's evaluation displacement against gravity, with linear fits (paper "
       "Fig. 22)."},
      {"vdw_share.png",
       "Share of van der Waals attraction, (X_lunar - X_terrestrial) / X_lunar, in peak force, "
       "peak moment and energy (paper Figs. 15, 20, 23)."},
      {"coordination.png", "Final coordination number against gravity (paper Fig. 16)."},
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
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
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
          for (std::size_t i = 0; i < x.size(); ++i) yi[i] = q.scale * interpolateAt(d, y, x[i]);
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
        for (double v : ps.y)
          if (std::isfinite(v)) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
        p.series.push_back(std::move(ps));
      }
      if (!p.series.empty()) panels.push_back(std::move(p));
    }
    if (panels.empty()) continue;
    // One scale for both environments, so the panels compare at a glance.
    if (yhi > ylo)
      for (auto& p : panels) {
        p.fixed_y = true;
        p.y_min = std::min(0.0, ylo - 0.03 * (yhi - ylo));
        p.y_max = yhi + 0.05 * (yhi - ylo);
      }
    save(out, q.file, drawCharts(panels, o.panel_width, o.panel_height, 2), written);
  }
}

// Fit y = a g + b per environment: fits.csv when it has the quantity, else least squares here.
LinearFit fitFor(const StudyData& s, const std::string& env, const std::string& quantity) {
  if (s.fits) {
    const auto& h = s.fits->header;
    auto idx = [&](const char* n) { return std::find(h.begin(), h.end(), n) - h.begin(); };
    const auto ie = idx("environment"), iq = idx("quantity"), ia = idx("slope"),
               ib = idx("intercept"), ir = idx("r2"), in = idx("n");
    if (in < static_cast<long>(h.size()))
      for (const auto& row : s.fits->rows)
        if (row[ie] == env && row[iq] == quantity) {
          LinearFit f;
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
  return linearFit(x, y);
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
    bool any_sd = false;
    for (double g : s.gravities) {
      const Stat st = seedStat(s, env, g, column);
      if (st.n == 0) continue;
      pts.x.push_back(g);
      pts.y.push_back(st.mean);
      pts.yerr.push_back(st.sd);
      any_sd = any_sd || st.sd > 0;
    }
    if (!any_sd) pts.yerr.clear();
    if (pts.x.empty()) continue;
    p.series.push_back(pts);
    if (fit) {
      const LinearFit f = fitFor(s, env, column);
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
  ChartPanel z = gravityPanel(s, "coordination_number", "final coordination number" + seedNote(s),
                              "coordination number Z", false);
  if (!z.series.empty())
    save(out, "coordination.png", drawCharts({z}, o.panel_width, o.panel_height, 1), written);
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

void fieldFigures(const StudyData& s, const std::string& out, const FigureOptions& o,
                  std::vector<FigureFile>& written) {
  const std::vector<double> gs = fieldGravities(s);
  // Snapshot of each tile: the first seed's run, at the displacement all runs share nearest to
  // the energy point.
  struct Tile {
    const StudyRun* run;
    std::vector<std::pair<double, std::string>> snaps;
  };
  std::vector<Tile> tiles;
  for (double g : gs)
    for (const auto& env : s.environments) {
      auto runs = s.select(env, g);
      if (runs.empty()) continue;
      const fs::path pvd = fs::path(runs.front()->dir) / "snapshots" / "particles.pvd";
      if (!fs::exists(pvd)) continue;
      tiles.push_back({runs.front(), readCollection(pvd.string())});
    }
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

}  // namespace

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
    const MeanSpread m = meanSpread(v);
    mean.push_back(m.mean);
    sd.push_back(m.sd);
  }
}

std::vector<FigureFile> writeFigures(const StudyData& s, const std::string& out_dir,
                                     const FigureOptions& o) {
  fs::create_directories(out_dir);
  std::vector<FigureFile> written;
  auto guarded = [&](const char* what, auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      spdlog::warn("figures: {} skipped: {}", what, e.what());
    }
  };
  guarded("evolution", [&] { evolutionFigures(s, out_dir, o, written); });
  guarded("gravity", [&] { gravityFigures(s, out_dir, o, written); });
  guarded("vdW share", [&] { vdwFigure(s, out_dir, o, written); });
  guarded("initial stress", [&] { stressFigure(s, out_dir, o, written); });
  guarded("heap", [&] { heapFigure(s, out_dir, o, written); });
  if (o.fields) guarded("field maps", [&] { fieldFigures(s, out_dir, o, written); });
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
  const StudyData s = loadStudy(dir);
  if (s.scenario != "cutting")
    spdlog::warn("figures: scenario '{}': only the cutting study's figures are drawn", s.scenario);
  const std::string out = out_dir.empty() ? (fs::path(s.dir) / "figures").string() : out_dir;
  const auto written = writeFigures(s, out, options);
  spdlog::info("{} figures in {}", written.size(), out);
  return written.empty() ? 1 : 0;
}

}  // namespace regolith
