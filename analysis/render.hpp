#pragma once
// Field maps of a cutting snapshot, drawn off-screen with VTK: disks at their true radius (or the
// gridded void-ratio map), a viridis colour map and bar, the blade and the bin, equal axes.
#include <string>

#include "analysis/image.hpp"

namespace regolith::analysis {

enum class Field { displacement, velocity, void_ratio, coordination };
Field parseField(const std::string& name);  // throws std::invalid_argument
std::string fieldName(Field f);

struct RenderOptions {
  Field field = Field::displacement;
  int width = 1400, height = 560;
  bool has_range =
      false;  // else the field's default (velocity 0:1, void ratio 0.1:0.4, data range)
  double lo = 0, hi = 0;
  int bands = -1;        // colour bands; 0 smooth; -1 the field's default (velocity 5, else 0)
  bool contour = false;  // void ratio: draw the line e = contour_value
  double contour_value = 0.21;
  std::string title;  // empty: run, gravity, environment, blade displacement from the files
};

// One snapshot with what is known about its run: the particle file, its sibling map file
// (particles_NNN.vtp <-> maps_NNN.vti) and run.json two folders up, where they exist.
struct SnapshotFiles {
  std::string particles, maps;
  std::string run_id, gravity, environment;
};
SnapshotFiles locateSnapshot(const std::string& path);

// The range the field's values span in this snapshot (for shared colour scales across tiles).
void fieldDataRange(const SnapshotFiles& files, Field field, double& lo, double& hi);

RgbImage renderSnapshot(const SnapshotFiles& files, const RenderOptions& options);

// `regolith render`: returns the exit status.
int runRender(const std::string& snapshot, const std::string& out, const RenderOptions& options);

// "WxH" -> width, height; "MIN:MAX" -> lo, hi. Throw std::invalid_argument.
void parseSize(const std::string& text, int& width, int& height);
void parseRange(const std::string& text, double& lo, double& hi);

}  // namespace regolith::analysis
