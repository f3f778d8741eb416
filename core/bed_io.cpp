#include "core/bed_io.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace regolith::core {

Particles loadBedCsv(const std::string& path, double density, double thickness) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::string line;
  std::size_t line_no = 0;
  if (!std::getline(in, line) || line.rfind("id,x,y,radius", 0) != 0)
    throw std::runtime_error(fmt::format("{}:1: expected the header 'id,x,y,radius'", path));
  ++line_no;
  Particles p;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    double v[4];
    std::string_view rest(line);
    for (int k = 0; k < 4; ++k) {
      const auto comma = rest.find(',');
      const std::string_view field = rest.substr(0, comma);
      const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v[k]);
      if (ec != std::errc() || ptr != field.data() + field.size() || (k < 3 && comma == rest.npos))
        throw std::runtime_error(fmt::format("{}:{}: expected 4 numbers 'id,x,y,radius', got '{}'",
                                             path, line_no, line));
      rest = comma == rest.npos ? std::string_view() : rest.substr(comma + 1);
    }
    if (!(v[3] > 0.0))
      throw std::runtime_error(fmt::format("{}:{}: radius must be positive", path, line_no));
    p.add(static_cast<std::uint32_t>(v[0]), v[1], v[2], v[3], density, thickness);
  }
  return p;
}

void saveBedCsv(const std::string& path, const Particles& p) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp));
    out << "id,x,y,radius\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      out << fmt::format("{},{:.17g},{:.17g},{:.17g}\n", p.id[i], p.x[i], p.y[i], p.r[i]);
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace regolith::core
