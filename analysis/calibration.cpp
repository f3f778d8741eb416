#include "analysis/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

#include "analysis/run_groups.hpp"
#include "analysis/scenario_views.hpp"
#include "tables/reductions.hpp"

namespace regolith::analysis {
namespace {

// The runs grouped by the choice they made, every environment and gravity together.
std::vector<ChoiceScore> choices(const StudyData& s, const std::string& plotted,
                                 std::map<std::string, std::vector<const StudyRun*>>& runs) {
  const auto axes = otherAxes(s, {plotted});
  std::vector<ChoiceScore> out;
  for (const auto& r : s.runs) {
    ChoiceScore key;
    for (const auto& a : axes) {
      key.axes[a] = r.summary.at(a);
      key.label += (key.label.empty() ? "" : ", ") + axisLabel(a, key.axes[a]);
    }
    if (key.label.empty()) key.label = "as run";
    if (!runs.contains(key.label)) out.push_back(key);
    runs[key.label].push_back(&r);
  }
  return out;
}

double rootMeanSquare(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum / static_cast<double>(v.size()));
}

}  // namespace

double envelopeDeviator(double phi_deg, double cohesion_kPa, double sigma3_kPa) {
  const double t = std::tan((45.0 + 0.5 * phi_deg) * std::numbers::pi / 180.0);
  return sigma3_kPa * (t * t - 1) + 2 * cohesion_kPa * t;
}

std::vector<ChoiceScore> scoreBiaxial(const StudyData& s, const PaperCalibration& paper) {
  std::map<std::string, std::vector<const StudyRun*>> runs;
  auto out = choices(s, kConfiningAxis, runs);
  for (auto& c : out) {
    std::map<std::string, std::vector<double>> errors;
    std::vector<double> all;
    for (const StudyRun* r : runs[c.label]) {
      const double s3 = r->number("confining_kPa"), q = r->number("peak_deviator_kPa");
      if (!std::isfinite(s3) || !std::isfinite(q)) continue;
      const double qp = envelopeDeviator(paper.frictionAngle(r->environment),
                                         paper.cohesion(r->environment), s3);
      errors[r->environment].push_back((q - qp) / qp);
      all.push_back((q - qp) / qp);
    }
    for (const auto& [env, e] : errors) c.rms_by_environment[env] = rootMeanSquare(e);
    c.rms = rootMeanSquare(all);
    c.n = all.size();
  }
  return out;
}

std::vector<ChoiceScore> scoreRepose(const StudyData& s, const PaperCalibration& paper) {
  std::map<std::string, std::vector<const StudyRun*>> runs;
  auto out = choices(s, dampingAxis(s), runs);
  for (auto& c : out) {
    std::vector<double> at_paper;
    c.min_deg = std::numeric_limits<double>::infinity();
    c.max_deg = -c.min_deg;
    for (const StudyRun* r : runs[c.label]) {
      const double a = r->number("repose_angle_deg");
      if (r->environment != "terrestrial" || !std::isfinite(a) || !angleCounts(*r)) continue;
      c.min_deg = std::min(c.min_deg, a);
      c.max_deg = std::max(c.max_deg, a);
      const double xi = slumpDamping(*r);
      if (std::abs(xi - paper.repose_damping) < 1e-9) at_paper.push_back(a);
    }
    c.n = at_paper.size();
    if (!at_paper.empty()) {
      const auto m = tables::meanSpread(at_paper);
      c.angle_deg = m.mean;
      c.angle_sd = m.sd;
    }
  }
  return out;
}

namespace {

// Student's t of a mean over seeds: mean / (sd / sqrt(n)); NaN under 2 values.
double meanT(const tables::MeanSpread& m) {
  if (m.n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double se = m.sd / std::sqrt(static_cast<double>(m.n));
  if (se > 0) return m.mean / se;
  constexpr double inf = std::numeric_limits<double>::infinity();
  return m.mean > 0 ? inf : m.mean < 0 ? -inf : 0.0;
}

// A run's angle where it counts for a trend (angleCounts, finite, with a known damping), else NaN.
double trendAngle(const StudyRun& r) {
  const double a = r.number("repose_angle_deg");
  return angleCounts(r) && std::isfinite(a) && std::isfinite(slumpDamping(r)) ? a : std::numeric_limits<double>::quiet_NaN();
}

// The mean and sd over seeds at each of `xs`, from each seed's own map (x -> angle).
template <class Seed>
std::map<double, tables::MeanSpread> overSeeds(const std::vector<double>& xs, const std::vector<Seed>& seeds,
                                       std::map<double, double> Seed::*by_x) {
  std::map<double, tables::MeanSpread> out;
  for (double x : xs) {
    std::vector<double> a;
    for (const auto& st : seeds)
      if (auto it = (st.*by_x).find(x); it != (st.*by_x).end()) a.push_back(it->second);
    out[x] = tables::meanSpread(a);
  }
  return out;
}

}  // namespace

double studentTQuantile(double p, std::size_t dof) {
  if (dof < 1) return std::numeric_limits<double>::infinity();
  return boost::math::quantile(boost::math::students_t(static_cast<double>(dof)), p);
}

double slopeTCritical(std::size_t seeds) {
  return seeds < 2 ? std::numeric_limits<double>::infinity() : studentTQuantile(DampingTrend::kConfidence, seeds - 1);
}

double DampingTrend::slopeT() const { return meanT(slope); }

bool DampingTrend::rises() const { return slope.n >= 2 && slopeT() > slopeTCritical(slope.n); }

namespace {

// The |t| a mean of n values must pass to differ from zero at two-sided 95 % (n - 1 degrees of
// freedom); infinite under 2 values.
double twoSidedTCritical(std::size_t n) {
  return n < 2 ? std::numeric_limits<double>::infinity() : studentTQuantile(0.975, n - 1);
}

bool differsFromZero(const tables::MeanSpread& m) { return m.n >= 2 && std::abs(meanT(m)) > twoSidedTCritical(m.n); }

}  // namespace

double GravityTrend::slopeT() const { return meanT(slope); }

double GravityTrend::slopeTCritical() const { return twoSidedTCritical(slope.n); }

bool GravityTrend::depends() const { return differsFromZero(slope); }

std::vector<GravityTrend> gravityTrends(const StudyData& s) {
  std::vector<GravityTrend> out;
  for (const RunGroup& g : groupRuns(s, {dampingAxis(s)}, false)) {
    GravityTrend t;
    t.label = g.label;
    std::set<double> gravities;
    for (const auto& seed : s.seeds) {
      std::map<double, std::map<double, double>> angle;  // gravity -> damping -> angle
      for (const StudyRun* r : g.runs)
        if (const double a = trendAngle(*r); r->seed == seed && std::isfinite(a)) angle[r->gravity][slumpDamping(*r)] = a;
      if (angle.size() < 2) continue;
      SeedGravityTrend st{.seed = seed, .dampings = {}, .angle_by_gravity = {}, .fit = {}};
      for (const auto& [xi, a] : angle.begin()->second) {
        const bool everywhere = std::all_of(angle.begin(), angle.end(), [&](const auto& e) { return e.second.count(xi); });
        if (everywhere) st.dampings.push_back(xi);
      }
      if (st.dampings.empty()) continue;
      std::vector<double> x, y;
      for (const auto& [grav, by_xi] : angle) {
        double sum = 0;
        for (double xi : st.dampings) sum += by_xi.at(xi);
        st.angle_by_gravity[grav] = sum / static_cast<double>(st.dampings.size());
        x.push_back(std::log10(grav));
        y.push_back(st.angle_by_gravity[grav]);
        gravities.insert(grav);
      }
      st.fit = tables::linearFit(x, y);
      t.seeds.push_back(std::move(st));
    }
    if (t.seeds.empty()) continue;
    t.gravities.assign(gravities.begin(), gravities.end());
    std::vector<double> slopes;
    for (const auto& st : t.seeds) slopes.push_back(st.fit.slope);
    t.slope = tables::meanSpread(slopes);
    t.angle_by_gravity = overSeeds(t.gravities, t.seeds, &SeedGravityTrend::angle_by_gravity);
    out.push_back(std::move(t));
  }
  return out;
}

namespace {

// A seed's settled angles among `runs` (at gravity `g`, or any where NaN) against the slump's
// damping, their mean and, with enough dampings, their line.
SeedTrend seedTrend(const std::vector<const StudyRun*>& runs, const std::string& seed, double g) {
  SeedTrend st{.seed = seed, .angle_by_damping = {}, .angle = {}, .fit = {}};
  for (const StudyRun* r : runs)
    if (const double a = trendAngle(*r); r->seed == seed && (std::isnan(g) || r->gravity == g) && std::isfinite(a))
      st.angle_by_damping[slumpDamping(*r)] = a;
  std::vector<double> x, y;
  for (const auto& [xi, a] : st.angle_by_damping) {
    x.push_back(xi);
    y.push_back(a);
  }
  if (!y.empty()) st.angle = tables::meanSpread(y);
  if (x.size() >= SeedTrend::kMinDampings) st.fit = tables::linearFit(x, y);
  return st;
}

}  // namespace

double slopeUpperBound(const tables::MeanSpread& slope) {
  if (slope.n < 2) return std::numeric_limits<double>::infinity();
  return slope.mean + slopeTCritical(slope.n) * slope.sd / std::sqrt(static_cast<double>(slope.n));
}

double PooledDampingTrend::slopeT() const { return meanT(slope); }

bool PooledDampingTrend::rises() const { return slope.n >= 2 && slopeT() > slopeTCritical(slope.n); }

std::vector<PooledDampingTrend> pooledDampingTrends(const StudyData& s) {
  std::vector<PooledDampingTrend> out;
  for (const RunGroup& g : groupRuns(s, {dampingAxis(s)}, false)) {
    PooledDampingTrend t;
    t.label = g.label;
    std::set<double> gravities;
    std::vector<double> means;
    for (const auto& seed : s.seeds) {
      PooledSeedSlope ps{.seed = seed, .slope_by_gravity = {}, .mean = 0};
      std::vector<double> slopes;
      for (double grav : s.gravities)
        if (const SeedTrend st = seedTrend(g.runs, seed, grav); st.has_fit()) {
          ps.slope_by_gravity[grav] = st.fit.slope;
          slopes.push_back(st.fit.slope);
          gravities.insert(grav);
        }
      if (slopes.empty()) continue;
      t.series += slopes.size();
      ps.mean = tables::meanSpread(slopes).mean;
      means.push_back(ps.mean);
      t.seeds.push_back(std::move(ps));
    }
    if (gravities.size() < 2) continue;
    t.gravities.assign(gravities.begin(), gravities.end());
    t.slope = tables::meanSpread(means);
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<DampingTrend> dampingTrends(const StudyData& s) {
  std::vector<DampingTrend> out;
  for (const RunGroup& g : groupRuns(s, {dampingAxis(s)}, true)) {
    DampingTrend t;
    t.label = g.label;
    std::set<double> dampings;
    for (const auto& seed : s.seeds) {
      SeedTrend st = seedTrend(g.runs, seed, std::numeric_limits<double>::quiet_NaN());
      if (st.angle_by_damping.empty()) continue;
      for (const auto& e : st.angle_by_damping) dampings.insert(e.first);
      t.seeds.push_back(std::move(st));
    }
    if (t.seeds.empty()) continue;
    t.dampings.assign(dampings.begin(), dampings.end());
    std::vector<double> slopes;
    for (const auto& st : t.seeds)
      if (st.has_fit()) slopes.push_back(st.fit.slope);
    if (!slopes.empty()) t.slope = tables::meanSpread(slopes);
    t.angle_by_damping = overSeeds(t.dampings, t.seeds, &SeedTrend::angle_by_damping);
    out.push_back(std::move(t));
  }
  return out;
}

double ChoiceEffect::t() const { return meanT(difference); }

double ChoiceEffect::tCritical() const { return twoSidedTCritical(difference.n); }

double ChoiceEffect::seedT() const { return meanT(seed_difference); }

double ChoiceEffect::seedTCritical() const { return twoSidedTCritical(seed_difference.n); }

bool ChoiceEffect::differs() const {
  return differsFromZero(difference) && (seed_difference.n < 2 || differsFromZero(seed_difference));
}

bool ChoiceEffect::pairsAlone() const { return differsFromZero(difference) && !differs(); }

std::vector<ChoiceEffect> choiceEffects(const StudyData& s) {
  std::vector<ChoiceEffect> out;
  const Calibrates calibrates = scenarioView(s.scenario).calibrates;
  if (calibrates == Calibrates::nothing) return out;
  const bool biaxial = calibrates == Calibrates::biaxial_strength;
  // What a choice is judged on; NaN where a run has none (a repose run that did not settle).
  const auto judged = [&](const StudyRun& r) { return biaxial ? r.number("peak_deviator_kPa") : trendAngle(r); };
  for (const auto& axis : otherAxes(s, {dampingAxis(s), kLiftFroudeAxis, kConfiningAxis})) {
    // What a run shares with its partner: everything but `axis`.
    const auto key = [&](const StudyRun& r) {
      std::string k = fmt::format("{}|{:.17g}|{}|{:.17g}", r.environment, r.gravity, r.seed, slumpDamping(r));
      for (const auto& a : s.extra_axes)
        if (a != axis) k += "|" + r.summary.at(a);
      return k;
    };
    const auto values = distinctValues(s, axis);
    const auto context_axes = otherAxes(s, {axis});  // what a pair's row names
    std::map<std::string, const StudyRun*> at_reference;
    for (const auto& r : s.runs)
      if (r.summary.at(axis) == values.front() && std::isfinite(judged(r))) at_reference[key(r)] = &r;
    for (std::size_t i = 1; i < values.size(); ++i) {
      ChoiceEffect e{.axis = axis, .reference = values.front(), .value = values[i], .relative = biaxial,
                     .pairs = {}, .difference = {}, .seed_difference = {}};
      std::vector<double> d;
      for (const auto& r : s.runs) {
        if (r.summary.at(axis) != values[i] || !std::isfinite(judged(r))) continue;
        const auto partner = at_reference.find(key(r));
        if (partner == at_reference.end()) continue;
        std::string context = r.environment;
        if (scenarioView(s.scenario).feels_gravity) context += ", g = " + gravityLabel(r.gravity);
        for (const auto& a : context_axes) context += ", " + axisLabel(a, r.summary.at(a));
        ChoicePair p{.context = context, .seed = r.seed, .at_reference = judged(*partner->second), .at_value = judged(r)};
        p.difference = biaxial ? 100 * (p.at_value - p.at_reference) / p.at_reference : p.at_value - p.at_reference;
        d.push_back(p.difference);
        e.pairs.push_back(std::move(p));
      }
      if (d.empty()) continue;
      e.difference = tables::meanSpread(d);
      std::vector<double> seed_means;
      for (const auto& seed : s.seeds) {
        std::vector<double> ds;
        for (const auto& p : e.pairs)
          if (p.seed == seed) ds.push_back(p.difference);
        if (!ds.empty()) seed_means.push_back(tables::meanSpread(ds).mean);
      }
      e.seed_difference = tables::meanSpread(seed_means);
      out.push_back(std::move(e));
    }
  }
  return out;
}

namespace {
double distanceFromPaper(const ChoiceScore& c, bool repose, const PaperCalibration& paper) {
  return repose ? std::abs(c.angle_deg - paper.repose_deg) : c.rms;
}
}  // namespace

int closestChoice(const std::vector<ChoiceScore>& scores, bool repose, const PaperCalibration& paper) {
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (scores[i].n == 0) continue;
    const double score = distanceFromPaper(scores[i], repose, paper);
    if (score < best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  return best;
}

ClosestChoices closestChoices(const std::vector<ChoiceScore>& scores, bool repose, const PaperCalibration& paper) {
  ClosestChoices c;
  c.best = closestChoice(scores, repose, paper);
  if (c.best < 0) return c;
  auto rest = scores;
  rest.erase(rest.begin() + c.best);
  const int next = closestChoice(rest, repose, paper);
  if (next < 0) return c;
  c.next = next < c.best ? next : next + 1;
  c.level = distanceFromPaper(scores[c.next], repose, paper) == distanceFromPaper(scores[c.best], repose, paper);
  return c;
}

}  // namespace regolith::analysis
