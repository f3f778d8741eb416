#pragma once
// A bed of disks as CSV (`id,x,y,radius`, metres): the benchmark beds.
#include <string>

#include "core/particles.hpp"

namespace regolith::core {

// Throws std::runtime_error naming the file and line on malformed input.
Particles loadBedCsv(const std::string& path, double density, double thickness = 1.0);

// Writes every disk with 17 significant digits (read back to the bit), to a temporary file
// renamed into place, so a reader never sees half a bed.
void saveBedCsv(const std::string& path, const Particles& p);

}  // namespace regolith::core
