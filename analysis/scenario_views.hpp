#pragma once
// How the analysis reads each scenario's outputs, declared once: whether its runs feel
// gravity, what it calibrates against the paper, its figures, and its parts of the report (the
// set-up line, the note above and under the runs table, the sections after the figures).
// Figures, report and calibration ask this table instead of comparing scenario names. (The
// runner's table, studies/scenario_table, says how a scenario runs; analysis reads outputs
// only, so it keeps its own.)
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/figures.hpp"
#include "analysis/report.hpp"
#include "analysis/study_data.hpp"

namespace regolith::analysis {

// What a scenario's runs are held against among the paper's calibration values.
enum class Calibrates { nothing, repose_angle, biaxial_strength };

struct ScenarioView {
  std::string name;
  bool feels_gravity = true;  // a run's gravity is part of what it is (biaxial: the walls hold it)
  Calibrates calibrates = Calibrates::nothing;
  // Adds the study's figures to `written`; each figure guarded (one that fails is skipped).
  std::function<void(const StudyData&, const std::string& out_dir, const FigureOptions&,
                     std::vector<FigureFile>& written)>
      figures;
  std::string runs_note;  // the paragraph above the report's runs table
  std::function<std::optional<ReportBlock>(const StudyData&)> setup;        // before the manifest
  std::function<std::optional<ReportBlock>(const StudyData&)> runs_caveat;  // under the runs table
  std::function<std::vector<ReportBlock>(const StudyData&, const std::string& reference_dir)>
      sections;  // after the figures
};

const std::vector<ScenarioView>& scenarioViews();
const ScenarioView* findScenarioView(const std::string& scenario);  // nullptr: not in the table
// The view of `scenario`; one the table does not know gets the cutting study's figures tried on
// it (runFigures says so) and the plain report.
const ScenarioView& scenarioView(const std::string& scenario);

}  // namespace regolith::analysis
