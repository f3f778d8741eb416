#pragma once
// Reading a bed of disks from CSV (`id,x,y,radius`, metres), as ../shared/bench ships it.
#include <string>

#include "particles.hpp"

namespace regolith {

// Throws std::runtime_error naming the file and line on malformed input.
Particles loadBedCsv(const std::string& path, double density, double thickness = 1.0);

}  // namespace regolith
