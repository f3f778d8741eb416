#include "core/lammps_data.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace regolith::core {

void writeLammpsData(const std::string& path, const Particles& p, double density, const LammpsBox& box,
                     const std::string& title) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp));
    out << "LAMMPS data file: " << title << "\n\n";
    out << fmt::format("{} atoms\n1 atom types\n\n", p.size());
    out << fmt::format("{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n\n", box.xlo,
                       box.xhi, box.ylo, box.yhi, box.zlo, box.zhi);
    out << "Atoms # sphere\n\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      out << fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} 0\n", p.id[i], 2 * p.r[i], density, p.x[i], p.y[i]);
    out << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      out << fmt::format("{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", p.id[i], p.vx[i], p.vy[i], p.w[i]);
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::filesystem::rename(tmp, path);
}

namespace {

std::string stripComment(const std::string& line) {
  const auto hash = line.find('#');
  return hash == std::string::npos ? line : line.substr(0, hash);
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

std::vector<double> numbers(const std::string& s, std::size_t want_min, const std::string& path, std::size_t line_no,
                            const std::string& what) {
  std::istringstream in(s);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size())
      throw std::runtime_error(fmt::format("{}:{}: {}: '{}' is not a number", path, line_no, what, tok));
    v.push_back(x);
  }
  if (v.size() < want_min)
    throw std::runtime_error(fmt::format("{}:{}: {}: expected at least {} numbers, got {}", path, line_no, what,
                                         want_min, v.size()));
  return v;
}

}  // namespace

LammpsData readLammpsData(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  LammpsData d;
  std::string line;
  std::size_t line_no = 1;
  std::getline(in, line);  // the title line
  long long n_atoms = -1;
  std::string section;
  std::map<std::uint32_t, std::size_t> index;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string text = stripComment(line);
    if (blank(text)) continue;
    std::istringstream words(text);
    std::string first;
    words >> first;
    // A section keyword starts with a letter; a data or header line with a number or sign.
    if (std::isalpha(static_cast<unsigned char>(first[0]))) {
      section = first;
      if (section != "Atoms" && section != "Velocities" && n_atoms < 0)
        throw std::runtime_error(fmt::format("{}:{}: section '{}' before the header's atom count", path, line_no, section));
      if (section == "Atoms") {
        const auto style = line.find('#');
        if (style != std::string::npos && line.find("sphere", style) == std::string::npos)
          throw std::runtime_error(fmt::format("{}:{}: Atoms section is not atom_style sphere", path, line_no));
      }
      continue;
    }
    if (section.empty()) {  // the header
      if (text.find("atoms") != std::string::npos) {
        n_atoms = static_cast<long long>(numbers(text.substr(0, text.find("atoms")), 1, path, line_no, "atoms")[0]);
      } else if (text.find("xlo xhi") != std::string::npos) {
        const auto v = numbers(text.substr(0, text.find("xlo")), 2, path, line_no, "xlo xhi");
        d.box.xlo = v[0], d.box.xhi = v[1];
      } else if (text.find("ylo yhi") != std::string::npos) {
        const auto v = numbers(text.substr(0, text.find("ylo")), 2, path, line_no, "ylo yhi");
        d.box.ylo = v[0], d.box.yhi = v[1];
      } else if (text.find("zlo zhi") != std::string::npos) {
        const auto v = numbers(text.substr(0, text.find("zlo")), 2, path, line_no, "zlo zhi");
        d.box.zlo = v[0], d.box.zhi = v[1];
      }
      continue;  // other header lines (atom types, tilt) do not concern disks
    }
    if (section == "Atoms") {
      const auto v = numbers(text, 7, path, line_no, "Atoms (id type diameter density x y z)");
      LammpsDisk k;
      k.id = static_cast<std::uint32_t>(v[0]);
      k.diameter = v[2], k.density = v[3], k.x = v[4], k.y = v[5];
      if (!(k.diameter > 0)) throw std::runtime_error(fmt::format("{}:{}: diameter must be positive", path, line_no));
      if (v[6] != 0.0) throw std::runtime_error(fmt::format("{}:{}: z = {} : disks must lie on z = 0", path, line_no, v[6]));
      if (!index.emplace(k.id, d.disks.size()).second)
        throw std::runtime_error(fmt::format("{}:{}: atom {} given twice", path, line_no, k.id));
      d.disks.push_back(k);
    } else if (section == "Velocities") {
      const auto v = numbers(text, 7, path, line_no, "Velocities (id vx vy vz wx wy wz)");
      const auto it = index.find(static_cast<std::uint32_t>(v[0]));
      if (it == index.end())
        throw std::runtime_error(fmt::format("{}:{}: velocity of atom {}, which Atoms does not list", path, line_no, v[0]));
      LammpsDisk& k = d.disks[it->second];
      k.vx = v[1], k.vy = v[2], k.wz = v[6];
    }
  }
  if (n_atoms < 0) throw std::runtime_error(fmt::format("{}: no 'N atoms' header line", path));
  if (static_cast<long long>(d.disks.size()) != n_atoms)
    throw std::runtime_error(fmt::format("{}: the header says {} atoms, the Atoms section lists {}", path, n_atoms,
                                         d.disks.size()));
  return d;
}

}  // namespace regolith::core
