#pragma once
// `regolith figures DIR`: the study's plots (VTK charts) and tiled field maps as PNG files in
// DIR/figures, one figure a file; the report embeds them. Cutting studies get the paper's
// Figs. 7-23; the calibration studies (biaxial, repose) their own.
#include <string>
#include <vector>

#include "analysis/charts.hpp"
#include "analysis/paper_reference.hpp"
#include "analysis/study_data.hpp"

namespace regolith::analysis {

struct FigureFile {
  std::string name;     // file name inside the figures folder
  std::string caption;  // what it shows, with the paper's figure numbers
};

struct FigureOptions {
  int panel_width = 800, panel_height = 520;
  int tile_width = 760, tile_height = 330;  // one field-map tile
  bool fields = true;                       // the tiled snapshot maps (the slowest part)
  std::string reference_dir;                // the paper's values; empty: data/paper
  std::string only;                         // runFigures: draw these runs only (onlyRuns)
};

// Writes every figure the study's files allow into `out_dir`; returns them in report order.
// A figure whose inputs are missing is skipped with a warning, never an error.
std::vector<FigureFile> writeFigures(const StudyData& study, const std::string& out_dir,
                                     const FigureOptions& options = {});

// Each scenario's figures (scenario_views), added to `written`: the paper's Figs. 7-23 and the
// initial stress for cutting studies, the slope for repose, stress-strain and envelope for biaxial.
void cuttingFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                    std::vector<FigureFile>& written);
void reposeFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                   std::vector<FigureFile>& written);
void biaxialFigures(const StudyData& s, const std::string& out_dir, const FigureOptions& o,
                    std::vector<FigureFile>& written);

// The runs whose snapshots the field maps (Figs. 10-12) draw at gravity g, one per environment in
// the study's order: the first seed whose runs in every environment kept their snapshots (a
// twin pair on one ground), else per environment the first run that kept them (records carry
// no VTK files, so a run copied in from them has none). Environments with none are left out.
std::vector<const StudyRun*> fieldMapRuns(const StudyData& s, double g);

// The figures the report lists for a study (those present in `figures_dir`).
std::vector<FigureFile> listFigures(const std::string& figures_dir);

// Mean and sample sd over equally long series (per index); sd 0 for one series.
void meanOverSeries(const std::vector<std::vector<double>>& series, std::vector<double>& mean,
                    std::vector<double>& sd);

// What a repose study's figure is drawn against: the damping where the study sweeps it, else the
// gate's Froude number (repose_lift.toml), else, at one gravity, a model choice swept
// (material.rolling_kappa, or a word-valued one such as material.lever_arm, whose values are
// drawn at 0, 1, ... and named on the axis), else gravity.
struct ReposeAxis {
  enum class Kind { damping, froude, gravity, choice } kind;
  std::string column;  // the summary column plotted along x; empty for gravity
  std::string label;   // the x axis's title
  std::string file;    // repose_damping.png, repose_froude.png, repose_gravity.png or repose_choices.png
  std::vector<std::string> words;      // a word-valued choice's values, in the study's order
  double at(const StudyRun& r) const;  // where run r sits on it
};
ReposeAxis reposeAxis(const StudyData& s);

// The repose figure's panel: per group (environment, gravity unless plotted, other axes) the
// mean of the settled seeds with +/- 1 sd bars, a thin tinted line per seed where seeds are
// paired across x, crosses for runs that had not settled, and the paper's values; along `axis`
// (reposeAxis(s), passed in so that the caller names the file from the same choice).
ChartPanel reposePanel(const StudyData& s, const ReposeAxis& axis, const PaperCalibration& paper);

int runFigures(const std::string& dir, const std::string& out_dir, const FigureOptions& options);

}  // namespace regolith::analysis
