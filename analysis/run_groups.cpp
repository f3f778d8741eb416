#include "analysis/run_groups.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tables/repose_reading.hpp"

namespace regolith::analysis {

bool settled(const StudyRun& r) {
  auto it = r.summary.find("settled");
  return it == r.summary.end() || it->second != "false";
}

bool faceStood(const StudyRun& r) {
  // No run-out or no d_min in the record: NaN, not stood.
  return tables::reposeFaceStood(r.number("runout_m"), r.parameter("specimen.d_min", std::numeric_limits<double>::quiet_NaN()));
}

bool angleCounts(const StudyRun& r) { return settled(r) && !faceStood(r); }

// The summary values of a column, each once, in the study's order.
std::vector<std::string> distinctValues(const StudyData& s, const std::string& column) {
  std::vector<std::string> out;
  for (const auto& r : s.runs) {
    auto it = r.summary.find(column);
    if (it != r.summary.end() && std::find(out.begin(), out.end(), it->second) == out.end())
      out.push_back(it->second);
  }
  return out;
}

// The swept axes besides those plotted that take more than one value: runs that
// differ in them are drawn apart, never averaged like seeds.
std::vector<std::string> otherAxes(const StudyData& s, const std::vector<std::string>& plotted) {
  std::vector<std::string> out;
  for (const auto& a : s.extra_axes)
    if (std::find(plotted.begin(), plotted.end(), a) == plotted.end() &&
        distinctValues(s, a).size() > 1)
      out.push_back(a);
  return out;
}

std::string dampingAxis(const StudyData& s) {
  return distinctValues(s, kSlumpDampingAxis).size() > 1 ? kSlumpDampingAxis : kDampingAxis;
}

double slumpDamping(const StudyRun& r) {
  // repose.damping_ratio is absent from older runs' run.json: the material's, then.
  return tables::slumpDampingRatio(r.parameter(kSlumpDampingAxis, -1.0),
                           r.parameter(kDampingAxis, std::numeric_limits<double>::quiet_NaN()));
}

// "kappa 1" for a number; a word (stiffness_is = per_ball) speaks for itself.
std::string axisLabel(const std::string& axis, const std::string& value) {
  // A word names itself ("per_ball"); a number or a switch ("false") needs its axis's name.
  const bool boolean = value == "true" || value == "false";
  if (!std::isfinite(toNumber(value)) && !boolean) return value;
  const std::string name = axis == "material.rolling_kappa"   ? "kappa"
                           : axis == "material.damping_ratio" ? "xi"
                           : axis == kSlumpDampingAxis        ? "slump xi"
                                                              : axis.substr(axis.rfind('.') + 1);
  return name + " " + value;
}

// Runs grouped by environment (then gravity, when `by_gravity`) and the values of the other
// axes, in the study's order of environments and gravities.
std::vector<RunGroup> groupRuns(const StudyData& s, const std::vector<std::string>& plotted,
                                bool by_gravity) {
  const auto axes = otherAxes(s, plotted);
  std::vector<RunGroup> groups;
  auto add = [&](const StudyRun& r, double g) {
    RunGroup key{r.environment, r.environment, {}, {}};
    if (by_gravity) key.label += ", g = " + gravityLabel(g);
    for (const auto& a : axes) {
      key.axes[a] = r.summary.at(a);
      key.label += ", " + axisLabel(a, key.axes[a]);
    }
    auto same = std::find_if(groups.begin(), groups.end(),
                             [&](const RunGroup& grp) { return grp.label == key.label; });
    if (same != groups.end()) {
      same->runs.push_back(&r);
      return;
    }
    key.runs.push_back(&r);
    groups.push_back(std::move(key));
  };
  for (const auto& env : s.environments) {
    if (by_gravity) {
      for (double g : s.gravities)
        for (const StudyRun* r : s.select(env, g)) add(*r, g);
    } else {
      for (const auto& r : s.runs)
        if (r.environment == env) add(r, std::numeric_limits<double>::quiet_NaN());
    }
  }
  return groups;
}

}  // namespace regolith::analysis
