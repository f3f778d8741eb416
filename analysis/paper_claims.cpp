#include "analysis/paper_claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "analysis/study_data.hpp"
#include "tables/reductions.hpp"

namespace regolith::analysis {

namespace {

constexpr const char* kEnvs[] = {"terrestrial", "lunar"};
constexpr const char* kLaterForce = "later_force_N_per_m";  // laterForce(), from each run's series

std::string num(double v, int sig = 3) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}g}", v, sig);
}

std::string stat(const tables::MeanSpread& m, int sig = 3) {
  if (m.n == 0) return "-";
  if (m.n == 1) return fmt::format("{} (n = 1)", num(m.mean, sig));
  return fmt::format("{} ± {} (n = {})", num(m.mean, sig), num(m.sd, 2), m.n);
}

bool sameGravity(double a, double b) { return std::abs(a - b) < 1e-3; }

const CuttingOutcomes::BySeed* valuesAt(const std::map<double, CuttingOutcomes::BySeed>& by_g, double g) {
  for (const auto& [gg, v] : by_g)
    if (sameGravity(gg, g) && !v.empty()) return &v;
  return nullptr;
}

// Mean over seeds of a column at (env, g); n = 0 when there is none.
tables::MeanSpread columnAt(const CuttingOutcomes& o, const std::string& column, const std::string& env, double g) {
  const auto c = o.column.find(column);
  if (c == o.column.end()) return {};
  const auto e = c->second.find(env);
  if (e == c->second.end()) return {};
  const auto* v = valuesAt(e->second, g);
  return v ? tables::meanSpread(*v) : tables::MeanSpread{};
}

// (g, mean) of a column for one environment at every gravity that has it.
std::vector<std::pair<double, double>> curve(const CuttingOutcomes& o, const std::string& column,
                                             const std::string& env) {
  std::vector<std::pair<double, double>> out;
  for (double g : o.gravities)
    if (const tables::MeanSpread m = columnAt(o, column, env, g); m.n > 0) out.emplace_back(g, m.mean);
  return out;
}

// lunar - terrestrial of a column's means at every gravity that has both.
std::vector<std::pair<double, double>> additional(const CuttingOutcomes& o, const std::string& column) {
  std::vector<std::pair<double, double>> out;
  for (double g : o.gravities) {
    const tables::MeanSpread t = columnAt(o, column, "terrestrial", g), l = columnAt(o, column, "lunar", g);
    if (t.n > 0 && l.n > 0) out.emplace_back(g, l.mean - t.mean);
  }
  return out;
}

tables::LinearFit fitOf(const std::vector<std::pair<double, double>>& c) {
  std::vector<double> x, y;
  for (const auto& [g, v] : c) x.push_back(g), y.push_back(v);
  return tables::linearFit(x, y);
}

std::string listOf(const std::vector<std::pair<double, double>>& c, int sig = 3) {
  std::vector<std::string> parts;
  for (const auto& [g, v] : c) parts.push_back(fmt::format("{} g: {}", gravityLabel(g), num(v, sig)));
  return fmt::format("{}", fmt::join(parts, "; "));
}

Verdict verdictOf(bool holds) { return holds ? Verdict::Holds : Verdict::DoesNotHold; }

ClaimRow notMeasured(ClaimRow row, std::string why) {
  row.verdict = Verdict::NotMeasured;
  row.basis = std::move(why);
  return row;
}

// "increases" / "decreases" with gravity: the sign of a least-squares slope over >= 2 gravities.
ClaimRow trend(ClaimRow row, const std::vector<std::pair<double, double>>& c, int sign, const std::string& what) {
  if (c.size() < 2) return notMeasured(std::move(row), "needs both environments at two gravities or more");
  const tables::LinearFit f = fitOf(c);
  row.ours = fmt::format("{} ({}); slope {} per g", what, listOf(c), num(f.slope));
  row.verdict = verdictOf(sign * f.slope > 0);
  row.basis = fmt::format("least-squares slope against g {} 0", sign > 0 ? ">" : "<");
  return row;
}

// Every gravity at which `a` exceeds `b` (both means present), and how many gravities there were.
std::pair<int, int> countAbove(const CuttingOutcomes& o, const std::string& column, const std::string& a,
                               const std::string& b) {
  int above = 0, total = 0;
  for (double g : o.gravities) {
    const tables::MeanSpread ma = columnAt(o, column, a, g), mb = columnAt(o, column, b, g);
    if (ma.n == 0 || mb.n == 0) continue;
    ++total;
    if (ma.mean > mb.mean) ++above;
  }
  return {above, total};
}

std::optional<double> gravityOf(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  const double g = toNumber(cell);
  return std::isfinite(g) ? std::optional<double>(g) : std::nullopt;
}

}  // namespace

std::string_view name(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "holds";
    case Verdict::DoesNotHold: return "does not hold";
    case Verdict::NotMeasured: return "not measured";
  }
  return "";
}

CuttingOutcomes cuttingOutcomes(const StudyData& s) {
  CuttingOutcomes o;
  o.gravities = s.gravities;
  for (const auto& r : s.runs) {
    for (const auto& [col, cell] : r.summary) {
      const double v = toNumber(cell);
      if (std::isfinite(v)) o.column[col][r.environment][r.gravity].push_back(v);
    }
    if (const double later = laterForce(r); std::isfinite(later))
      o.column[kLaterForce][r.environment][r.gravity].push_back(later);
  }
  const auto shares = seedShares(s);
  for (const char* share : {"force", "moment", "energy", "mean_force"})
    if (const auto it = shares.find(std::string(share) + "_fraction"); it != shares.end()) o.share[share] = it->second;
  return o;
}

std::vector<ClaimRow> judgePaperCutting(const CuttingOutcomes& o, const tables::CsvTable& paper) {
  const auto& h = paper.header;
  const auto col = [&](const char* c) {
    const auto it = std::find(h.begin(), h.end(), c);
    return it == h.end() ? std::string::npos : static_cast<std::size_t>(it - h.begin());
  };
  const std::size_t q_col = col("quantity"), g_col = col("gravity"), e_col = col("environment"),
                    v_col = col("value"), u_col = col("unit");
  std::vector<ClaimRow> out;
  for (const auto& cells : paper.rows) {
    const auto cell = [&](std::size_t k) { return k < cells.size() ? cells[k] : std::string(); };
    ClaimRow row{cell(q_col), cell(g_col), cell(e_col), cell(v_col), "", Verdict::NotMeasured, ""};
    const double paper_value = toNumber(row.paper);
    const std::string unit = cell(u_col);
    if (!unit.empty() && unit != "-") row.paper += " " + unit;
    const std::string& q = row.quantity;
    const std::optional<double> g = gravityOf(row.gravity);

    if (q.rfind("vdw_share_", 0) == 0 && g) {
      const std::string share = q == "vdw_share_peak_force"    ? "force"
                                : q == "vdw_share_peak_moment" ? "moment"
                                                               : "energy";
      const auto s = o.share.find(share);
      const auto* v = s == o.share.end() ? nullptr : valuesAt(s->second, *g);
      if (!v) {
        out.push_back(notMeasured(row, "no pair of lunar and terrestrial runs at this gravity"));
        continue;
      }
      const tables::MeanSpread m = tables::meanSpread(*v);
      const double p = paper_value;
      const double band = std::max(2.0 * m.sd, kRelativeAgreement * std::abs(p));
      row.ours = stat(m);
      row.verdict = verdictOf(std::abs(m.mean - p) <= band);
      row.basis = fmt::format("|ours - paper| = {} against max(2 sd, {:.0f} % of the paper's) = {}",
                              num(std::abs(m.mean - p), 2), 100 * kRelativeAgreement, num(band, 2));
    } else if (q == "moment_arm_difference") {
      // "0.1667 vs 2": the arm about the tip at the first gravity less that at the second.
      const auto vs = row.gravity.find(" vs ");
      const double g1 = toNumber(row.gravity.substr(0, vs)), g2 = vs == std::string::npos ? NAN : toNumber(row.gravity.substr(vs + 4));
      std::vector<std::string> parts;
      std::vector<double> diffs;
      for (const char* env : kEnvs) {
        const tables::MeanSpread a = columnAt(o, "moment_arm_m", env, g1), b = columnAt(o, "moment_arm_m", env, g2);
        if (a.n == 0 || b.n == 0) continue;
        diffs.push_back(a.mean - b.mean);
        parts.push_back(fmt::format("{} {} m", env, num(a.mean - b.mean, 2)));
      }
      if (diffs.empty()) {
        out.push_back(notMeasured(row, "needs the arm at both gravities"));
        continue;
      }
      const double p = paper_value;
      row.ours = fmt::format("arm({} g) - arm({} g): {}", gravityLabel(g1), gravityLabel(g2), fmt::join(parts, ", "));
      bool all = true;
      for (double d : diffs) all = all && std::abs(d) >= 0.5 * p && std::abs(d) <= 2.0 * p;
      row.verdict = verdictOf(all);
      row.basis = "its size within a factor of two of the paper's in each environment (the paper's direction is ambiguous)";
    } else if (q == "moment_arm_environment") {
      const auto [above, total] = countAbove(o, "moment_arm_m", "lunar", "terrestrial");
      if (total == 0) {
        out.push_back(notMeasured(row, "needs both environments"));
        continue;
      }
      row.ours = fmt::format("lunar arm above terrestrial at {} of {} gravities ({})", above, total,
                             listOf(additional(o, "moment_arm_m"), 2));
      row.verdict = verdictOf(2 * above > total);
      row.basis = "lunar above terrestrial at most gravities";
    } else if (q == "additional_force_vs_gravity" || q == "additional_moment_vs_gravity" ||
               q == "additional_energy_vs_gravity") {
      const std::string column = q == "additional_force_vs_gravity"    ? "peak_force_N_per_m"
                                 : q == "additional_moment_vs_gravity" ? "peak_moment_Nm_per_m"
                                                                       : "energy_J_per_m";
      const int sign = row.paper.find("decreases") != std::string::npos ? -1 : 1;
      out.push_back(trend(row, additional(o, column), sign, "lunar - terrestrial"));
      continue;
    } else if (q == "peak_force_vs_gravity" || q == "energy_vs_gravity") {
      const std::string column = q == "peak_force_vs_gravity" ? "peak_force_N_per_m" : "energy_J_per_m";
      std::vector<std::string> parts;
      bool linear = true, measured = true;
      for (const char* env : kEnvs) {
        const auto c = curve(o, column, env);
        if (c.size() < 3) {
          measured = false;
          break;
        }
        const tables::LinearFit f = fitOf(c);
        const double top = std::max_element(c.begin(), c.end(), [](auto a, auto b) { return a.second < b.second; })->second;
        parts.push_back(fmt::format("{}: R² {}, intercept {} ({} % of the largest)", env, num(f.r2),
                                    num(f.intercept), num(100 * f.intercept / top, 2)));
        linear = linear && f.r2 >= 0.9;
        if (q == "peak_force_vs_gravity") linear = linear && f.intercept > 0.05 * top;
      }
      if (!measured) {
        out.push_back(notMeasured(row, "needs three gravities or more in both environments"));
        continue;
      }
      std::string basis = q == "peak_force_vs_gravity" ? "R² >= 0.9 and an intercept above 5 % of the largest value"
                                                        : "R² >= 0.9, and lunar above terrestrial at every gravity";
      if (q == "energy_vs_gravity") {
        const auto [above, total] = countAbove(o, column, "lunar", "terrestrial");
        parts.push_back(fmt::format("lunar above at {} of {}", above, total));
        linear = linear && above == total;
      }
      row.ours = fmt::format("{}", fmt::join(parts, "; "));
      row.verdict = verdictOf(linear);
      row.basis = basis;
    } else if (q == "coordination_number_end") {
      const auto t = curve(o, "coordination_number", "terrestrial"), l = curve(o, "coordination_number", "lunar");
      if (t.size() < 2 || l.size() < 2) {
        out.push_back(notMeasured(row, "needs both environments at two gravities or more"));
        continue;
      }
      const auto [above, total] = countAbove(o, "coordination_number", "terrestrial", "lunar");
      const double st = fitOf(t).slope, sl = fitOf(l).slope;
      row.ours = fmt::format("slope per g: terrestrial {}, lunar {}; terrestrial above at {} of {} (terrestrial {})",
                             num(st), num(sl), above, total, listOf(t));
      row.verdict = verdictOf(st > 0 && sl > 0 && above == total);
      row.basis = "both slopes > 0 and terrestrial above lunar at every gravity";
    } else if (q == "affected_zone") {
      const auto nt = curve(o, "affected_particles", "terrestrial"), nl = curve(o, "affected_particles", "lunar");
      const auto vt = curve(o, "affected_mean_velocity_m_per_s", "terrestrial"),
                 vl = curve(o, "affected_mean_velocity_m_per_s", "lunar");
      if (nt.size() < 2 || nl.size() < 2 || vt.size() < 2 || vl.size() < 2) {
        out.push_back(notMeasured(row, "needs both environments at two gravities or more"));
        continue;
      }
      const auto [t_bigger, total] = countAbove(o, "affected_particles", "terrestrial", "lunar");
      const auto [l_faster, total_v] = countAbove(o, "affected_mean_velocity_m_per_s", "lunar", "terrestrial");
      const bool size_falls = fitOf(nt).slope < 0 && fitOf(nl).slope < 0;
      const bool speed_rises = fitOf(vt).slope > 0 && fitOf(vl).slope > 0;
      row.ours = fmt::format(
          "size falls with g: {}; terrestrial larger at {} of {}; mean speed rises with g: {}; lunar faster at {} of {}",
          size_falls ? "yes" : "no", t_bigger, total, speed_rises ? "yes" : "no", l_faster, total_v);
      row.verdict = verdictOf(size_falls && speed_rises && t_bigger == total && l_faster == total_v);
      row.basis = "all four parts, from the slopes against g and the environments at every gravity";
    } else if (q == "heap") {
      const auto t = curve(o, "heap_front_slope_deg", "terrestrial"), l = curve(o, "heap_front_slope_deg", "lunar");
      if (t.size() < 2 || l.size() < 2) {
        out.push_back(notMeasured(row, "needs both environments at two gravities or more"));
        continue;
      }
      const double g0 = o.gravities.front();
      const tables::MeanSpread at = columnAt(o, "heap_front_slope_deg", "terrestrial", g0),
                       al = columnAt(o, "heap_front_slope_deg", "lunar", g0);
      const bool steeper_low = fitOf(t).slope < 0 && fitOf(l).slope < 0;
      row.ours = fmt::format("front slope (deg) terrestrial {}; lunar {}", listOf(t), listOf(l));
      row.verdict = verdictOf(steeper_low && al.n > 0 && at.n > 0 && al.mean > at.mean);
      row.basis = fmt::format("slopes against g < 0 in both, and lunar steeper at {} g", gravityLabel(g0));
    } else if (q == "initial_peak_vs_later" && g) {
      // "Later" read as the second half of the travel, once the heap the paper names as the
      // cause has built; the early window's mean (the dip after the peak) is shown beside it.
      std::vector<std::string> parts, early;
      bool holds = true;
      int n = 0;
      const bool below = row.paper.find("below") != std::string::npos;
      for (const char* env : kEnvs) {
        const tables::MeanSpread p = columnAt(o, "peak_force_N_per_m", env, *g), m = columnAt(o, kLaterForce, env, *g);
        if (p.n == 0 || m.n == 0) continue;
        ++n;
        const double ratio = p.mean / m.mean;
        parts.push_back(fmt::format("{} {}", env, num(ratio)));
        if (const tables::MeanSpread e = columnAt(o, "mean_force_N_per_m", env, *g); e.n > 0)
          early.push_back(fmt::format("{} {}", env, num(p.mean / e.mean)));
        holds = holds && (below ? ratio < 1.0 : ratio >= 1.2);
      }
      if (n == 0) {
        out.push_back(notMeasured(row, "no runs with a force series at this gravity"));
        continue;
      }
      row.ours = fmt::format("initial peak / mean force over the second half of the travel: {}", fmt::join(parts, ", "));
      if (!early.empty())
        row.ours += fmt::format(" (over the mean-force window: {})", fmt::join(early, ", "));
      row.verdict = verdictOf(holds);
      row.basis = below ? "the ratio < 1 in each environment" : "the ratio >= 1.2 (\"much above\") in each environment";
    } else if (q == "terrestrial_apparent_cohesion") {
      out.push_back(notMeasured(row, "a cutting study does not measure cohesion (the biaxial calibration does); the "
                                       "earthmoving section below reads the vdW shares back into the terrestrial "
                                       "cohesion they need"));
      continue;
    } else {
      out.push_back(notMeasured(row, "no rule for this row yet"));
      continue;
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace regolith::analysis
