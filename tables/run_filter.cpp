#include "tables/run_filter.hpp"

#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

namespace regolith::tables {

std::vector<OnlyTerm> parseOnlyFilter(const std::string& filter) {
  std::vector<OnlyTerm> terms;
  std::stringstream ss(filter);
  std::string term;
  while (std::getline(ss, term, ',')) {
    if (term.empty()) continue;
    const auto eq = term.find('=');
    if (eq == std::string::npos)
      terms.push_back({"", term});
    else
      terms.push_back({term.substr(0, eq), term.substr(eq + 1)});
  }
  return terms;
}

bool matchesOnlyFilter(const std::string& run_id,
                       const std::function<std::optional<std::string>(const std::string&)>& value_of,
                       const std::vector<OnlyTerm>& terms) {
  for (const OnlyTerm& t : terms) {
    if (t.axis.empty()) {
      if (run_id.rfind(t.value, 0) != 0) return false;
      continue;
    }
    const std::optional<std::string> have = value_of(t.axis);
    if (!have) throw OnlyFilterError(fmt::format("--only: '{}' is not a sweep axis", t.axis));
    char* end = nullptr;
    const double a = std::strtod(have->c_str(), &end), b = std::strtod(t.value.c_str(), nullptr);
    if (!(*have == t.value || (end && *end == 0 && !have->empty() && a == b))) return false;
  }
  return true;
}

}  // namespace regolith::tables
