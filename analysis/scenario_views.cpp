#include "analysis/scenario_views.hpp"

namespace regolith::analysis {

namespace {

template <typename... Parts>
auto sectionsOf(Parts... parts) {
  return [=](const StudyData& s, const std::string& ref) {
    std::vector<ReportBlock> out;
    for (const auto& part : {parts...})
      for (auto& blk : part(s, ref)) out.push_back(std::move(blk));
    return out;
  };
}

std::vector<ReportBlock> reposeTrends(const StudyData& s, const std::string&) {
  std::vector<ReportBlock> out = dampingTrendSection(s);
  for (auto& blk : gravityTrendSection(s)) out.push_back(std::move(blk));
  return out;
}

}  // namespace

const std::vector<ScenarioView>& scenarioViews() {
  using Sections = std::vector<ReportBlock> (*)(const StudyData&, const std::string&);
  static const std::vector<ScenarioView> views = {
      {.name = "cutting",
       .feels_gravity = true,
       .calibrates = Calibrates::nothing,
       .figures = cuttingFigures,
       .runs_note = "From `summary.csv`; s is the blade displacement of the initial peak. F_x and the moments "
                    "are smoothed over `cutting.smoothing_window` of travel by a window centred on each row "
                    "(narrowed near the start, never cut off at one side). M is about the blade tip, M joint "
                    "about its top end; each arm is its moment over the peak force. Mean F_x and its sd are the "
                    "unsmoothed force over the travel window `cutting.mean_force_from` to `mean_force_to`, a "
                    "level that no single stick-slip event swings.",
       .setup = cutSetupNote,
       .runs_caveat = peaksNotFoundNote,
       .sections = sectionsOf<Sections>(paperSection, earthmovingSection, cohesionReadingsSection,
                                         heapSurchargeSection, momentArmSection)},
      {.name = "repose",
       .feels_gravity = true,
       .calibrates = Calibrates::repose_angle,
       .figures = reposeFigures,
       .runs_note = "From `summary.csv`.",
       .setup = {},
       .runs_caveat = stoodRunsNote,
       .sections = sectionsOf<Sections>(calibrationSection, reposeTrends)},
      {.name = "biaxial",
       .feels_gravity = false,
       .calibrates = Calibrates::biaxial_strength,
       .figures = biaxialFigures,
       .runs_note = "From `summary.csv`.",
       .setup = {},
       .runs_caveat = {},
       .sections = calibrationSection},
      {.name = "consolidation",
       .feels_gravity = true,
       .calibrates = Calibrates::nothing,
       .figures = cuttingFigures,  // the initial-stress figure is the cutting study's
       .runs_note = "From `summary.csv`.",
       .setup = {},
       .runs_caveat = {},
       .sections = {}},
  };
  return views;
}

const ScenarioView* findScenarioView(const std::string& scenario) {
  for (const auto& v : scenarioViews())
    if (v.name == scenario) return &v;
  return nullptr;
}

const ScenarioView& scenarioView(const std::string& scenario) {
  if (const ScenarioView* v = findScenarioView(scenario)) return *v;
  static const ScenarioView unknown = {.name = "",
                                       .feels_gravity = true,
                                       .calibrates = Calibrates::nothing,
                                       .figures = cuttingFigures,
                                       .runs_note = "From `summary.csv`.",
                                       .setup = {},
                                       .runs_caveat = {},
                                       .sections = {}};
  return unknown;
}

}  // namespace regolith::analysis
