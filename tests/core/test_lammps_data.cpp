#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/lammps_data.hpp"

namespace regolith::core {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "regolith_lammps_data_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void writeText(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(LammpsData, RoundTripsEveryDiskToTheBit) {
  Particles p;
  p.add(7, 0.1 / 3.0, 0.2 / 7.0, 1e-3 * std::sqrt(2.0), 2600);
  p.add(3, 0.25, std::nextafter(0.01, 1.0), 0.75e-3, 2600);
  p.vx[0] = -1.0 / 3.0;
  p.vy[1] = 2e-17;
  p.w[0] = 12.345678901234567;
  const auto path = scratch("round.data");
  writeLammpsData(path.string(), p, 2600, {.xlo = -0.01, .xhi = 0.51, .ylo = -0.01, .yhi = 0.45}, "test");
  const LammpsData d = readLammpsData(path.string());
  ASSERT_EQ(d.disks.size(), 2u);
  EXPECT_EQ(d.box.xhi, 0.51);
  EXPECT_EQ(d.box.ylo, -0.01);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(d.disks[i].id, p.id[i]);
    EXPECT_EQ(d.disks[i].x, p.x[i]);
    EXPECT_EQ(d.disks[i].y, p.y[i]);
    EXPECT_EQ(d.disks[i].diameter, 2 * p.r[i]);
    EXPECT_EQ(d.disks[i].density, 2600);
    EXPECT_EQ(d.disks[i].vx, p.vx[i]);
    EXPECT_EQ(d.disks[i].vy, p.vy[i]);
    EXPECT_EQ(d.disks[i].wz, p.w[i]);
  }
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

// What LAMMPS's write_data produces for atom_style sphere: image flags after z, a Velocities
// section, comments, sections we do not read.
TEST(LammpsData, ReadsWriteDataOutput) {
  const auto path = scratch("lammps.data");
  writeText(path, "LAMMPS data file via write_data, version 29 Sep 2021, timestep = 100, units = si\n\n"
                  "2 atoms\n1 atom types\n\n0 0.5 xlo xhi\n0 0.3 ylo yhi\n-0.0025 0.0025 zlo zhi\n\n"
                  "Pair Coeffs # granular\n\n1 hooke 7.5e7 0.1584 \n\n"
                  "Atoms # sphere\n\n2 1 0.004 2600 0.1 0.002 0 0 0 0\n1 1 0.005 2600 0.2 0.0025 0 0 0 0\n\n"
                  "Velocities\n\n1 0.5 -0.25 0 0 0 3\n2 0 0 0 0 0 -1\n");
  const LammpsData d = readLammpsData(path.string());
  ASSERT_EQ(d.disks.size(), 2u);
  EXPECT_EQ(d.disks[0].id, 2u);
  EXPECT_EQ(d.disks[0].diameter, 0.004);
  EXPECT_EQ(d.disks[0].wz, -1);
  EXPECT_EQ(d.disks[1].vx, 0.5);
  EXPECT_EQ(d.disks[1].vy, -0.25);
  EXPECT_EQ(d.disks[1].wz, 3);
  EXPECT_EQ(d.box.yhi, 0.3);
}

TEST(LammpsData, MalformedInputNamesTheFileAndLine) {
  const auto expect_error = [](const std::string& text, const std::string& fragment) {
    const auto path = scratch("bad.data");
    writeText(path, text);
    try {
      readLammpsData(path.string());
      ADD_FAILURE() << "no error for: " << fragment;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  };
  const std::string head = "t\n\n2 atoms\n\nAtoms # sphere\n\n";
  expect_error(head + "1 1 0.004 2600 0.1 0.002 0\n", "the header says 2 atoms, the Atoms section lists 1");
  expect_error(head + "1 1 0.004 2600 0.1 0.002 0\n2 1 0.004 2600 x 0.002 0\n", ":8: Atoms");
  expect_error(head + "1 1 0.004 2600 0.1 0.002 0\n2 1 0.004 2600 0.3 0.002 0.001\n", "must lie on z = 0");
  expect_error(head + "1 1 0.004 2600 0.1 0.002 0\n1 1 0.004 2600 0.3 0.002 0\n", "atom 1 given twice");
  expect_error(head + "1 1 -0.004 2600 0.1 0.002 0\n", ":7: diameter must be positive");
  expect_error("t\n\n1 atoms\n\nAtoms # atomic\n\n1 1 0 0 0\n", "not atom_style sphere");
  expect_error(head + "1 1 0.004 2600 0.1 0.002 0\n2 1 0.004 2600 0.3 0.002 0\n\nVelocities\n\n9 0 0 0 0 0 0\n",
               "velocity of atom 9");
}

}  // namespace
}  // namespace regolith::core
