#pragma once
// Perceptually uniform colour (viridis) for maps and for telling series apart.
#include <array>

class vtkLookupTable;

namespace regolith::analysis {

using Rgb = std::array<double, 3>;  // components in [0, 1]

// Viridis at t in [0, 1] (clamped): linear in sRGB between matplotlib's control points.
Rgb viridis(double t);

// A lookup table over [lo, hi]: smooth (256 entries) when bands == 0, else `bands` flat
// colour bands (the paper's Fig. 12 draws velocity in five). NaN is drawn light grey.
vtkLookupTable* newViridisTable(double lo, double hi, int bands);

// The colour of series i of n (viridis without its lightest end, which is hard to see on white).
Rgb seriesColour(int i, int n);

}  // namespace regolith::analysis
