#pragma once
// Disks as a LAMMPS data file (`atom_style sphere`, 2D: z = 0), so that regolith and LAMMPS can
// start from the very same ground: positions, radii, densities, velocities and spins.
#include <string>
#include <vector>

#include "core/particles.hpp"

namespace regolith::core {

struct LammpsBox {
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = -0.5, zhi = 0.5;
};

// One disk as the data file holds it (SI units: m, kg/m^3, m/s, rad/s).
struct LammpsDisk {
  std::uint32_t id = 0;
  double diameter = 0, density = 0, x = 0, y = 0, vx = 0, vy = 0, wz = 0;
};

struct LammpsData {
  LammpsBox box;
  std::vector<LammpsDisk> disks;
};

// The disks of `p` (densities: `density`), their velocities and spins, in `box`. Numbers with
// 17 significant digits (read back to the bit); a temporary file renamed into place.
void writeLammpsData(const std::string& path, const Particles& p, double density, const LammpsBox& box,
                     const std::string& title);

// Reads what LAMMPS's `write_data` or writeLammpsData writes for `atom_style sphere`: the header
// counts and box, the Atoms section (id type diameter density x y z [ix iy iz]) and, if
// present, Velocities (id vx vy vz wx wy wz). Other sections are skipped. Throws naming the
// file and line on malformed input, a count that does not match, or a disk off the z = 0 plane.
LammpsData readLammpsData(const std::string& path);

}  // namespace regolith::core
