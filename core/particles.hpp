#pragma once
// Disks as unit-thickness bodies in structure-of-arrays storage. Indices change when the
// store is re-sorted for locality; ids never do.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace regolith::core {

struct Particles {
  std::vector<std::uint32_t> id;
  std::vector<double> x, y;     // position, m
  std::vector<double> vx, vy;   // velocity, m/s
  std::vector<double> w;        // angular velocity, rad/s (counter-clockwise)
  std::vector<double> theta;    // accumulated rotation, rad
  std::vector<double> fx, fy;   // total force of the last evaluation, N per m of thickness
  std::vector<double> tq;       // total torque of the last evaluation
  std::vector<double> r;        // radius, m
  std::vector<double> m;        // mass, kg per m of thickness: rho pi r^2 t
  std::vector<double> inv_m;    // 1/m, 0 for a disk whose translation is prescribed
  std::vector<double> inv_i;    // 1/I with I = m r^2 / 2, 0 for prescribed rotation

  std::size_t size() const { return id.size(); }
  void reserve(std::size_t n);

  // Appends a disk at rest; returns its index.
  std::size_t add(std::uint32_t pid, double px, double py, double radius, double density,
                  double thickness = 1.0);

  // Prescribes a disk's motion: its velocity (angular velocity) is kept as set.
  void fixTranslation(std::size_t i) { inv_m[i] = 0.0; }
  void fixRotation(std::size_t i) { inv_i[i] = 0.0; }

  // Reorders every array: new index k holds what old index order[k] held (an order naming only
  // some indices keeps only those).
  void permute(const std::vector<std::size_t>& order);

  double minMass() const;
  double maxRadius() const;
  double minRadius() const;
};

}  // namespace regolith::core
