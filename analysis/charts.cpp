#include "analysis/charts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotBar.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "analysis/headless.hpp"

namespace regolith::analysis {
namespace {

vtkSmartPointer<vtkTable> xyTable(const std::vector<double>& x, const std::vector<double>& y) {
  auto t = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> ax, ay;
  ax->SetName("x");
  ay->SetName("y");
  t->AddColumn(ax);
  t->AddColumn(ay);
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) ++n;
  t->SetNumberOfRows(static_cast<vtkIdType>(n));
  vtkIdType k = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      t->SetValue(k, 0, x[i]);
      t->SetValue(k, 1, y[i]);
      ++k;
    }
  return t;
}

// VTK 9.1's chart text under Mesa misdraws two sizes: at 16 px a stray copy of a string's top
// half beneath it, at 15 px the left edge of a right-aligned tick label's first digit (the y
// axis's "2400" read "|400"). 14 px draws cleanly.
int textSize(int px) {
  return (px == 16 || px == 15) ? 14 : px;
}

unsigned char byte(double c) {
  return static_cast<unsigned char>(std::clamp(c, 0.0, 1.0) * 255 + 0.5);
}

int markerStyle(PlotSeries::Marker m) {
  switch (m) {
    case PlotSeries::Marker::diamond:
      return vtkPlotPoints::DIAMOND;
    case PlotSeries::Marker::cross:
      return vtkPlotPoints::CROSS;
    case PlotSeries::Marker::square:
      return vtkPlotPoints::SQUARE;
    case PlotSeries::Marker::circle:
      break;
  }
  return vtkPlotPoints::CIRCLE;
}

void styleAxis(vtkAxis* a, const std::string& title, int font) {
  a->SetTitle(title);
  a->GetTitleProperties()->SetFontSize(textSize(font));
  a->GetTitleProperties()->SetColor(0, 0, 0);
  a->GetTitleProperties()->BoldOff();
  a->GetLabelProperties()->SetFontSize(textSize(font - 2));
  a->GetLabelProperties()->SetColor(0, 0, 0);
}

RgbImage drawPanel(const ChartPanel& p, int width, int height) {
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkRenderWindow* win = view->GetRenderWindow();
  win->SetOffScreenRendering(1);
  win->SetSize(width, height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  const int font = std::max(11, std::min(width, height) / 32);
  chart->SetTitle(p.title);
  chart->GetTitleProperties()->SetFontSize(textSize(font + 2));
  chart->GetTitleProperties()->SetColor(0, 0, 0);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), p.xlabel, font);
  styleAxis(chart->GetAxis(vtkAxis::LEFT), p.ylabel, font);
  chart->SetBarWidthFraction(0.6f);

  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo;
  for (const auto& s : p.series)
    for (double v : s.x)
      if (std::isfinite(v)) xlo = std::min(xlo, v), xhi = std::max(xhi, v);

  for (const auto& s : p.series) {
    auto table = xyTable(s.x, s.y);
    if (table->GetNumberOfRows() == 0) continue;
    const unsigned char r = byte(s.colour[0]), g = byte(s.colour[1]), b = byte(s.colour[2]);
    vtkPlot* plot = nullptr;
    if (p.bars) {
      plot = chart->AddPlot(vtkChart::BAR);
    } else {
      // One point makes no line (VTK reports an error painting one): it is drawn as a marker.
      const bool line = s.line && table->GetNumberOfRows() > 1;
      plot = chart->AddPlot(line ? vtkChart::LINE : vtkChart::POINTS);
      auto* pts = vtkPlotPoints::SafeDownCast(plot);
      if (pts != nullptr && (s.markers || !line)) {
        pts->SetMarkerStyle(markerStyle(s.marker));
        pts->SetMarkerSize(static_cast<float>(3 * s.width + 3));
      }
    }
    plot->SetInputData(table, 0, 1);
    plot->SetColor(r, g, b, 255);
    plot->SetWidth(static_cast<float>(s.width));
    if (s.dashed) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    plot->SetLabel(s.label.empty() ? std::string(" ") : s.label);
    plot->SetLegendVisibility(!s.label.empty());
    plot->SetTooltipLabelFormat("");

    // Error bars: vertical segments with short caps.
    const double cap = 0.012 * (xhi > xlo ? xhi - xlo : 1.0);
    for (std::size_t i = 0; i < s.yerr.size() && i < s.x.size() && i < s.y.size(); ++i) {
      const double e = s.yerr[i];
      if (!(e > 0) || !std::isfinite(s.y[i]) || !std::isfinite(s.x[i])) continue;
      const double x = s.x[i], y0 = s.y[i] - e, y1 = s.y[i] + e;
      for (const auto& seg :
           {std::vector<double>{x, x, y0, y1}, std::vector<double>{x - cap, x + cap, y0, y0},
            std::vector<double>{x - cap, x + cap, y1, y1}}) {
        vtkPlot* eb = chart->AddPlot(vtkChart::LINE);
        eb->SetInputData(xyTable({seg[0], seg[1]}, {seg[2], seg[3]}), 0, 1);
        eb->SetColor(p.bars ? 0 : r, p.bars ? 0 : g, p.bars ? 0 : b, 255);
        eb->SetWidth(1.5f);
        eb->SetLegendVisibility(false);
      }
    }
  }
  if (p.zero_line && xhi >= xlo) {
    vtkPlot* z = chart->AddPlot(vtkChart::LINE);
    const double pad = p.bars ? 0.5 : 0.0;
    z->SetInputData(xyTable({xlo - pad, xhi + pad}, {0, 0}), 0, 1);
    z->SetColor(90, 90, 90, 255);
    z->SetWidth(1.0f);
    z->SetLegendVisibility(false);
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  if (!p.ticks.empty()) {
    vtkNew<vtkDoubleArray> pos;
    vtkNew<vtkStringArray> lab;
    for (std::size_t i = 0; i < p.ticks.size(); ++i) {
      pos->InsertNextValue(p.ticks[i]);
      lab->InsertNextValue(i < p.tick_labels.size() ? p.tick_labels[i] : "");
    }
    bottom->SetCustomTickPositions(pos, lab);
  }
  if (p.fixed_x) {
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(p.x_min, p.x_max);
  }
  if (p.fixed_y) {
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    left->SetBehavior(vtkAxis::FIXED);
    left->SetRange(p.y_min, p.y_max);
  }
  bool labelled = false;
  for (const auto& s : p.series) labelled = labelled || !s.label.empty();
  chart->SetShowLegend(p.legend && labelled);
  if (p.legend && labelled) {
    chart->GetLegend()->GetLabelProperties()->SetFontSize(textSize(font - 1));
    chart->GetLegend()->GetLabelProperties()->SetColor(0, 0, 0);
    chart->GetLegend()->SetHorizontalAlignment(p.legend_right ? vtkChartLegend::RIGHT
                                                              : vtkChartLegend::LEFT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  }
  RgbImage im = captureWindow(win);
  win->Finalize();
  return im;
}

}  // namespace

RgbImage drawCharts(const std::vector<ChartPanel>& panels, int panel_width, int panel_height,
                    int columns) {
  ensureDisplay();
  std::vector<RgbImage> images;
  for (const auto& p : panels) images.push_back(drawPanel(p, panel_width, panel_height));
  return tileImages(images, columns);
}

Rgb environmentColour(const std::string& environment) {
  if (environment == "terrestrial") return viridis(0.22);
  if (environment == "lunar") return viridis(0.72);
  return {0.4, 0.4, 0.4};
}

Rgb lighter(Rgb colour) {
  for (double& c : colour) c = 0.5 * (c + 1.0);
  return colour;
}

Rgb paperColour(const std::string& environment) {
  if (environment == "lunar") return {0.93, 0.45, 0.10};  // orange
  return {0.80, 0.12, 0.15};                              // red
}

}  // namespace regolith::analysis
