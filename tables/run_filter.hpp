#pragma once
// The --only filter of `regolith run` and `regolith figures`: comma-separated terms, each a
// run-id prefix or axis=value; a run matches when it matches every term.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::tables {

// A term that names no sweep axis of the study: a usage error (`regolith` exits 2).
struct OnlyFilterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OnlyTerm {
  std::string axis;   // empty: `value` is a run-id prefix
  std::string value;
};
std::vector<OnlyTerm> parseOnlyFilter(const std::string& filter);

// `value_of(axis)` is the run's value on a swept axis, nullopt when the study has no such axis
// (an OnlyFilterError naming it). Numbers compare by value, so gravity=1 matches 1.0.
bool matchesOnlyFilter(const std::string& run_id,
                       const std::function<std::optional<std::string>(const std::string&)>& value_of,
                       const std::vector<OnlyTerm>& terms);

}  // namespace regolith::tables
