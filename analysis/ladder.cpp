#include "analysis/ladder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "analysis/charts.hpp"
#include "analysis/paper_reference.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {
namespace {

// One column of the summary as the ladder shows it.
struct Quantity {
  std::string column, label;
  double scale = 1;  // 1e3: metres shown as mm
};

std::vector<Quantity> byRungQuantities(const LadderRung& first) {
  const StudyRun& r = first.study.runs.front();
  const std::string window = fmt::format("mean F_x {:g}-{:g} mm (N/m)", 1e3 * r.parameter("cutting.mean_force_from", NAN),
                                         1e3 * r.parameter("cutting.mean_force_to", NAN));
  const std::string energy = fmt::format("W({:g} m) (J/m)", r.parameter("cutting.energy_at", NAN));
  return {{"peak_force_N_per_m", "peak F_x (N/m)"},
          {"peak_displacement_m", "at s (mm)", 1e3},
          {"mean_force_N_per_m", window},
          {"peak_moment_Nm_per_m", "peak M_tip (N·m/m)"},
          {"moment_arm_m", "arm tip (mm)", 1e3},
          {"peak_moment_joint_Nm_per_m", "peak M_joint (N·m/m)"},
          {"energy_J_per_m", energy},
          {"coordination_number", "Z"}};
}

// The vdW shares of vdw_fraction.csv, with the paper's quantity where it states one.
struct Share {
  std::string column, label, paper_quantity;
};
const std::vector<Share> kShares = {{"force_fraction", "peak force", "vdw_share_peak_force"},
                                    {"mean_force_fraction", "mean force", ""},
                                    {"moment_fraction", "peak moment", "vdw_share_peak_moment"},
                                    {"energy_fraction", "energy", "vdw_share_energy"}};

std::string cell(const Stat& st, std::size_t runs, double scale = 1) {
  if (st.n == 0) return "-";
  // Four significant digits of the mean, the sd to the same decimals.
  const double m = scale * st.mean;
  const int decimals = m == 0 ? 3 : std::clamp(3 - static_cast<int>(std::floor(std::log10(std::abs(m)))), 0, 6);
  std::string c = st.n == 1 ? fmt::format("{:.{}f}", m, decimals)
                            : fmt::format("{:.{}f} ± {:.{}f}", m, decimals, scale * st.sd, decimals);
  if (st.n != runs) c += fmt::format(" (n = {})", st.n);
  return c;
}

// Seed by seed at gravity g, a share column of the rung's vdw_fraction.csv.
std::vector<double> sharesAt(const LadderRung& rung, double g, const std::string& column) {
  const auto c = rung.shares.find(column);
  if (c == rung.shares.end()) return {};
  for (const auto& [gravity, values] : c->second)
    if (std::abs(gravity - g) < 1e-9) return values;
  return {};
}

std::vector<double> unionGravities(const std::vector<LadderRung>& rungs) {
  std::vector<double> gs;
  for (const auto& r : rungs)
    for (double g : r.study.gravities)
      if (std::none_of(gs.begin(), gs.end(), [&](double x) { return std::abs(x - g) < 1e-9; })) gs.push_back(g);
  std::sort(gs.begin(), gs.end());
  return gs;
}

std::vector<std::string> unionEnvironments(const std::vector<LadderRung>& rungs) {
  std::vector<std::string> es;
  for (const auto& r : rungs)
    for (const auto& e : r.study.environments)
      if (std::find(es.begin(), es.end(), e) == es.end()) es.push_back(e);
  std::stable_sort(es.begin(), es.end(),
                   [](const std::string& a, const std::string& b) { return environmentRank(a) < environmentRank(b); });
  return es;
}

// The paper's value of `quantity` at gravity g from paper_cutting.csv; NaN where it has none.
double paperValue(const std::optional<tables::CsvTable>& paper, const std::string& quantity, double g) {
  if (!paper || quantity.empty()) return NAN;
  const auto& h = paper->header;
  const auto cq = std::find(h.begin(), h.end(), "quantity") - h.begin();
  const auto cg = std::find(h.begin(), h.end(), "gravity") - h.begin();
  const auto cv = std::find(h.begin(), h.end(), "value") - h.begin();
  if (cq == static_cast<long>(h.size()) || cg == static_cast<long>(h.size()) || cv == static_cast<long>(h.size()))
    return NAN;
  for (const auto& row : paper->rows)
    if (row[cq] == quantity && std::abs(toNumber(row[cg]) - g) < 1e-3) return toNumber(row[cv]);
  return NAN;
}

std::string diameterMm(double d) { return fmt::format("{:.3g}", 1e3 * d); }

std::vector<const StudyRun*> allRuns(const StudyData& s) {
  std::vector<const StudyRun*> v;
  for (const auto& r : s.runs) v.push_back(&r);
  return v;
}

// The quantities each rung is set over the finest by.
const std::vector<std::string> kRatioColumns = {"peak_force_N_per_m", "mean_force_N_per_m", "peak_moment_Nm_per_m",
                                                "energy_J_per_m"};

}  // namespace

std::vector<ChartPanel> ladderPanels(const std::vector<LadderRung>& rungs) {
  std::vector<ChartPanel> panels;
  const std::vector<Quantity> quantities = byRungQuantities(rungs.front());
  const auto labelOf = [&](const std::string& column) {
    return std::find_if(quantities.begin(), quantities.end(), [&](const Quantity& q) { return q.column == column; })
        ->label;
  };
  const auto diameter = [](const LadderRung& r) { return 0.5e3 * (r.d_min + r.d_max); };
  // From zero diameter, where a converged quantity would be read off.
  const auto axis = [&](ChartPanel& p) {
    p.xlabel = "mean disk diameter (mm)";
    p.fixed_x = true;
    p.x_min = 0;
    p.x_max = 1.1 * diameter(rungs.back());
  };
  // A point per rung that has the statistic, its sd as the bar; the line joins the panel if any.
  const auto addPoints = [&](PlotSeries& line, ChartPanel& p, const auto& statOfRung) {
    for (const auto& rung : rungs) {
      const Stat st = statOfRung(rung);
      if (st.n == 0) continue;
      line.x.push_back(diameter(rung));
      line.y.push_back(st.mean);
      line.yerr.push_back(st.n > 1 ? st.sd : 0.0);
    }
    if (!line.x.empty()) p.series.push_back(std::move(line));
  };
  for (double g : unionGravities(rungs)) {
    for (const std::string column : {"peak_force_N_per_m", "mean_force_N_per_m", "energy_J_per_m"}) {
      ChartPanel p;
      p.title = fmt::format("g = {}: {}", gravityLabel(g), labelOf(column));
      axis(p);
      p.ylabel = labelOf(column);
      for (const auto& env : unionEnvironments(rungs)) {
        PlotSeries line;
        line.label = env;
        line.colour = environmentColour(env);
        line.markers = true;
        line.dashed = env == "lunar";
        addPoints(line, p, [&](const LadderRung& rung) { return runStat(rung.study.select(env, g), column); });
      }
      panels.push_back(std::move(p));
    }
    ChartPanel shares;
    shares.title = fmt::format("g = {}: vdW share, (lunar - terrestrial) / lunar", gravityLabel(g));
    axis(shares);
    shares.ylabel = "share";
    shares.zero_line = true;
    int k = 0;
    for (const auto& sh : kShares) {
      PlotSeries line;
      line.label = sh.label;
      line.colour = seriesColour(k++, static_cast<int>(kShares.size()));
      line.markers = true;
      addPoints(line, shares, [&](const LadderRung& rung) { return valuesStat(sharesAt(rung, g, sh.column)); });
    }
    panels.push_back(std::move(shares));
  }
  return panels;
}

std::vector<LadderRung> loadLadder(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::runtime_error("ladder: no study folders given");
  std::vector<LadderRung> rungs;
  for (const auto& dir : dirs) {
    LadderRung rung;
    rung.study = loadStudy(dir);
    const StudyData& s = rung.study;
    if (s.scenario != "cutting")
      throw std::runtime_error(fmt::format("ladder: {} is a {} study, not a cutting one", dir, s.scenario));
    if (s.runs.empty()) throw std::runtime_error(fmt::format("ladder: {} has no finished runs", dir));
    const StudyRun& first = s.runs.front();
    rung.d_min = first.parameter("specimen.d_min", NAN);
    rung.d_max = first.parameter("specimen.d_max", NAN);
    if (!std::isfinite(rung.d_min) || !std::isfinite(rung.d_max))
      throw std::runtime_error(
          fmt::format("ladder: {}: run {}'s run.json records no specimen.d_min / d_max", dir, first.id));
    for (const auto& r : s.runs)
      if (r.parameter("specimen.d_min", NAN) != rung.d_min || r.parameter("specimen.d_max", NAN) != rung.d_max)
        throw std::runtime_error(fmt::format("ladder: {}: run {} has disks of {}-{} mm, run {} of {}-{} mm: one rung is one disk size",
                                             dir, r.id, diameterMm(r.parameter("specimen.d_min", NAN)),
                                             diameterMm(r.parameter("specimen.d_max", NAN)), first.id,
                                             diameterMm(rung.d_min), diameterMm(rung.d_max)));
    rung.label = fmt::format("{}-{} mm", diameterMm(rung.d_min), diameterMm(rung.d_max));
    rung.shares = seedShares(s);
    for (const auto& other : rungs)
      if (other.d_min == rung.d_min && other.d_max == rung.d_max)
        throw std::runtime_error(fmt::format("ladder: {} and {} are both of {} disks", other.study.dir, dir, rung.label));
    rungs.push_back(std::move(rung));
  }
  // One experiment: every run of every rung against the first rung's first run (a parameter a
  // record lacks is not compared).
  const StudyRun& ref = rungs.front().study.runs.front();
  for (const auto& rung : rungs)
    for (const auto& r : rung.study.runs)
      for (const auto& p : kLadderExperiment) {
        const double a = ref.parameter(p, NAN), b = r.parameter(p, NAN);
        if (std::isfinite(a) && std::isfinite(b) && std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b)))
          throw std::runtime_error(fmt::format(
              "ladder: {} run {} has {} = {:g}, {} run {} {:g}: the rungs must be one experiment at different disk sizes",
              rung.study.dir, r.id, p, b, rungs.front().study.dir, ref.id, a));
      }
  std::stable_sort(rungs.begin(), rungs.end(), [](const LadderRung& a, const LadderRung& b) {
    return a.d_min + a.d_max < b.d_min + b.d_max;
  });
  return rungs;
}

std::vector<ReportBlock> ladderBlocks(const std::vector<LadderRung>& rungs, const std::string& reference_dir) {
  std::vector<ReportBlock> out;
  const std::vector<double> gravities = unionGravities(rungs);
  const std::vector<std::string> environments = unionEnvironments(rungs);
  const std::vector<Quantity> quantities = byRungQuantities(rungs.front());
  const StudyRun& r0 = rungs.front().study.runs.front();

  out.push_back(heading("The resolution ladder", 1));
  std::vector<std::string> sizes;
  for (const auto& r : rungs)
    sizes.push_back(fmt::format("{} ({}, {:.0f} disks on average)", r.label, fs::path(r.study.dir).filename().string(),
                                runStat(allRuns(r.study), "n_particles").mean));
  out.push_back(para(
                      fmt::format("One cut ({:g} m/s after {:g} s, {:g} m of travel, {:g} m deep) at {} disk sizes: {}. "
                                  "Each cell is the mean ± sd over the rung's seeds (n in its column; a cell with "
                                  "fewer values says so).",
                                  r0.parameter("cutting.speed", NAN), r0.parameter("cutting.acceleration_time", NAN),
                                  r0.parameter("cutting.travel", NAN), r0.parameter("cutting.depth", NAN),
                                  rungs.size(), fmt::join(sizes, "; "))));

  out.push_back(heading("By disk size"));
  ReportBlock results = table({"g", "environment", "disks", "n"}, {});
  for (const auto& q : quantities) results.header.push_back(q.label);
  results.header.push_back("initial peak found");
  for (double g : gravities)
    for (const auto& env : environments)
      for (const auto& rung : rungs) {
        const auto runs = rung.study.select(env, g);
        if (runs.empty()) continue;
        std::vector<std::string> row = {gravityLabel(g), env, rung.label, fmt::format("{}", runs.size())};
        for (const auto& q : quantities) row.push_back(cell(runStat(runs, q.column), runs.size(), q.scale));
        const auto found = std::count_if(runs.begin(), runs.end(),
                                         [](const StudyRun* r) { return r->summary.count("peak_found") == 0 || r->summary.at("peak_found") == "true"; });
        row.push_back(fmt::format("{} of {}", found, runs.size()));
        results.rows.push_back(std::move(row));
      }
  out.push_back(std::move(results));

  std::optional<tables::CsvTable> paper;
  const fs::path paper_csv = fs::path(referenceDir(reference_dir)) / "paper_cutting.csv";
  if (fs::exists(paper_csv)) paper = tables::readCsv(paper_csv.string());
  out.push_back(heading("The vdW shares"));
  out.push_back(para(
                      "(lunar − terrestrial) / lunar seed by seed (the seeds that ran in both environments), "
                      "mean ± sd; the paper's own cut (0.01 m/s, its disks) below each gravity where it states a share."));
  ReportBlock shares = table({"g", "disks", "n"}, {});
  for (const auto& sh : kShares) shares.header.push_back(sh.label);
  for (double g : gravities) {
    for (const auto& rung : rungs) {
      const auto seeds = sharesAt(rung, g, kShares.front().column);
      if (seeds.empty()) continue;
      std::vector<std::string> row = {gravityLabel(g), rung.label, fmt::format("{}", seeds.size())};
      for (const auto& sh : kShares) row.push_back(cell(valuesStat(sharesAt(rung, g, sh.column)), seeds.size()));
      shares.rows.push_back(std::move(row));
    }
    std::vector<std::string> row = {gravityLabel(g), "the paper", "-"};
    bool any = false;
    for (const auto& sh : kShares) {
      const double v = paperValue(paper, sh.paper_quantity, g);
      any = any || std::isfinite(v);
      row.push_back(std::isfinite(v) ? fmt::format("{:g}", v) : "-");
    }
    if (any) shares.rows.push_back(std::move(row));
  }
  out.push_back(std::move(shares));

  if (rungs.size() > 1) {
    const LadderRung& finest = rungs.front();
    out.push_back(heading("Each rung over the finest"));
    out.push_back(para(
                        fmt::format("The rung's mean over the {} rung's mean at the same gravity and environment: "
                                    "how far a coarser ground stands from the finest one.",
                                    finest.label)));
    ReportBlock ratios = table({"g", "environment", "disks"}, {});
    for (const auto& c : kRatioColumns)
      ratios.header.push_back(std::find_if(quantities.begin(), quantities.end(), [&](const Quantity& q) {
                                return q.column == c;
                              })->label);
    for (double g : gravities)
      for (const auto& env : environments) {
        const auto base = finest.study.select(env, g);
        if (base.empty()) continue;
        for (std::size_t k = 1; k < rungs.size(); ++k) {
          const auto runs = rungs[k].study.select(env, g);
          if (runs.empty()) continue;
          std::vector<std::string> row = {gravityLabel(g), env, rungs[k].label};
          for (const auto& c : kRatioColumns) {
            const double ratio = runStat(runs, c).mean / runStat(base, c).mean;
            row.push_back(std::isfinite(ratio) ? fmt::format("{:.3f}", ratio) : "-");
          }
          ratios.rows.push_back(std::move(row));
        }
      }
    out.push_back(std::move(ratios));
  }
  return out;
}

int runLadder(const std::vector<std::string>& dirs, const std::string& out, const std::string& reference_dir,
              bool draw) {
  try {
    const auto rungs = loadLadder(dirs);
    const fs::path dir = out.empty() ? fs::path(dirs.front()).parent_path() : fs::path(out);
    fs::create_directories(dir);
    std::vector<ReportBlock> blocks = ladderBlocks(rungs, reference_dir);
    if (draw) {
      const auto panels = ladderPanels(rungs);
      writePng((dir / "ladder.png").string(), drawCharts(panels, 640, 420, 4));
      ReportBlock figure;
      figure.kind = ReportBlock::image;
      figure.path = "ladder.png";
      figure.text =
          "Against the mean disk diameter, per gravity: the initial peak, the mean force over the window, W, "
          "and the vdW shares (points: mean over seeds, bars: sd where a rung has several).";
      blocks.push_back(figure);
    }
    tables::writeTextAtomically((dir / "ladder.md").string(), toMarkdown(blocks));

    tables::CsvWriter csv((dir / "ladder.csv").string(),
                          {"study", "d_min_m", "d_max_m", "gravity", "environment", "quantity", "n", "mean", "sd"});
    const auto row = [&](const LadderRung& r, double g, const std::string& env, const std::string& q, const Stat& st) {
      csv.row({fs::path(r.study.dir).filename().string(), tables::fmtNumber(r.d_min), tables::fmtNumber(r.d_max),
               tables::fmtNumber(g), env, q, fmt::format("{}", st.n), tables::fmtNumber(st.mean),
               tables::fmtNumber(st.sd)});
    };
    const std::vector<Quantity> quantities = byRungQuantities(rungs.front());
    for (const auto& r : rungs)
      for (double g : r.study.gravities) {
        for (const auto& env : r.study.environments) {
          const auto runs = r.study.select(env, g);
          if (runs.empty()) continue;
          for (const auto& q : quantities) row(r, g, env, q.column, runStat(runs, q.column));
        }
        for (const auto& sh : kShares) {
          const Stat st = valuesStat(sharesAt(r, g, sh.column));
          if (st.n) row(r, g, "vdw_share", sh.column, st);
        }
      }
    csv.commit();
    spdlog::info("ladder: {} rungs -> {}, {}", rungs.size(), (dir / "ladder.md").string(), (dir / "ladder.csv").string());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

}  // namespace regolith::analysis
