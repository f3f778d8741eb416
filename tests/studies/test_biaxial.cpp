// Biaxial compression: the Mohr-Coulomb fit on synthetic peak states, and the servo holding
// sigma_3 on a small sample.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <tuple>

#include "core/checkpoint.hpp"
#include "studies/biaxial.hpp"
#include "studies/consolidation.hpp"
#include "studies/manifest.hpp"
#include "studies/study_tables.hpp"
#include "tables/results.hpp"
#include "tables/table_diff.hpp"
#include "tests/studies/test_lattice.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;
using namespace regolith::test_support;
namespace fs = std::filesystem;

TEST(Biaxial, MohrCoulombFitReturnsPhiAndCOfSyntheticPeaks) {
  for (const auto& [phi, c] : std::vector<std::pair<double, double>>{{38.8, 0.0}, {42.6, 0.2}}) {
    const double kp = std::pow(std::tan((45.0 + phi / 2) * std::numbers::pi / 180.0), 2);
    std::vector<double> s1, s3;
    for (double s : {10.0, 20.0, 40.0, 80.0}) {
      s3.push_back(s);
      s1.push_back(s * kp + 2 * c * std::sqrt(kp));  // the peak state on the envelope
    }
    const MohrCoulomb mc = fitMohrCoulomb(s1, s3);
    EXPECT_NEAR(mc.friction_angle_deg, phi, 1e-9);
    EXPECT_NEAR(mc.cohesion_kPa, c, 1e-9);
    EXPECT_NEAR(mc.r2, 1.0, 1e-12);
    EXPECT_EQ(mc.n, 4u);
    // With c held at 0 the line through the origin: sin(phi_0) = sum(s t) / sum(s^2), which for
    // points on t = s sin(phi) + c cos(phi) is sin(phi) + c cos(phi) sum(s) / sum(s^2).
    double sum_s = 0, sum_ss = 0;
    for (std::size_t i = 0; i < s1.size(); ++i) {
      const double s = 0.5 * (s1[i] + s3[i]);
      sum_s += s, sum_ss += s * s;
    }
    const double rad = std::numbers::pi / 180.0;
    const double sin0 = std::sin(phi * rad) + c * std::cos(phi * rad) * sum_s / sum_ss;
    EXPECT_NEAR(mc.cohesionless_angle_deg, std::asin(sin0) / rad, 1e-9);
    if (c == 0.0) EXPECT_NEAR(mc.cohesionless_angle_deg, phi, 1e-9);
    else EXPECT_GT(mc.cohesionless_angle_deg, phi);  // the intercept is taken up by the slope
  }
  EXPECT_TRUE(std::isnan(fitMohrCoulomb({}, {}).cohesionless_angle_deg));
}

TEST(Biaxial, MohrCoulombTableHasAnEnvelopePerEnvironmentWithAndWithoutCohesion) {
  // Terrestrial peaks on phi = 38.8, c = 0 and lunar on 42.6, 0.2 (the paper's), at 4 sigma_3.
  std::vector<ResultRow> rows;
  for (const auto& [env, phi, c] : std::vector<std::tuple<std::string, double, double>>{
           {"terrestrial", 38.8, 0.0}, {"lunar", 42.6, 0.2}}) {
    const double kp = std::pow(std::tan((45.0 + phi / 2) * std::numbers::pi / 180.0), 2);
    for (double s3 : {10.0, 20.0, 40.0, 80.0})
      rows.push_back({.gravity = "1", .environment = env, .seed = "1", .extra = {fmtNumber(s3)},
                      .columns = {{"confining_kPa", fmtNumber(s3)},
                                  {"peak_deviator_kPa", fmtNumber(s3 * kp + 2 * c * std::sqrt(kp) - s3)}}});
  }
  const fs::path path = fs::temp_directory_path() / fmt::format("regolith-mc-{}.csv", ::getpid());
  writeMohrCoulombTable(path.string(), {"biaxial.confining_kPa"}, rows);
  const CsvTable t = readCsv(path.string());
  fs::remove(path);
  EXPECT_EQ(t.header, (std::vector<std::string>{"environment", "friction_angle_deg", "cohesion_kPa", "r2", "n",
                                                "friction_angle_c0_deg"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][0], "lunar");  // in key order
  EXPECT_NEAR(std::stod(t.rows[0][1]), 42.6, 1e-9);
  EXPECT_NEAR(std::stod(t.rows[0][2]), 0.2, 1e-9);
  EXPECT_GT(std::stod(t.rows[0][5]), 42.6);  // its cohesion, taken up by the slope
  EXPECT_EQ(t.rows[1][0], "terrestrial");
  EXPECT_NEAR(std::stod(t.rows[1][1]), 38.8, 1e-9);
  EXPECT_NEAR(std::stod(t.rows[1][5]), 38.8, 1e-9);  // cohesionless: the same line
  EXPECT_EQ(t.rows[1][4], "4");
}

// ~200 disks on a loose lattice in a 2 cm x 4 cm sample: the servo confines it to 20 kPa, then
// it is sheared to 2 % axial strain.
struct SmallBiaxial {
  fs::path dir = fs::temp_directory_path() / fmt::format("regolith-biaxial-{}", ::getpid());
  ParamSet params;
  SmallBiaxial() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    Material mat;
    World w(mat, builtinEnvironment("terrestrial"));
    addLattice(w, {.rows = 19, .cols = 9, .y0 = 0.5, .rise = 1.0}, mat.density);
    writeCheckpoint(w, (dir / "specimen.h5").string());
    params = expand(parseManifest(R"(schema = 1
[study]
name = "bx"
scenario = "biaxial"
root_seed = 1
[specimen]
length = 0.01845
height = 0.04
[biaxial]
confining_kPa = 20.0
max_strain = 0.02
isotropic_max_time = 1.0
)", "bx.toml"))[0].params;
  }
  ~SmallBiaxial() { fs::remove_all(dir); }
  // Runs (or resumes from its checkpoint) the test in dir/name, stopping where `stop` says.
  fs::path run(const std::string& name, std::function<bool()> stop = [] { return false; }) const {
    JobContext ctx;
    ctx.dir = (dir / name).string();
    ctx.stop_requested = std::move(stop);
    fs::create_directories(ctx.dir);
    runBiaxial(params, (dir / "specimen.h5").string(), ctx);
    return ctx.dir;
  }
};

TEST(Biaxial, ServoHoldsTheConfiningStressWhileShearing) {
  const SmallBiaxial sample;
  const JobResult r = readResult((sample.run("run") / "result.json").string());
  EXPECT_EQ(r.columns.at("isotropic_settled"), "true");
  EXPECT_LT(std::stod(r.columns.at("max_sigma3_error")), 0.02);
  EXPECT_GT(std::stod(r.columns.at("peak_deviator_kPa")), 5.0);  // a frictional sample resists
  for (const auto& c : biaxialColumns()) EXPECT_TRUE(r.columns.count(c)) << c;
}

TEST(Biaxial, AResumedTestIsBitIdentical) {
  // Stopped before its first step, while the servo confines the sample, and again while it is
  // sheared: the series and the result are the straight run's, bit for bit.
  const SmallBiaxial sample;
  int all_checks = 0;
  const fs::path straight = sample.run("straight", [&] { return ++all_checks < 0; });
  // One check per 1,000 steps; the series starts with the shear (step 186,000 here): stopped
  // at check 100 the servo still confines, and 350 checks after that resume it shears.
  ASSERT_GT(std::stoll(readCsv((straight / "series.csv").string()).rows.at(0).at(0)), 100'000);
  ASSERT_GT(all_checks, 450);
  const fs::path broken = sample.dir / "broken";
  for (const int stop_at : {1, 100, 350}) {
    int checks = 0;
    EXPECT_THROW(sample.run("broken", [&] { return ++checks == stop_at; }), Interrupted) << stop_at;
    ASSERT_TRUE(fs::exists(broken / "checkpoint.h5"));
    ASSERT_FALSE(fs::exists(broken / "result.json"));
  }
  sample.run("broken");
  EXPECT_EQ(readCsv((broken / "series.csv").string()).rows, readCsv((straight / "series.csv").string()).rows);
  const JobResult a = readResult((straight / "result.json").string()), b = readResult((broken / "result.json").string());
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(a.particle_steps, b.particle_steps);
}
