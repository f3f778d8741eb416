#pragma once
// Field snapshots of a run as VTK XML files (VTK's own writers), each series indexed by a
// ParaView collection (.pvd) whose "timestep" is the blade displacement, so ParaView's time
// slider walks the cut. Every file is written to a temporary name and renamed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace regolith::studies {

// Per-disk fields at one instant (all vectors of the same length, in id order).
struct ParticleSnapshot {
  double time = 0;                // s
  double blade_displacement = 0;  // m
  double blade_speed = 0;         // m/s, the nominal cutting speed v
  double blade[4] = {0, 0, 0, 0}; // blade segment: tip x, tip y, top x, top y (m)
  double bin[2] = {0, 0};         // bin length, ground height (m)
  std::vector<std::uint32_t> id;
  std::vector<double> x, y, radius;
  std::vector<double> vx, vy;              // m/s
  std::vector<double> ux, uy;              // displacement since the cut began, m
  std::vector<double> rotation;            // since the cut began, rad (counter-clockwise)
  std::vector<int> coordination;           // contacts of the disk (disks and walls)
};

// Point data arrays: "id", "radius", "velocity" (3-vector), "speed_ratio" (|v| / v),
// "velocity_ratio" (3-vector v / v_blade), "displacement" (3-vector), "displacement_magnitude",
// "rotation", "coordination"; field data: "time", "blade_displacement", "blade_speed",
// "blade" (4), "bin" (2). Points at (x, y, 0), one vertex cell each.
void writeParticleSnapshot(const std::string& vtp_path, const ParticleSnapshot& s);

// Gridded maps over [x0, x0 + nx*cell] x [y0, y0 + ny*cell], cells x-fastest.
struct GridMap {
  double x0 = 0, y0 = 0, cell = 0;
  int nx = 0, ny = 0;
  double time = 0, blade_displacement = 0;
  std::vector<double> solid_fraction;  // exact disk area in the cell / cell area
  std::vector<double> void_ratio;      // (1 - solid) / solid; NaN where solid_fraction < 0.05
  std::vector<double> speed;           // area-weighted mean |v| of the disks in the cell, m/s; NaN if empty
};

// Exact area of the disk (xc, yc, r) inside the rectangle [x0, x1] x [y0, y1].
double diskAreaInRectangle(double xc, double yc, double r, double x0, double x1, double y0, double y1);

// Void ratio and speed maps of the disks on a grid of square cells of side `cell`.
GridMap gridMaps(const core::Particles& p, double x0, double y0, double x1, double y1, double cell);

// Cell data "solid_fraction", "void_ratio", "speed"; field data "time", "blade_displacement".
void writeGridMap(const std::string& vti_path, const GridMap& g);

// A .pvd collection: one DataSet per file (paths relative to the .pvd), timestep = `key`.
struct CollectionEntry {
  double key = 0;
  std::string file;
};
void writeCollection(const std::string& pvd_path, const std::vector<CollectionEntry>& entries);

}  // namespace regolith::studies
