#include "tables/bodies.hpp"

#include <fmt/format.h>

namespace regolith::tables {

const std::vector<Body>& knownBodies() {
  static const std::vector<Body> bodies{
      {"mercury", 3.70},  {"venus", 8.87},  {"earth", 9.8},      {"moon", 1.62},     {"mars", 3.71},
      {"phobos", 0.0057}, {"deimos", 0.003}, {"ceres", 0.28},    {"vesta", 0.25},    {"io", 1.796},
      {"europa", 1.314},  {"ganymede", 1.428}, {"callisto", 1.235}, {"titan", 1.352}, {"enceladus", 0.113},
  };
  return bodies;
}

const Body* findBody(std::string_view name) {
  for (const Body& b : knownBodies())
    if (b.name == name) return &b;
  return nullptr;
}

std::optional<std::string> bodyOfGravityFactor(double factor) {
  for (const Body& b : knownBodies())
    if (gravityFactor(b) == factor) return std::string(b.name);
  return std::nullopt;
}

std::string knownBodyNames() {
  std::vector<std::string_view> names;
  for (const Body& b : knownBodies()) names.push_back(b.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace regolith::tables
