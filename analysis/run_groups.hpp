#pragma once
// A study's runs grouped by what they differ in besides seed: environment, gravity and the
// other swept axes (the model's choices, say). Figures draw each group apart; the calibration
// comparison scores each against the paper.
#include <map>
#include <string>
#include <vector>

#include "analysis/study_data.hpp"

namespace regolith::analysis {

// The swept axes the calibration figures and scores plot along.
inline constexpr const char* kConfiningAxis = "biaxial.confining_kPa";
inline constexpr const char* kDampingAxis = "material.damping_ratio";
inline constexpr const char* kSlumpDampingAxis = "repose.damping_ratio";
inline constexpr const char* kLiftFroudeAxis = "repose.lift_froude";

// A repose study's damping axis: the slump's own (one packing for every value) where the study
// sweeps it, else the material's.
std::string dampingAxis(const StudyData& s);
// The normal damping ratio a repose run slumped with.
double slumpDamping(const StudyRun& r);

// A repose run that came to rest (runs of other scenarios, which have no such column, count).
bool settled(const StudyRun& r);
// A repose run whose face stood (no slope formed: reposeFaceStood), which gives no angle.
bool faceStood(const StudyRun& r);
// A repose run whose angle counts in means, seed lines, trends and scores: it settled and its
// face did not stand (records made before the job wrote `nan` for a stood face carry an angle
// fitted to the top's edge, so the run-out decides, not the angle).
bool angleCounts(const StudyRun& r);

// The summary values of a column, each once, in the study's order.
std::vector<std::string> distinctValues(const StudyData& s, const std::string& column);

// The swept axes besides those `plotted` that take more than one value: runs that differ in
// them are kept apart, never averaged like seeds.
std::vector<std::string> otherAxes(const StudyData& s, const std::vector<std::string>& plotted);

// "kappa 1" for a number, "damping_clamp false" for a switch; a word (stiffness_is = per_ball)
// speaks for itself.
std::string axisLabel(const std::string& axis, const std::string& value);

// The runs one panel, series or table row stands for.
struct RunGroup {
  std::string environment, label;           // label: "lunar, kappa 1" or "lunar, g = 1/6"
  std::map<std::string, std::string> axes;  // the other axes' values
  std::vector<const StudyRun*> runs;
};

// Runs grouped by environment (then gravity, when `by_gravity`) and the values of the other
// axes, in the study's order of environments and gravities.
std::vector<RunGroup> groupRuns(const StudyData& s, const std::vector<std::string>& plotted,
                                bool by_gravity);

}  // namespace regolith::analysis
