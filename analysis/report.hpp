#pragma once
// `regolith report DIR`: DIR/report.md and DIR/report.html (images inline) with the manifest
// summary, the study tables, every figure and this study beside the paper's values we hold.
#include <optional>
#include <string>
#include <vector>

namespace regolith::analysis {

// One piece of the report, rendered to Markdown and to HTML alike.
struct ReportBlock {
  enum Kind { heading, paragraph, table, image, code } kind = paragraph;
  int level = 2;
  std::string text;  // heading / paragraph / code text; image caption
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string path;  // image path relative to the report
  std::string lang;  // code: the Markdown fence's language
};

// The blocks a report is made of.
ReportBlock heading(const std::string& text, int level = 2);
ReportBlock para(const std::string& text);
ReportBlock table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);

std::string toMarkdown(const std::vector<ReportBlock>& blocks);
// `base` is the folder image paths are relative to (their bytes are inlined as base64).
std::string toHtml(const std::vector<ReportBlock>& blocks, const std::string& base);

std::string base64(const std::string& bytes);

// Rankine passive force on a smooth vertical blade per metre (docs/procedures.md §5):
// P = 1/2 gamma z^2 Kp + 2 c z sqrt(Kp), Kp = tan^2(45 deg + phi/2); gamma in N/m^3, c in Pa.
double rankinePassive(double gamma, double depth, double phi_deg, double cohesion);

// Signed relative difference (ours - paper) / paper as "+3.2 %"; "-" when undefined.
std::string percentDifference(double ours, double paper);

struct ReportOptions {
  std::string reference_dir;  // data/paper (the paper's values); empty: the built-in default
  bool draw_missing_figures = true;
};

struct StudyData;
// The report's table of runs: id, environment, g (where the scenario feels gravity), seed, the
// other swept axes in manifest order, then the scenario's result columns.
ReportBlock runsTable(const StudyData& s);

// Repose studies that sweep a damping ratio: each environment and gravity's angles seed by seed,
// with each seed's slope against damping and whether the seeds' mean slope shows a rise
// (calibration.hpp's dampingTrends), how steep a rise is ruled out where none is detected, and,
// with slopes at two or more gravities, every gravity together (pooledDampingTrends). Empty when
// no damping axis has two values.
std::vector<ReportBlock> dampingTrendSection(const StudyData& s);

// Repose studies at two or more gravities: each seed's angle at each gravity (averaged over the
// dampings it has at all of them), its slope against log10 g, and whether the seeds' mean
// slope shows a dependence on gravity (calibration.hpp's gravityTrends). Empty otherwise.
std::vector<ReportBlock> gravityTrendSection(const StudyData& s);

// Repose and biaxial studies that sweep a model choice: "Model choices, run by run", each choice's runs
// beside the runs at the axis's first value that match them in all else, the mean difference
// and its t test (calibration.hpp's choiceEffects). Empty otherwise.
std::vector<ReportBlock> choiceEffectSection(const StudyData& s);

// The scenarios' own parts of the report (scenario_views holds which scenario has which).
// Cutting: the cut's set-up in one line; the runs with no initial peak, named; the paper's
// cutting results row by row with the Table 2 stresses; the earthmoving equations beside ours.
std::optional<ReportBlock> cutSetupNote(const StudyData& s);
std::optional<ReportBlock> peaksNotFoundNote(const StudyData& s);
std::vector<ReportBlock> paperSection(const StudyData& s, const std::string& ref);
std::vector<ReportBlock> earthmovingSection(const StudyData& s, const std::string& ref);
// The vdW increment of the initial peak, DEM beside the equation under the project's envelopes,
// the paper's Table 3 and its Section 5.1 (a terrestrial apparent cohesion): which reading the
// DEM follows.
std::vector<ReportBlock> cohesionReadingsSection(const StudyData& s, const std::string& ref);
// The heap each cut pushed up, as the equation's surcharge, beside the force at the end of the
// cut (the last `kLateTravel` of travel), where the heap is the one measured.
inline constexpr double kLateTravel = 0.02;  // m
std::vector<ReportBlock> heapSurchargeSection(const StudyData& s, const std::string& ref);
// The moment arm through the cut (M_tip / F_x over early and late windows of travel) beside
// where a curved failure's pressure on a vertical blade acts.
std::vector<ReportBlock> momentArmSection(const StudyData& s, const std::string& ref);
// Repose: the runs whose face stood, named. Repose and biaxial: each choice of the swept model
// parameters beside the paper's angle or envelope, and which comes closest.
std::optional<ReportBlock> stoodRunsNote(const StudyData& s);
std::vector<ReportBlock> calibrationSection(const StudyData& s, const std::string& ref);

int runReport(const std::string& dir, const ReportOptions& options);

}  // namespace regolith::analysis
