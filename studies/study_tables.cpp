#include "studies/study_tables.hpp"

#include <cmath>
#include <algorithm>
#include <set>

#include "studies/biaxial.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"

namespace regolith::studies {

namespace {

double number(const ResultRow& r, const std::string& c) {
  const auto it = r.columns.find(c);
  if (it == r.columns.end() || it->second.empty()) return NAN;
  return std::stod(it->second);
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const std::vector<std::string>& cuttingMeasures() {
  static const std::vector<std::string> m = {"peak_force_N_per_m", "peak_moment_Nm_per_m", "energy_J_per_m",
                                             "mean_force_N_per_m"};
  return m;
}

void writeVdwFractionTable(const std::string& path, const std::vector<std::string>& extra_axes,
                           const std::vector<ResultRow>& rows) {
  tables::CsvWriter csv(path, join(join({"gravity"}, extra_axes), {"seed", "force_fraction", "moment_fraction",
                                                           "energy_fraction", "mean_force_fraction"}));
  // (gravity, extra...) -> seed -> environment -> row
  std::map<std::vector<std::string>, std::map<std::string, std::map<std::string, const ResultRow*>>> pairs;
  for (const auto& r : rows) pairs[join({r.gravity}, r.extra)][r.seed][r.environment] = &r;
  const auto by_number = [](const std::string& a, const std::string& b) { return std::stod(a) < std::stod(b); };
  std::vector<std::vector<std::string>> keys;
  for (const auto& [k, _] : pairs) keys.push_back(k);
  std::stable_sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
    return by_number(a[0], b[0]) || (!by_number(b[0], a[0]) && a < b);
  });
  for (const auto& key : keys) {
    std::vector<std::vector<double>> fractions(cuttingMeasures().size());
    for (const auto& [seed, envs] : pairs[key]) {
      if (!envs.count("lunar") || !envs.count("terrestrial")) continue;
      std::vector<std::string> out = join(key, {seed});
      for (std::size_t q = 0; q < cuttingMeasures().size(); ++q) {
        const double lunar = number(*envs.at("lunar"), cuttingMeasures()[q]);
        const double terr = number(*envs.at("terrestrial"), cuttingMeasures()[q]);
        const double f = (lunar - terr) / lunar;
        fractions[q].push_back(f);
        out.push_back(tables::fmtNumber(f));
      }
      csv.row(out);
    }
    if (fractions[0].empty()) continue;
    std::vector<std::string> mean = join(key, {"mean"}), sd = join(key, {"sd"});
    for (const auto& f : fractions) {
      const tables::MeanSpread ms = tables::meanSpread(f);
      mean.push_back(tables::fmtNumber(ms.mean));
      sd.push_back(tables::fmtNumber(ms.sd));
    }
    csv.row(mean);
    csv.row(sd);
  }
  csv.commit();
}

void writeInitialStressTable(const std::string& path, const std::vector<std::string>& extra_axes,
                             const std::vector<ResultRow>& rows) {
  struct Group {
    std::vector<double> sv, sh, k0;
  };
  std::map<std::vector<std::string>, Group> groups;
  for (const auto& r : rows) {
    auto& g = groups[join({r.environment, r.gravity}, r.extra)];
    g.sv.push_back(std::stod(r.columns.at("sigma_v_kPa_per_m")));
    g.sh.push_back(std::stod(r.columns.at("sigma_h_kPa_per_m")));
    g.k0.push_back(std::stod(r.columns.at("k0")));
  }
  tables::CsvWriter table(path, join(join({"environment", "gravity"}, extra_axes),
                             {"n_seeds", "sigma_v_kPa_per_m", "sigma_v_sd", "sigma_h_kPa_per_m", "sigma_h_sd", "k0", "k0_sd"}));
  for (const auto& [key, g] : groups) {
    std::vector<std::string> row = key;
    row.push_back(std::to_string(g.sv.size()));
    for (const auto* v : {&g.sv, &g.sh, &g.k0}) {
      const tables::MeanSpread m = tables::meanSpread(*v);
      row.push_back(tables::fmtNumber(m.mean));
      row.push_back(tables::fmtNumber(m.sd));
    }
    table.row(row);
  }
  table.commit();
}

void writeFitsTable(const std::string& path, const std::vector<std::string>& extra_axes,
                    const std::vector<ResultRow>& rows) {
  tables::CsvWriter csv(path, join(join({"environment"}, extra_axes), {"quantity", "slope", "intercept", "r2", "n"}));
  std::map<std::vector<std::string>, std::vector<const ResultRow*>> groups;
  for (const auto& r : rows) groups[join({r.environment}, r.extra)].push_back(&r);
  for (const auto& [key, members] : groups) {
    std::set<double> gravities;
    for (const auto* r : members) gravities.insert(std::stod(r->gravity));
    if (gravities.size() < 2) continue;
    for (const auto& q : cuttingMeasures()) {
      std::vector<double> x, y;
      for (const auto* r : members) {
        const double v = number(*r, q);
        if (!std::isfinite(v)) continue;
        x.push_back(std::stod(r->gravity));
        y.push_back(v);
      }
      const tables::LinearFit f = tables::linearFit(x, y);
      csv.row(join(key, {q, tables::fmtNumber(f.slope), tables::fmtNumber(f.intercept), tables::fmtNumber(f.r2), std::to_string(f.n)}));
    }
  }
  csv.commit();
}

void writeMohrCoulombTable(const std::string& path, const std::vector<std::string>& extra_axes,
                           const std::vector<ResultRow>& rows) {
  std::vector<std::string> kept;  // other axes, less the confinement the envelope spans
  std::vector<std::size_t> keep;
  for (std::size_t a = 0; a < extra_axes.size(); ++a)
    if (extra_axes[a] != "biaxial.confining_kPa") {
      kept.push_back(extra_axes[a]);
      keep.push_back(a);
    }
  tables::CsvWriter csv(path, join(join({"environment"}, kept),
                           {"friction_angle_deg", "cohesion_kPa", "r2", "n", "friction_angle_c0_deg"}));
  std::map<std::vector<std::string>, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (const auto& r : rows) {
    std::vector<std::string> key = {r.environment};
    for (std::size_t a : keep) key.push_back(r.extra[a]);
    const double s3 = number(r, "confining_kPa"), q = number(r, "peak_deviator_kPa");
    if (!std::isfinite(s3) || !std::isfinite(q)) continue;
    groups[key].first.push_back(q + s3);
    groups[key].second.push_back(s3);
  }
  for (const auto& [key, g] : groups) {
    const MohrCoulomb mc = fitMohrCoulomb(g.first, g.second);
    csv.row(join(key, {tables::fmtNumber(mc.friction_angle_deg), tables::fmtNumber(mc.cohesion_kPa), tables::fmtNumber(mc.r2),
                       std::to_string(mc.n), tables::fmtNumber(mc.cohesionless_angle_deg)}));
  }
  csv.commit();
}

}  // namespace regolith::studies
