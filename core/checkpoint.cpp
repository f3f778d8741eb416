#include "core/checkpoint.hpp"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "core/build_info.hpp"
#include "core/hdf5_io.hpp"

namespace regolith::core {

namespace {

struct ParticleField {
  const char* name;
  std::vector<double> Particles::*member;
};
const ParticleField kParticleFields[] = {
    {"x", &Particles::x},   {"y", &Particles::y},     {"vx", &Particles::vx},
    {"vy", &Particles::vy}, {"w", &Particles::w},     {"theta", &Particles::theta},
    {"fx", &Particles::fx}, {"fy", &Particles::fy},   {"tq", &Particles::tq},
    {"r", &Particles::r},   {"m", &Particles::m},     {"inv_m", &Particles::inv_m},
    {"inv_i", &Particles::inv_i}};

void writeHistory(H5::Group g, const std::vector<HistoryEntry>& h) {
  std::vector<std::uint64_t> key;
  std::vector<double> fs, mr;
  for (const auto& e : h) {
    key.push_back(e.key);
    fs.push_back(e.fs);
    mr.push_back(e.mr);
  }
  h5::writeArray(g, "key", key);
  h5::writeArray(g, "fs", fs);
  h5::writeArray(g, "mr", mr);
}

std::vector<HistoryEntry> readHistory(const H5::Group& g) {
  const auto key = h5::readU64(g, "key");
  const auto fs = h5::readDoubles(g, "fs"), mr = h5::readDoubles(g, "mr");
  std::vector<HistoryEntry> h(key.size());
  for (std::size_t k = 0; k < key.size(); ++k) h[k] = {key[k], fs.at(k), mr.at(k)};
  return h;
}

}  // namespace

void writeCheckpoint(const World& world, const std::string& path,
                     const std::map<std::string, std::string>& attributes) {
  const std::string tmp = path + ".tmp";
  H5::Exception::dontPrint();  // errors become exceptions naming the file
  try {
    H5::H5File file(tmp, H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    h5::writeAttribute(root, "schema", kCheckpointSchema);
    h5::writeAttribute(root, "program", std::string("regolith ") + buildInfo().version);
    h5::writeAttribute(root, "git_commit", buildInfo().git_commit);
    h5::writeAttribute(root, "time", world.time());
    h5::writeAttribute(root, "step", static_cast<std::int64_t>(world.stepCount()));
    h5::writeAttribute(root, "dt", world.timeStep());
    for (const auto& [k, v] : attributes) h5::writeAttribute(root, "attr:" + k, v);

    const Particles& p = world.particles();
    H5::Group gp = file.createGroup("/particles");
    h5::writeArray(gp, "id", p.id);
    for (const auto& f : kParticleFields) h5::writeArray(gp, f.name, p.*(f.member));

    H5::Group gw = file.createGroup("/walls");
    std::vector<double> ax, ay, bx, by, vx, vy, fx, fy, mo;
    std::vector<std::int64_t> contacts, active;
    for (std::size_t w = 0; w < world.numWalls(); ++w) {
      const Wall& wall = world.wall(w);
      ax.push_back(wall.a.x());
      ay.push_back(wall.a.y());
      bx.push_back(wall.b.x());
      by.push_back(wall.b.y());
      vx.push_back(wall.velocity.x());
      vy.push_back(wall.velocity.y());
      fx.push_back(wall.force.x());
      fy.push_back(wall.force.y());
      mo.push_back(wall.moment_origin);
      contacts.push_back(wall.contacts);
      active.push_back(world.wallActive(w) ? 1 : 0);
    }
    for (auto [name, v] : {std::pair{"ax", &ax}, {"ay", &ay}, {"bx", &bx}, {"by", &by},
                           {"vx", &vx}, {"vy", &vy}, {"fx", &fx}, {"fy", &fy}, {"moment_origin", &mo}})
      h5::writeArray(gw, name, *v);
    h5::writeArray(gw, "contacts", contacts);
    h5::writeArray(gw, "active", active);

    H5::Group gh = file.createGroup("/history");
    writeHistory(file.createGroup("/history/pairs"), world.pairHistory());
    writeHistory(file.createGroup("/history/walls"), world.wallHistory());
    file.close();
  } catch (const H5::Exception& e) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: cannot write checkpoint: {}", path, e.getDetailMsg()));
  }
  std::filesystem::rename(tmp, path);
}

void readCheckpoint(World& world, const std::string& path) {
  H5::Exception::dontPrint();
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    if (h5::readIntAttribute(root, "schema") != kCheckpointSchema)
      throw std::runtime_error(fmt::format("{}: checkpoint schema {} is not {}", path,
                                           h5::readIntAttribute(root, "schema"), kCheckpointSchema));
    Particles p;
    H5::Group gp = file.openGroup("/particles");
    p.id = h5::readU32(gp, "id");
    for (const auto& f : kParticleFields) {
      p.*(f.member) = h5::readDoubles(gp, f.name);
      if ((p.*(f.member)).size() != p.id.size())
        throw std::runtime_error(fmt::format("{}: /particles/{} has the wrong length", path, f.name));
    }

    H5::Group gw = file.openGroup("/walls");
    const auto ax = h5::readDoubles(gw, "ax"), ay = h5::readDoubles(gw, "ay");
    const auto bx = h5::readDoubles(gw, "bx"), by = h5::readDoubles(gw, "by");
    const auto vx = h5::readDoubles(gw, "vx"), vy = h5::readDoubles(gw, "vy");
    const auto fx = h5::readDoubles(gw, "fx"), fy = h5::readDoubles(gw, "fy");
    const auto mo = h5::readDoubles(gw, "moment_origin");
    const auto contacts = h5::readU64(gw, "contacts"), active = h5::readU64(gw, "active");
    if (ax.size() != world.numWalls())
      throw std::runtime_error(fmt::format("{}: checkpoint has {} walls, the scenario {}", path,
                                           ax.size(), world.numWalls()));
    for (std::size_t w = 0; w < ax.size(); ++w) {
      Wall& wall = world.wall(w);
      wall.a = {ax[w], ay[w]};
      wall.b = {bx[w], by[w]};
      wall.velocity = {vx[w], vy[w]};
      wall.force = {fx[w], fy[w]};
      wall.moment_origin = mo[w];
      wall.contacts = static_cast<int>(contacts[w]);
      if (!active[w] && world.wallActive(w)) world.removeWall(w);
    }
    world.setTimeStep(h5::readDoubleAttribute(root, "dt"));
    world.restore(std::move(p), h5::readDoubleAttribute(root, "time"),
                  h5::readIntAttribute(root, "step"), readHistory(file.openGroup("/history/pairs")),
                  readHistory(file.openGroup("/history/walls")));
    // removeWall() zeroes totals; restore the saved ones for inactive walls too.
    for (std::size_t w = 0; w < ax.size(); ++w) {
      world.wall(w).force = {fx[w], fy[w]};
      world.wall(w).moment_origin = mo[w];
      world.wall(w).contacts = static_cast<int>(contacts[w]);
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read checkpoint: {}", path, e.getDetailMsg()));
  }
}

Particles readCheckpointParticles(const std::string& path) {
  H5::Exception::dontPrint();
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group gp = file.openGroup("/particles");
    Particles p;
    p.id = h5::readU32(gp, "id");
    for (const auto& f : kParticleFields) p.*(f.member) = h5::readDoubles(gp, f.name);
    return p;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read checkpoint: {}", path, e.getDetailMsg()));
  }
}

std::map<std::string, std::string> readCheckpointAttributes(const std::string& path) {
  std::map<std::string, std::string> out;
  H5::Exception::dontPrint();
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    const int n = root.getNumAttrs();
    for (int k = 0; k < n; ++k) {
      H5::Attribute a = root.openAttribute(static_cast<unsigned>(k));
      const std::string name = a.getName();
      if (name.rfind("attr:", 0) == 0) out[name.substr(5)] = h5::readStringAttribute(root, name);
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read checkpoint: {}", path, e.getDetailMsg()));
  }
  return out;
}

}  // namespace regolith::core
