#pragma once
// A hash of the dynamic state (positions, velocities, rotations, in id order) for checking
// bit identity between runs: FNV-1a 64 over the raw bytes.
#include <cstdint>
#include <string>

#include "core/particles.hpp"

namespace regolith::core {

std::uint64_t stateHash(const Particles& p);
std::string hexHash(std::uint64_t h);

}  // namespace regolith::core
