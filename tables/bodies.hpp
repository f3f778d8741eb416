#pragma once
// Bodies a manifest may name in place of a gravity factor (`gravity = ["moon", "mars"]`): their
// surface gravity, and the factor it resolves to, g / 9.8 m/s^2 (the paper's 1 g, so "earth"
// is 1 exactly). Runs record the factor in their parameters and the name in run.json
// ("gravity_body"); a name and its factor written as a number are the same run.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace regolith::tables {

struct Body {
  std::string_view name;
  double surface_gravity;  // m/s^2, at the equator (NASA planetary and satellite fact sheets)
};

inline constexpr double kOneG = 9.8;  // m/s^2 per gravity factor, as in the paper

const std::vector<Body>& knownBodies();
const Body* findBody(std::string_view name);
inline double gravityFactor(const Body& b) { return b.name == "earth" ? 1.0 : b.surface_gravity / kOneG; }
// The body whose factor this is, exactly; none for any other number.
std::optional<std::string> bodyOfGravityFactor(double factor);
// "moon, mars, ..." for messages.
std::string knownBodyNames();

}  // namespace regolith::tables
