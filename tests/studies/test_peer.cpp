// The cutting test handed to LAMMPS (studies/peer.*): the tsuji damping input, the run's set-up
// as LAMMPS variables (the blade where cuttingWorld puts it), a ground carried through a LAMMPS
// data file and back, LAMMPS's series read as ours, and `--set` assignments checked as a
// manifest line is.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "core/checkpoint.hpp"
#include "core/lammps_data.hpp"
#include "studies/consolidation.hpp"
#include "studies/cutting.hpp"
#include "studies/manifest.hpp"
#include "studies/peer.hpp"
#include "tables/results.hpp"
#include "tests/studies/test_lattice.hpp"
#include "tests/studies/tiny_cut.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;
using namespace regolith::test_support;
namespace fs = std::filesystem;

namespace {

// LAMMPS's tsuji polynomial (pair granular's documentation), written out here on its own.
double tsujiAlpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

ParamSet tinyParams(const std::string& extra = "") { return tinyCutParams(extra); }

std::map<std::string, double> numericVariables(const std::string& vars) {
  std::map<std::string, double> v;
  std::istringstream in(vars);
  std::string line;
  const std::regex equal(R"(^variable (\w+) equal ([-+0-9.eE]+)\s)");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, equal)) v[m[1]] = std::stod(m[2]);
  return v;
}

class PeerGround : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / fmt::format("regolith-peer-{}", ::getpid());
    ground_ = makeTinyGround(root_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string ground() { return ground_; }
  static inline fs::path root_;
  static inline std::string ground_;
};

}  // namespace

TEST(Peer, TsujiInputGivesTwiceTheDampingRatio) {
  for (double xi : {0.05, 0.2, 0.4, 0.6}) {
    const double e = tsujiInputForDampingRatio(xi);
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, 1.0);
    EXPECT_NEAR(tsujiAlpha(e), 2 * xi, 1e-12) << xi;
  }
  // Table 1's xi = 0.4: alpha = 0.8 at e = 0.1584 (the polynomial falls through 0.8 there).
  EXPECT_NEAR(tsujiInputForDampingRatio(0.4), 0.158423, 1e-6);
  EXPECT_THROW(tsujiInputForDampingRatio(0.0), std::invalid_argument);
  EXPECT_THROW(tsujiInputForDampingRatio(0.7), std::invalid_argument);  // 1.4 > alpha(0) = 1.2728
}

TEST(Peer, AssignmentsAreCheckedAsManifestLines) {
  const auto [k, v] = parseParameterAssignment("material.friction=0.3", "--set");
  EXPECT_EQ(k, "material.friction");
  EXPECT_DOUBLE_EQ(std::get<double>(v), 0.3);
  const auto [k2, v2] = parseParameterAssignment("material.lever_arm=\"contact_point\"", "--set");
  EXPECT_EQ(std::get<std::string>(v2), "contact_point");
  const auto message = [](const std::string& a) {
    try {
      parseParameterAssignment(a, "--set");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("material.fricton=0.3").find("material.fricton"), std::string::npos);
  EXPECT_NE(message("material.friction=\"high\"").find("material.friction"), std::string::npos);
  EXPECT_NE(message("material.friction=-1").find("material.friction"), std::string::npos);
  EXPECT_NE(message("material.friction").find("key=value"), std::string::npos);
}

TEST_F(PeerGround, VariablesPlaceTheBladeWhereTheCutDoes) {
  const ParamSet p = tinyParams();
  CuttingSetup s;
  const World w = cuttingWorld(p, ground(), 1, s);
  const auto v = numericVariables(lammpsCutVariables(p, w, s.blade, cuttingDuration(p)));
  EXPECT_DOUBLE_EQ(v.at("tip_y"), s.tip0.y());
  EXPECT_DOUBLE_EQ(v.at("top_y"), s.top0.y());
  EXPECT_DOUBLE_EQ(v.at("length"), 0.03);
  EXPECT_DOUBLE_EQ(v.at("dt"), w.timeStep());
  EXPECT_DOUBLE_EQ(v.at("gravity"), gravityAcceleration(p));
  EXPECT_NEAR(v.at("steps") * w.timeStep(), cuttingDuration(p), w.timeStep());
  EXPECT_NEAR(tsujiAlpha(v.at("tsuji_e")), 2 * getReal(p, "material.damping_ratio"), 1e-12);
  EXPECT_DOUBLE_EQ(v.at("mu_blade"), getReal(p, "walls.blade_friction"));
  // A lunar run, or a blade at an angle, is refused with the reason.
  for (const char* extra : {"attack_angle = 15.0\n", "[sweep]\nenvironment = [\"lunar\"]\n"}) {
    const ParamSet q = tinyParams(extra);
    try {
      lammpsCutVariables(q, w, s.blade, cuttingDuration(q));
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot express"), std::string::npos);
    }
  }
}

TEST_F(PeerGround, ADataFileCarriesTheGroundToTheBit) {
  const ParamSet p = tinyParams();
  CuttingSetup s;
  const World w = cuttingWorld(p, ground(), 1, s);
  const std::string data = (root_ / "ground.data").string(), back = (root_ / "back.h5").string();
  writeLammpsData(data, w.particles(), getReal(p, "material.density"), {.xlo = -0.01, .xhi = 0.04, .ylo = -0.01, .yhi = 0.04},
                  "test");
  groundFromLammps(p, data, back);
  CuttingSetup s2;
  const World w2 = cuttingWorld(p, back, 1, s2);
  const auto &a = w.particles(), &b = w2.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.x[i], b.x[i]);
    EXPECT_EQ(a.y[i], b.y[i]);
    EXPECT_EQ(a.r[i], b.r[i]);
    EXPECT_EQ(a.vx[i], b.vx[i]);
    EXPECT_EQ(a.w[i], b.w[i]);
  }
  // The same surface, so the same blade; the same step.
  EXPECT_EQ(s.tip0.y(), s2.tip0.y());
  EXPECT_EQ(w.timeStep(), w2.timeStep());
  // A disk of another density is refused, naming the file and the atom.
  Particles odd = w.particles();
  writeLammpsData(data, odd, 1000.0, {.xlo = -0.01, .xhi = 0.04, .ylo = -0.01, .yhi = 0.04}, "test");
  try {
    groundFromLammps(p, data, back);
    ADD_FAILURE() << "accepted a density of 1000";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(data), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos);
  }
}

TEST_F(PeerGround, OurOwnSeriesReadAsLammpsGivesOurResult) {
  // A regolith cut's series, cut down to the columns tests/peer/in.cutting prints, read back by
  // importLammpsSeries: the same reductions to the bit.
  const ParamSet p = tinyParams();
  JobContext ctx;
  ctx.dir = (root_ / "cut").string();
  fs::create_directories(ctx.dir);
  runCutting(p, ground(), ctx);
  const fs::path lammps = root_ / "lammps_series.csv";
  {
    std::ifstream in(fs::path(ctx.dir) / "series.csv");
    std::ofstream out(lammps);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      std::string f, kept;
      for (std::size_t k = 0; k < seriesColumns().size() && std::getline(ss, f, ','); ++k) kept += (k ? "," : "") + f;
      out << kept << "\n";
    }
  }
  const fs::path dir = root_ / "imported";
  CuttingRunRecord run;
  run.params = p;
  importLammpsSeries(run, lammps.string(), dir);
  const auto ours = readResult((fs::path(ctx.dir) / "result.json").string());
  const auto theirs = readResult((dir / "result.json").string());
  for (const char* c : {"peak_force_N_per_m", "peak_moment_Nm_per_m", "moment_arm_m", "energy_J_per_m", "mean_force_N_per_m",
                        "final_displacement_m"})
    EXPECT_EQ(ours.columns.at(c), theirs.columns.at(c)) << c;
  // A file of other columns is refused, naming it.
  std::ofstream(root_ / "bad.csv") << "step,time\n0,0\n";
  EXPECT_THROW(importLammpsSeries(run, (root_ / "bad.csv").string(), root_ / "bad"), std::runtime_error);
}
