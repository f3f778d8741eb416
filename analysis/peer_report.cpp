#include "analysis/peer_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "analysis/charts.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"

namespace regolith::analysis {

namespace fs = std::filesystem;

const std::vector<std::string>& peerCompared() {
  static const std::vector<std::string> c = {"peak_force_N_per_m", "max_force_N_per_m", "mean_force_N_per_m",
                                             "energy_J_per_m", "peak_moment_Nm_per_m"};
  return c;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kColumns[] = {"gravity", "case", "code", "dir", "description"};

std::size_t columnOf(const tables::CsvTable& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) throw std::runtime_error(fmt::format("{}:1: no column '{}'", t.path, name));
  return static_cast<std::size_t>(it - t.header.begin());
}

const PeerCut* find(const std::vector<PeerCut>& cuts, double g, const std::string& case_name, const std::string& code) {
  for (const auto& c : cuts)
    if (c.gravity == g && c.case_name == case_name && c.code == code) return &c;
  return nullptr;
}

double value(const PeerCut* c, const std::string& v) {
  if (c == nullptr) return kNaN;
  const auto it = c->values.find(v);
  return it == c->values.end() ? kNaN : it->second;
}

// The case names of a reading's nudged cuts: "nudge-*" for the default ("same"), else
// READING-nudge-*.
std::string nudgedPrefix(const std::string& reading) { return reading == "same" ? "nudge-" : reading + "-nudge-"; }

// Value v of one code's cuts at gravity g of case `base` and of the cases starting with `nudged`.
std::vector<double> valuesOf(const std::vector<PeerCut>& cuts, double g, const std::string& v, const std::string& code,
                             const std::string& base, const std::string& nudged) {
  std::vector<double> out;
  for (const auto& c : cuts)
    if (c.gravity == g && c.code == code && (c.case_name == base || c.case_name.rfind(nudged, 0) == 0))
      out.push_back(value(&c, v));
  return out;
}

std::string gravityLabel(double g) {
  if (std::abs(g - 1.0 / 6.0) < 1e-3) return "1/6 g";
  return fmt::format("{:g} g", g);
}

std::string fixed(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-"; }

// Blade travel, smoothed F_x and W of a cut's series.csv.
struct Curve {
  std::vector<double> s, fx, w;
};

Curve readCurve(const std::string& series) {
  const tables::CsvTable t = tables::readCsv(series);
  const std::size_t is = columnOf(t, "displacement_m"), ifx = columnOf(t, "fx_smooth_N_per_m"),
                    iw = columnOf(t, "energy_J_per_m");
  Curve c;
  for (const auto& r : t.rows) {
    c.s.push_back(1e3 * std::stod(r.at(is)));
    c.fx.push_back(std::stod(r.at(ifx)));
    c.w.push_back(std::stod(r.at(iw)));
  }
  return c;
}

}  // namespace

std::vector<PeerCut> readPeerCuts(const std::string& folder) {
  const tables::CsvTable t = tables::readCsv((fs::path(folder) / "cases.csv").string());
  std::vector<std::size_t> at;
  for (const char* c : kColumns) at.push_back(columnOf(t, c));
  std::vector<PeerCut> cuts;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    PeerCut c;
    try {
      c.gravity = std::stod(r.at(at[0]));
    } catch (const std::exception&) {
      throw std::runtime_error(fmt::format("{}:{}: gravity '{}' is not a number", t.path, i + 2, r.at(at[0])));
    }
    c.case_name = r.at(at[1]);
    c.code = r.at(at[2]);
    c.dir = (fs::path(folder) / r.at(at[3])).string();
    c.description = r.at(at[4]);
    const fs::path result = fs::path(c.dir) / "result.json";
    if (!fs::exists(result))
      throw std::runtime_error(fmt::format("{}:{}: {} has no result.json (the cut did not finish)", t.path, i + 2, c.dir));
    const tables::JobResult res = tables::readResult(result.string());
    for (const auto& v : peerCompared()) {
      const auto it = res.columns.find(v);
      c.values[v] = it == res.columns.end() ? kNaN : std::stod(it->second);
    }
    cuts.push_back(std::move(c));
  }
  return cuts;
}

double peerRatio(const std::vector<PeerCut>& cuts, double g, const std::string& case_name, const std::string& v) {
  return value(find(cuts, g, case_name, "regolith"), v) / value(find(cuts, g, case_name, "lammps"), v);
}

Rgb peerCodeColour(const std::string& code) {
  return code == "regolith" ? Rgb{0.16, 0.35, 0.63} : Rgb{0.78, 0.27, 0.16};
}

PeerSpread peerSpread(const std::vector<PeerCut>& cuts, double g, const std::string& v, const std::string& reading) {
  const std::vector<double> own = valuesOf(cuts, g, v, "regolith", reading, nudgedPrefix(reading));
  PeerSpread s;
  const tables::MeanSpread m = tables::meanSpread(own);
  s.n = m.n;
  s.mean = m.mean;
  s.sd = m.sd;
  s.min = own.empty() ? kNaN : *std::min_element(own.begin(), own.end());
  s.max = own.empty() ? kNaN : *std::max_element(own.begin(), own.end());
  s.lammps = value(find(cuts, g, "same", "lammps"), v);
  const tables::MeanSpread l = tables::meanSpread(valuesOf(cuts, g, v, "lammps", "same", "lammps-nudge-"));
  s.lammps_n = l.n;
  s.lammps_mean = l.n ? l.mean : kNaN;
  s.lammps_sd = l.n ? l.sd : kNaN;
  return s;
}

double PeerSpread::gapInStandardErrors() const {
  if (n < 2 || lammps_n < 2) return kNaN;
  return (lammps_mean - mean) / std::sqrt(sd * sd / static_cast<double>(n) + lammps_sd * lammps_sd / static_cast<double>(lammps_n));
}

void writePeerReport(const std::string& folder, const std::string& out) {
  const auto cuts = readPeerCuts(folder);
  fs::create_directories(out);
  std::vector<double> gravities;
  std::vector<std::string> cases;  // in cases.csv's order
  std::map<std::string, std::string> described;
  for (const auto& c : cuts) {
    if (std::find(gravities.begin(), gravities.end(), c.gravity) == gravities.end()) gravities.push_back(c.gravity);
    if (std::find(cases.begin(), cases.end(), c.case_name) == cases.end()) cases.push_back(c.case_name);
    described[c.case_name] = c.description;
  }
  std::sort(gravities.begin(), gravities.end());

  {
    std::vector<std::string> h = {"gravity", "case", "code"};
    h.insert(h.end(), peerCompared().begin(), peerCompared().end());
    tables::CsvWriter csv((fs::path(out) / "comparison.csv").string(), h);
    for (const auto& c : cuts) {
      std::vector<std::string> row = {tables::fmtNumber(c.gravity), c.case_name, c.code};
      for (const auto& v : peerCompared()) row.push_back(tables::fmtNumber(c.values.at(v)));
      csv.row(row);
    }
    csv.commit();
  }
  std::string md = "# regolith and LAMMPS: the cutting test on the same disks\n\n";
  md += "Written by `regolith peer-report` from the cuts listed in cases.csv. Ratios are regolith / LAMMPS.\n\n";
  md += "| case | what it changes |\n|---|---|\n";
  for (const auto& k : cases) md += fmt::format("| {} | {} |\n", k, described[k]);
  {
    std::vector<std::string> h = {"gravity", "case"};
    for (const auto& v : peerCompared()) h.push_back(v + "_ratio");
    tables::CsvWriter csv((fs::path(out) / "ratios.csv").string(), h);
    md += "\n## regolith / LAMMPS, case by case\n\n| g | case | peak F_x | max F_x | mean F_x | W | peak M_tip |\n|---|---|---|---|---|---|---|\n";
    for (double g : gravities)
      for (const auto& k : cases) {
        if (!find(cuts, g, k, "regolith") || !find(cuts, g, k, "lammps")) continue;
        std::vector<std::string> row = {tables::fmtNumber(g), k};
        std::string line = fmt::format("| {} | {} |", gravityLabel(g), k);
        for (const auto& v : peerCompared()) {
          const double r = peerRatio(cuts, g, k, v);
          row.push_back(tables::fmtNumber(r));
          line += fmt::format(" {} |", fixed(r, 3));
        }
        csv.row(row);
        md += line + "\n";
      }
    csv.commit();
  }
  md += "\n## Every cut\n\n| g | case | code | peak F_x (N/m) | max F_x (N/m) | mean F_x (N/m) | W (J/m) | peak M_tip (N m/m) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (double g : gravities)
    for (const auto& k : cases)
      for (const char* code : {"regolith", "lammps"})
        if (const PeerCut* c = find(cuts, g, k, code)) {
          md += fmt::format("| {} | {} | {} |", gravityLabel(g), k, code);
          for (const auto& v : peerCompared()) md += fmt::format(" {} |", fixed(c->values.at(v), 2));
          md += "\n";
        }

  // The original gap (regolith on its own ground, LAMMPS on its pour) as the product of three
  // factors: the contact history the data file drops, the packing, and the codes on one packing.
  {
    tables::CsvWriter csv((fs::path(out) / "packing.csv").string(),
                  {"gravity", "value", "gap", "history", "packing", "codes", "packing_share"});
    md += "\n## The original gap split\n\nGap = regolith on its own ground (`study`) / LAMMPS on its pour = "
          "history (study / same, regolith) x packing (same / pour, regolith) x codes (pour, regolith / LAMMPS). "
          "The packing's share is its part of ln(gap), shown where the gap exceeds 5 %.\n\n"
          "| g | value | gap | history | packing | codes | packing's share |\n|---|---|---|---|---|---|---|\n";
    for (double g : gravities)
      for (const char* v : {"max_force_N_per_m", "mean_force_N_per_m", "energy_J_per_m"}) {
        const double study = value(find(cuts, g, "study", "regolith"), v), same = value(find(cuts, g, "same", "regolith"), v),
                     pour = value(find(cuts, g, "pour", "regolith"), v), pour_l = value(find(cuts, g, "pour", "lammps"), v);
        if (!std::isfinite(study * same * pour * pour_l)) continue;
        const double gap = study / pour_l, hist = study / same, pack = same / pour, codes = pour / pour_l;
        // A share of a gap within 5 % of none is a ratio of two small logarithms: not shown.
        const double share = std::abs(std::log(gap)) > std::log(1.05) ? std::log(pack) / std::log(gap) : kNaN;
        csv.row({tables::fmtNumber(g), v, tables::fmtNumber(gap), tables::fmtNumber(hist), tables::fmtNumber(pack), tables::fmtNumber(codes), tables::fmtNumber(share)});
        md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", gravityLabel(g), v, fixed(gap, 3), fixed(hist, 3),
                          fixed(pack, 3), fixed(codes, 3), fixed(share, 2));
      }
    csv.commit();
  }

  // regolith against itself, where nudged cuts were run: how far one code's cut parts from
  // itself under a change far below any physical one, beside how far LAMMPS's does.
  // One table a reading of the law that has nudged cuts: the default ("same", "nudge-*") and
  // LAMMPS's exact one ("lammps-exact", "lammps-exact-nudge-*").
  std::vector<std::string> readings;
  for (const std::string reading : {"same", "lammps-exact"}) {
    const std::string nudged = nudgedPrefix(reading);
    if (std::any_of(cases.begin(), cases.end(), [&](const std::string& k) { return k.rfind(nudged, 0) == 0; }))
      readings.push_back(reading);
  }
  if (!readings.empty()) {
    tables::CsvWriter csv((fs::path(out) / "spread.csv").string(),
                  {"gravity", "reading", "value", "regolith_n", "regolith_mean", "regolith_sd", "regolith_min",
                   "regolith_max", "lammps", "lammps_over_mean", "lammps_inside", "lammps_n", "lammps_mean",
                   "lammps_sd", "gap_in_standard_errors"});
    md += "\n## regolith against itself\n\nregolith's cut of the exported ground under one reading of the law "
          "(`same`: the default; `lammps-exact`: LAMMPS's) and its nudged cuts (`nudge-*`, `lammps-exact-nudge-*`: "
          "the blade speed changed by 2e-9 or 1e-6 of itself), n cuts: their mean, sample sd and range, beside "
          "LAMMPS's cut of the same ground, and LAMMPS against itself where its nudged cuts were run "
          "(`lammps-nudge-*`: its cut of `same` and those, mean +/- sd (n)), and LAMMPS's mean less regolith's in "
          "their combined standard error (Welch's t).\n\n"
          "| g | reading | value | n | regolith mean +/- sd | regolith range | LAMMPS | LAMMPS / mean | inside the range "
          "| LAMMPS mean +/- sd (n) | gap / SE |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& reading : readings)
      for (double g : gravities)
        for (const auto& v : peerCompared()) {
          const PeerSpread s = peerSpread(cuts, g, v, reading);
          if (s.n < 2) continue;
          csv.row({tables::fmtNumber(g), reading, v, std::to_string(s.n), tables::fmtNumber(s.mean), tables::fmtNumber(s.sd),
                   tables::fmtNumber(s.min), tables::fmtNumber(s.max), tables::fmtNumber(s.lammps),
                   tables::fmtNumber(s.lammps / s.mean), s.lammpsInside() ? "true" : "false",
                   std::to_string(s.lammps_n), tables::fmtNumber(s.lammps_mean), tables::fmtNumber(s.lammps_sd),
                   tables::fmtNumber(s.gapInStandardErrors())});
          md += fmt::format("| {} | {} | {} | {} | {} +/- {} | {}-{} | {} | {} | {} | {} | {} |\n", gravityLabel(g), reading, v,
                            s.n, fixed(s.mean, 2), fixed(s.sd, 2), fixed(s.min, 2), fixed(s.max, 2), fixed(s.lammps, 2),
                            fixed(s.lammps / s.mean, 3), s.lammpsInside() ? "yes" : "no",
                            s.lammps_n > 1 ? fmt::format("{} +/- {} ({})", fixed(s.lammps_mean, 2), fixed(s.lammps_sd, 2),
                                                         s.lammps_n)
                                           : "-",
                            fixed(s.gapInStandardErrors(), 1));
        }
    csv.commit();
  }

  // The figure: both codes on the same ground (case "same"), F_x above, W below.
  std::vector<ChartPanel> force, energy;
  for (double g : gravities) {
    ChartPanel f, e;
    f.title = fmt::format("{}: F_x, same disks", gravityLabel(g));
    e.title = fmt::format("{}: W", gravityLabel(g));
    f.xlabel = e.xlabel = "blade travel (mm)";
    f.ylabel = "F_x smoothed (N/m)";
    e.ylabel = "W (J/m)";
    for (const char* code : {"regolith", "lammps"}) {
      const PeerCut* c = find(cuts, g, "same", code);
      if (!c) continue;
      const Curve k = readCurve((fs::path(c->dir) / "series.csv").string());
      const Rgb colour = peerCodeColour(code);
      PlotSeries line;
      line.label = code;
      line.x = k.s;
      line.colour = colour;
      line.dashed = std::string(code) == "lammps";
      line.y = k.fx;
      f.series.push_back(line);
      line.y = k.w;
      e.series.push_back(line);
    }
    force.push_back(f);
    energy.push_back(e);
  }
  force.insert(force.end(), energy.begin(), energy.end());
  if (!gravities.empty()) {
    writePng((fs::path(out) / "peer_cutting.png").string(),
             drawCharts(force, 560, 380, static_cast<int>(gravities.size())));
    md += "\n![F_x and W against blade travel, regolith and LAMMPS on the same disks](peer_cutting.png)\n";
  }
  tables::writeTextAtomically((fs::path(out) / "peer_cutting.md").string(), md);
  spdlog::info("{}: peer comparison of {} cuts (comparison.csv, ratios.csv, packing.csv, peer_cutting.png, peer_cutting.md)",
               out, cuts.size());
}

}  // namespace regolith::analysis
