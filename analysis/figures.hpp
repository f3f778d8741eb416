#pragma once
// `regolith figures DIR`: the study's plots (VTK charts) and tiled field maps as PNG files in
// DIR/figures, one figure a file; the report embeds them. Cutting studies get the paper's
// Figs. 7-23; the calibration studies (biaxial, repose) their own.
#include <string>
#include <vector>

#include "study_data.hpp"

namespace regolith {

struct FigureFile {
  std::string name;     // file name inside the figures folder
  std::string caption;  // what it shows, with the paper's figure numbers
};

struct FigureOptions {
  int panel_width = 800, panel_height = 520;
  int tile_width = 760, tile_height = 330;  // one field-map tile
  bool fields = true;                       // the tiled snapshot maps (the slowest part)
  std::string reference_dir;                // the paper's values; empty: ../shared/reference
};

// Writes every figure the study's files allow into `out_dir`; returns them in report order.
// A figure whose inputs are missing is skipped with a warning, never an error.
std::vector<FigureFile> writeFigures(const StudyData& study, const std::string& out_dir,
                                     const FigureOptions& options = {});

// The figures the report lists for a study (those present in `figures_dir`).
std::vector<FigureFile> listFigures(const std::string& figures_dir);

// Mean and sample sd over equally long series (per index); sd 0 for one series.
void meanOverSeries(const std::vector<std::vector<double>>& series, std::vector<double>& mean,
                    std::vector<double>& sd);

int runFigures(const std::string& dir, const std::string& out_dir, const FigureOptions& options);

}  // namespace regolith
