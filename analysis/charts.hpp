#pragma once
// Plots drawn with VTK's chart classes (vtkChartXY in a vtkContextView, off-screen): one panel
// per chart, panels tiled into one image. Error bars are drawn as vertical segments.
#include <string>
#include <vector>

#include "analysis/colormap.hpp"
#include "analysis/image.hpp"

namespace regolith::analysis {

struct PlotSeries {
  enum class Marker { circle, diamond, cross, square };
  std::string label;               // empty: not in the legend
  std::vector<double> x, y, yerr;  // yerr empty or one per point (sample sd; <= 0: none)
  Rgb colour{0, 0, 0};
  bool line = true, markers = false, dashed = false;
  Marker marker = Marker::circle;  // where markers are drawn
  double width = 2.0;
};

struct ChartPanel {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  bool bars = false;          // series drawn as bars (x: category positions)
  std::vector<double> ticks;  // custom x ticks (with tick_labels)
  std::vector<std::string> tick_labels;
  bool fixed_x = false;
  double x_min = 0, x_max = 0;
  bool fixed_y = false;
  double y_min = 0, y_max = 0;  // y_min > y_max draws the axis downwards (depth)
  bool legend = true;
  bool legend_right = false;  // top-right instead of top-left, where the data leave room
  bool zero_line = false;     // a thin y = 0 line (shares, signed quantities)
};

// Each panel panel_width x panel_height pixels; `columns` panels a row.
RgbImage drawCharts(const std::vector<ChartPanel>& panels, int panel_width, int panel_height,
                    int columns);

// The colours that tell the environments apart in every figure.
Rgb environmentColour(const std::string& environment);
// A colour halfway to white: a second line of the same environment.
Rgb lighter(Rgb colour);

// The paper's values (reds, apart from the viridis of our series), per environment.
Rgb paperColour(const std::string& environment);

}  // namespace regolith::analysis
