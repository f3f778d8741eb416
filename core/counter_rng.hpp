#pragma once
// Counter-based random numbers (as HOOMD keys them by seed, stream and counter): the k-th
// draw of a stream is a pure function of (seed, stream, k), whatever the order of draws.
#include <cstdint>

namespace regolith::core {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) with 53 random bits.
inline double counterUniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t k) {
  const std::uint64_t h = splitmix64(splitmix64(seed ^ splitmix64(stream)) ^ k);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace regolith::core
