#include "analysis/colormap.hpp"

#include <algorithm>
#include <cmath>

#include <vtkLookupTable.h>

namespace regolith::analysis {
namespace {
// matplotlib's viridis at t = 0, 1/8, ..., 1.
constexpr unsigned char kViridis[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},
                                          {49, 104, 142}, {38, 130, 142}, {31, 158, 137},
                                          {53, 183, 121}, {109, 205, 89}, {253, 231, 37}};
}  // namespace

Rgb viridis(double t) {
  if (!(t >= 0)) t = 0;  // NaN too
  t = std::min(t, 1.0);
  const double s = t * 8.0;
  const int i = std::min(static_cast<int>(s), 7);
  const double f = s - i;
  Rgb c{};
  for (int k = 0; k < 3; ++k) c[k] = ((1 - f) * kViridis[i][k] + f * kViridis[i + 1][k]) / 255.0;
  return c;
}

vtkLookupTable* newViridisTable(double lo, double hi, int bands) {
  auto* lut = vtkLookupTable::New();
  const int n = bands > 0 ? bands : 256;
  lut->SetNumberOfTableValues(n);
  lut->SetTableRange(lo, hi > lo ? hi : lo + 1e-12);
  for (int i = 0; i < n; ++i) {
    const Rgb c = viridis(n == 1 ? 0.5 : static_cast<double>(i) / (n - 1));
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  lut->SetNanColor(0.85, 0.85, 0.85, 1.0);
  lut->SetBelowRangeColor(viridis(0)[0], viridis(0)[1], viridis(0)[2], 1.0);
  lut->SetAboveRangeColor(viridis(1)[0], viridis(1)[1], viridis(1)[2], 1.0);
  lut->UseBelowRangeColorOff();
  lut->UseAboveRangeColorOff();
  lut->Build();
  // Build() may rewrite the ramp for some settings; the table values are what we set.
  for (int i = 0; i < n; ++i) {
    const Rgb c = viridis(n == 1 ? 0.5 : static_cast<double>(i) / (n - 1));
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  return lut;
}

Rgb seriesColour(int i, int n) {
  return viridis(n <= 1 ? 0.0 : 0.85 * static_cast<double>(i) / (n - 1));
}

}  // namespace regolith::analysis
