#include "analysis/study_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/run_filter.hpp"

namespace fs = std::filesystem;

namespace regolith::analysis {
namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The gravities, environments and seeds that the runs hold.
void indexAxes(StudyData& s) {
  s.gravities.clear();
  s.environments.clear();
  s.seeds.clear();
  for (const auto& r : s.runs) {
    if (std::find(s.gravities.begin(), s.gravities.end(), r.gravity) == s.gravities.end())
      s.gravities.push_back(r.gravity);
    if (std::find(s.environments.begin(), s.environments.end(), r.environment) ==
        s.environments.end())
      s.environments.push_back(r.environment);
    if (std::find(s.seeds.begin(), s.seeds.end(), r.seed) == s.seeds.end())
      s.seeds.push_back(r.seed);
  }
  std::sort(s.gravities.begin(), s.gravities.end());
  std::stable_sort(s.environments.begin(), s.environments.end(),
                   [](const std::string& a, const std::string& b) { return environmentRank(a) < environmentRank(b); });
}

// An aggregate table (pooled over seeds) under --only terms: its rows on the filtered values
// where it has every filtered axis as a column; dropped where it pools over one of them.
std::optional<tables::CsvTable> onlyRows(const std::optional<tables::CsvTable>& t, const std::vector<tables::OnlyTerm>& terms) {
  if (!t) return t;
  const auto& h = t->header;
  for (const tables::OnlyTerm& term : terms)
    if (term.axis.empty() || std::find(h.begin(), h.end(), term.axis) == h.end()) {
      spdlog::info("--only: {} pools over {}; left out", fs::path(t->path).filename().string(),
                   term.axis.empty() ? "runs" : term.axis);
      return std::nullopt;
    }
  tables::CsvTable out{t->path, h, {}};
  for (const auto& row : t->rows) {
    const auto value_of = [&](const std::string& axis) -> std::optional<std::string> {
      return row[std::find(h.begin(), h.end(), axis) - h.begin()];
    };
    if (tables::matchesOnlyFilter("", value_of, terms)) out.rows.push_back(row);
  }
  return out;
}
}  // namespace

double toNumber(const std::string& s) {
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != nullptr && *end == '\0' ? v : kNaN;
}

Columns readColumns(const std::string& path) {
  const tables::CsvTable t = tables::readCsv(path);
  Columns c;
  for (std::size_t j = 0; j < t.header.size(); ++j) {
    auto& col = c[t.header[j]];
    col.reserve(t.rows.size());
    for (const auto& r : t.rows) col.push_back(toNumber(r[j]));
  }
  return c;
}

double StudyRun::number(const std::string& column) const {
  auto it = summary.find(column);
  return it == summary.end() ? kNaN : toNumber(it->second);
}

double StudyRun::parameter(const std::string& name, double fallback) const {
  auto it = parameters.find(name);
  return it == parameters.end() ? fallback : it->second;
}

CutInputs cutInputsOf(const StudyRun& r) {
  return {r.parameter("material.density", 2600), r.parameter("specimen.void_ratio", 0.22),
          r.parameter("cutting.depth", std::numeric_limits<double>::quiet_NaN()),
          r.parameter("cutting.attack_angle", 0.0), r.parameter("walls.blade_friction", 0.5)};
}

tables::EarthmovingForce predictedCutFor(const tables::Envelope& e, const StudyRun& r, double g_factor, double depth,
                                         tables::FailureSurface surface) {
  const CutInputs in = cutInputsOf(r);
  return tables::predictedCut(e, in.density, g_factor, in.void_ratio, std::isnan(depth) ? in.depth : depth,
                              in.attack_deg, in.blade_mu, 0.0, surface);
}

std::string StudyData::cacheDir() const {
  return (fs::path(dir).parent_path() / "cache").string();
}

std::vector<const StudyRun*> StudyData::select(const std::string& environment,
                                               double gravity) const {
  std::vector<const StudyRun*> out;
  for (const auto& r : runs)
    if (r.environment == environment &&
        std::abs(r.gravity - gravity) <= 1e-9 * std::max(1.0, gravity))
      out.push_back(&r);
  return out;
}

StudyData loadStudy(const std::string& dir_in) {
  StudyData s;
  fs::path dir = fs::absolute(dir_in).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  s.dir = dir.string();
  s.name = dir.filename().string();
  const fs::path summary = dir / "summary.csv";
  if (!fs::exists(summary))
    throw std::runtime_error(s.dir +
                             ": no summary.csv (not a study folder, or not summarized yet)");
  s.summary = tables::readCsv(summary.string());
  const auto& h = s.summary.header;
  auto col = [&](const std::string& name) {
    auto it = std::find(h.begin(), h.end(), name);
    return it == h.end() ? -1 : static_cast<int>(it - h.begin());
  };
  const int c_id = col("run_id"), c_g = col("gravity"), c_env = col("environment"),
            c_seed = col("seed"), c_sc = col("scenario");
  if (c_id < 0 || c_g < 0 || c_env < 0)
    throw std::runtime_error(summary.string() + ": needs run_id, gravity and environment columns");
  for (const auto& name : h)
    if (name.find('.') != std::string::npos) s.extra_axes.push_back(name);
  for (const auto& row : s.summary.rows) {
    StudyRun r;
    r.id = row[c_id];
    r.gravity = toNumber(row[c_g]);
    r.environment = row[c_env];
    r.seed = c_seed >= 0 ? row[c_seed] : "1";
    if (c_sc >= 0) s.scenario = row[c_sc];
    for (std::size_t j = 0; j < h.size(); ++j) r.summary[h[j]] = row[j];
    r.dir = (dir / r.id).string();
    const fs::path rj = dir / r.id / "run.json";
    if (fs::exists(rj)) {
      try {
        std::ifstream in(rj);
        const auto j = nlohmann::json::parse(in);
        r.consolidated = j.value("consolidated", "");
        r.binary = tables::recordedBinary(j);
        if (j.contains("parameters"))
          for (const auto& [k, v] : j["parameters"].items())
            if (v.is_number()) r.parameters[k] = v.get<double>();
      } catch (const std::exception& e) {
        spdlog::warn("{}: {}", rj.string(), e.what());
      }
    }
    s.runs.push_back(std::move(r));
  }
  indexAxes(s);
  if (fs::exists(dir / "vdw_fraction.csv")) s.vdw = tables::readCsv((dir / "vdw_fraction.csv").string());
  if (fs::exists(dir / "fits.csv")) s.fits = tables::readCsv((dir / "fits.csv").string());
  if (fs::exists(dir / "mohr_coulomb.csv"))
    s.mohr_coulomb = tables::readCsv((dir / "mohr_coulomb.csv").string());
  if (fs::exists(dir / "manifest.toml")) {
    std::ifstream in(dir / "manifest.toml");
    std::stringstream ss;
    ss << in.rdbuf();
    s.manifest_text = ss.str();
  }
  return s;
}

std::vector<std::pair<std::string, int>> runBinaries(const StudyData& s) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& r : s.runs) {
    const std::string b = r.binary.empty() ? "unknown" : r.binary;  // no run.json at all
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == b; });
    if (it == out.end())
      out.emplace_back(b, 1);
    else
      ++it->second;
  }
  return out;
}

StudyData onlyRuns(const StudyData& s, const std::string& filter) {
  const std::vector<tables::OnlyTerm> terms = tables::parseOnlyFilter(filter);
  if (terms.empty()) return s;
  const auto& h = s.summary.header;
  StudyData out = s;
  out.runs.clear();
  out.summary.rows.clear();
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const StudyRun& r = s.runs[i];
    const auto value_of = [&](const std::string& axis) -> std::optional<std::string> {
      if (std::find(h.begin(), h.end(), axis) == h.end()) return std::nullopt;
      return r.summary.at(axis);
    };
    if (!tables::matchesOnlyFilter(r.id, value_of, terms)) continue;
    out.runs.push_back(r);
    out.summary.rows.push_back(s.summary.rows[i]);
  }
  indexAxes(out);
  out.vdw = onlyRows(s.vdw, terms);
  out.fits = onlyRows(s.fits, terms);
  out.mohr_coulomb = onlyRows(s.mohr_coulomb, terms);
  return out;
}

Stat seedStat(const StudyData& s, const std::string& environment, double gravity,
              const std::string& column) {
  return runStat(s.select(environment, gravity), column);
}

double laterForce(const StudyRun& r) {
  const fs::path p = fs::path(r.dir) / "series.csv";
  if (r.dir.empty() || !fs::exists(p)) return kNaN;
  const Columns c = readColumns(p.string());
  const auto s = c.find("displacement_m"), fx = c.find("fx_N_per_m");
  if (s == c.end() || fx == c.end() || s->second.empty()) return kNaN;
  const double travel = *std::max_element(s->second.begin(), s->second.end());
  const tables::MeanSpread later = tables::windowStat(s->second, fx->second, 0.5 * travel, travel);
  return later.n ? later.mean : kNaN;
}

std::vector<double> pairedIncrements(const StudyData& s, double gravity, const std::string& column) {
  std::vector<double> out;
  const auto terrestrial = s.select("terrestrial", gravity), lunar = s.select("lunar", gravity);
  for (const StudyRun* l : lunar)
    for (const StudyRun* t : terrestrial)
      if (t->seed == l->seed) {
        const double d = l->number(column) - t->number(column);
        if (std::isfinite(d)) out.push_back(d);
        break;
      }
  return out;
}

Stat runStat(const std::vector<const StudyRun*>& runs, const std::string& column) {
  std::vector<double> v;
  for (const StudyRun* r : runs) v.push_back(r->number(column));
  return valuesStat(v);
}

Stat valuesStat(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Stat st;
  if (v.empty()) {
    st.mean = st.sd = kNaN;
    return st;
  }
  const tables::MeanSpread m = tables::meanSpread(v);
  st.mean = m.mean;
  st.sd = m.sd;
  st.n = m.n;
  return st;
}

int environmentRank(const std::string& environment) {
  return environment == "terrestrial" ? 0 : environment == "lunar" ? 1 : 2;
}

std::map<std::string, std::map<double, std::vector<double>>> seedShares(const StudyData& s) {
  std::map<std::string, std::map<double, std::vector<double>>> out;
  if (!s.vdw) return out;
  const auto& h = s.vdw->header;
  const auto at = [&](const std::string& c) { return static_cast<std::size_t>(std::find(h.begin(), h.end(), c) - h.begin()); };
  const std::size_t g = at("gravity"), seed = at("seed");
  for (const auto& row : s.vdw->rows) {
    // Per-seed rows only: the table also holds each gravity's "mean" and "sd" rows.
    if (seed >= row.size() || g >= row.size() || !std::isfinite(toNumber(row[seed]))) continue;
    for (std::size_t k = 0; k < h.size() && k < row.size(); ++k) {
      if (!h[k].ends_with("_fraction")) continue;
      const double v = toNumber(row[k]);
      if (std::isfinite(v)) out[h[k]][toNumber(row[g])].push_back(v);
    }
  }
  return out;
}

std::string gravityLabel(double g) {
  if (std::abs(g - 1.0 / 6.0) < 1e-3) return "1/6";
  return fmt::format("{:g}", g);
}

std::vector<std::pair<double, std::string>> readCollection(const std::string& pvd_path) {
  std::ifstream in(pvd_path);
  if (!in) throw std::runtime_error(pvd_path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  static const std::regex ds(R"re(<DataSet\s[^>]*timestep="([^"]*)"[^>]*file="([^"]*)")re");
  std::vector<std::pair<double, std::string>> out;
  const fs::path base = fs::path(pvd_path).parent_path();
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ds); it != std::sregex_iterator();
       ++it)
    out.emplace_back(toNumber((*it)[1].str()), (base / (*it)[2].str()).string());
  return out;
}

}  // namespace regolith::analysis
