#include "core/state_hash.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

#include <fmt/format.h>

namespace regolith::core {

std::uint64_t stateHash(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= b[k];
      h *= 1099511628211ull;
    }
  };
  for (std::size_t i : order) {
    mix(&p.id[i], sizeof(std::uint32_t));
    for (const double v : {p.x[i], p.y[i], p.vx[i], p.vy[i], p.w[i], p.theta[i]}) mix(&v, sizeof v);
  }
  return h;
}

std::string hexHash(std::uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace regolith::core
