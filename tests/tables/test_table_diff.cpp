// `regolith diff`: reading summary CSVs, row matching on keys, tolerances and the report.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "tables/table_diff.hpp"

using namespace regolith::tables;
namespace fs = std::filesystem;

namespace {

// Each test writes into its own folder so parallel ctest runs do not collide.
class TableDiff : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("regolith_table_diff_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  CsvTable table(const std::string& name, const std::string& text) {
    return readCsv(write(name, text));
  }

  DiffResult diff(const std::string& ref, const std::string& cand, const DiffOptions& o = {}) {
    return diffTables(table("ref.csv", ref), table("cand.csv", cand), o);
  }

  fs::path dir_;
};

bool anyProblemHas(const DiffResult& r, const std::string& a, const std::string& b = "") {
  for (const auto& p : r.problems)
    if (p.find(a) != std::string::npos && p.find(b) != std::string::npos) return true;
  return false;
}

// Designated initializers would trip -Wmissing-field-initializers under the project's -Wextra.
DiffOptions withRtol(double rtol) {
  DiffOptions o;
  o.rtol = rtol;
  return o;
}
DiffOptions withColumns(std::vector<std::string> columns) {
  DiffOptions o;
  o.columns = std::move(columns);
  return o;
}

std::string dump(const DiffResult& r) {
  std::string s;
  for (const auto& p : r.problems) s += p + "\n";
  return s;
}

const char* kRef =
    "run_id,scenario,gravity,environment,seed,material.damping_ratio,packing_fraction,peak_kPa,"
    "wall_time_s,particle_steps_per_s\n"
    "a1,consolidation,1,terrestrial,1,0.1,0.612,12.5,30.1,1.2e6\n"
    "a2,consolidation,1,lunar,1,0.1,0.598,11.25,31.0,1.1e6\n"
    "a3,consolidation,0.1667,lunar,2,0.2,0.601,2.0625,29.5,1.3e6\n";

}  // namespace

TEST_F(TableDiff, IdenticalTablesPass) {
  const auto r = diff(kRef, kRef);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.compared_rows, 3);
  EXPECT_EQ(r.compared_values, 6);  // packing_fraction and peak_kPa in three rows
  const std::vector<std::string> keys = {"gravity", "environment", "seed",
                                         "material.damping_ratio"};
  EXPECT_EQ(r.key_columns, keys);
}

TEST_F(TableDiff, ValueBeyondRtolFails) {
  std::string cand = kRef;
  cand.replace(cand.find("0.598"), 5, "0.599");
  const auto r = diff(kRef, cand, withRtol(1e-6));
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u) << dump(r);
  EXPECT_TRUE(anyProblemHas(r, "packing_fraction", "gravity=1, environment=lunar, seed=1"))
      << dump(r);
  EXPECT_TRUE(anyProblemHas(r, "0.598", "0.599")) << dump(r);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_NEAR(r.differences[0].abs_diff, 1e-3, 1e-12);
  EXPECT_NEAR(r.differences[0].rel_diff, 1e-3 / 0.598, 1e-9);
}

TEST_F(TableDiff, ValueWithinRtolPasses) {
  std::string cand = kRef;
  cand.replace(cand.find("12.5"), 4, "12.5000001");  // rel diff 8e-9
  EXPECT_TRUE(diff(kRef, cand, withRtol(1e-7)).ok());
  EXPECT_FALSE(diff(kRef, cand, withRtol(1e-9)).ok());
  // atol alone covers a small absolute drift around zero.
  EXPECT_TRUE(diff("gravity,x\n1,0\n", "gravity,x\n1,1e-13\n").ok());
  EXPECT_FALSE(diff("gravity,x\n1,0\n", "gravity,x\n1,1e-11\n").ok());
}

TEST_F(TableDiff, RowsInADifferentOrderStillMatch) {
  const std::string cand =
      "run_id,scenario,gravity,environment,seed,material.damping_ratio,packing_fraction,peak_kPa,"
      "wall_time_s,particle_steps_per_s\n"
      "a3,consolidation,0.1667,lunar,2,0.2,0.601,2.0625,29.5,1.3e6\n"
      "a1,consolidation,1.0,terrestrial,1,0.10,0.612,12.5,30.1,1.2e6\n"  // "1.0" matches "1"
      "a2,consolidation,1,lunar,1,0.1,0.598,11.25,31.0,1.1e6\n";
  const auto r = diff(kRef, cand);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.compared_rows, 3);
}

TEST_F(TableDiff, MissingRowFails) {
  std::string cand = kRef;
  cand.erase(cand.find("a2,"), cand.find("a3,") - cand.find("a2,"));
  const auto r = diff(kRef, cand);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(anyProblemHas(r,
                            "row gravity=1, environment=lunar, seed=1, material.damping_ratio=0.1 "
                            "missing from candidate"))
      << dump(r);
  // The other way round: a row only the candidate has.
  const auto back = diff(cand, kRef);
  EXPECT_FALSE(back.ok());
  EXPECT_TRUE(anyProblemHas(back, "environment=lunar, seed=1", "missing from reference"))
      << dump(back);
}

TEST_F(TableDiff, MissingColumnFails) {
  const auto r = diff("gravity,seed,a,b\n1,1,2,3\n", "gravity,seed,a\n1,1,2\n");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(anyProblemHas(r, "column b missing from candidate")) << dump(r);
  // An extra candidate column is fine.
  const auto extra = diff("gravity,seed,a\n1,1,2\n", "gravity,seed,a,b\n1,1,2,3\n");
  EXPECT_TRUE(extra.ok()) << dump(extra);
}

TEST_F(TableDiff, TimingColumnsAndRunIdAreIgnoredByDefault) {
  const std::string cand =
      "run_id,scenario,gravity,environment,seed,material.damping_ratio,packing_fraction,peak_kPa,"
      "wall_time_s,particle_steps_per_s\n"
      "b1,consolidation-v2,1,terrestrial,1,0.1,0.612,12.5,99.0,4.0e6\n"
      "b2,consolidation-v2,1,lunar,1,0.1,0.598,11.25,98.0,4.1e6\n"
      "b3,consolidation-v2,0.1667,lunar,2,0.2,0.601,2.0625,97.5,4.3e6\n";
  const auto r = diff(kRef, cand);
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.compared_rows, 3);
  // A candidate without the timing columns at all is fine too.
  const auto no_timing =
      diff(kRef,
           "gravity,environment,seed,material.damping_ratio,packing_fraction,peak_kPa\n"
           "1,terrestrial,1,0.1,0.612,12.5\n"
           "1,lunar,1,0.1,0.598,11.25\n"
           "0.1667,lunar,2,0.2,0.601,2.0625\n");
  EXPECT_TRUE(no_timing.ok()) << dump(no_timing);
}

TEST_F(TableDiff, ColumnsRestrictTheComparison) {
  std::string cand = kRef;
  cand.replace(cand.find("0.598"), 5, "0.700");
  EXPECT_FALSE(diff(kRef, cand).ok());
  const auto r = diff(kRef, cand, withColumns({"peak_kPa"}));
  EXPECT_TRUE(r.ok()) << dump(r);
  EXPECT_EQ(r.compared_values, 3);
  // A requested column must exist in both tables.
  const auto bad = diff(kRef, cand, withColumns({"peak_kPa", "torque"}));
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(anyProblemHas(bad, "column torque missing from")) << dump(bad);
}

TEST_F(TableDiff, StringColumnsCompareExactly) {
  const std::string ref = "gravity,seed,status\n1,1,settled\n1,2,settled\n";
  EXPECT_TRUE(diff(ref, ref).ok());
  const auto r = diff(ref, "gravity,seed,status\n1,1,settled\n1,2,Settled\n", withRtol(1.0));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(anyProblemHas(r, "gravity=1, seed=2", "status")) << dump(r);
  // A number never matches a non-number, however loose the tolerance.
  EXPECT_FALSE(diff("gravity,x\n1,1.0\n", "gravity,x\n1,1.0x\n", withRtol(1.0)).ok());
}

TEST_F(TableDiff, NanAndInfinity) {
  EXPECT_TRUE(diff("gravity,x,y\n1,nan,inf\n", "gravity,x,y\n1,NaN,inf\n").ok());
  EXPECT_FALSE(diff("gravity,x\n1,nan\n", "gravity,x\n1,0\n").ok());
  EXPECT_FALSE(diff("gravity,x\n1,inf\n", "gravity,x\n1,-inf\n").ok());
  EXPECT_FALSE(diff("gravity,x\n1,inf\n", "gravity,x\n1,1e308\n", withRtol(1.0)).ok());
}

TEST_F(TableDiff, QuotedFieldsAreStripped) {
  const auto t = table("q.csv", "\"gravity\",\"environment\",note\r\n1,\"lunar\",\"a, b\"\r\n\n");
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.header[0], "gravity");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][1], "lunar");
  EXPECT_EQ(t.rows[0][2], "a, b");
}

TEST_F(TableDiff, MalformedRowNamesFileAndLine) {
  const std::string path = write("bad.csv", "gravity,seed,x\n1,1,2\n1,2\n");
  try {
    readCsv(path);
    FAIL() << "accepted a short row";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ":3: ", 0), 0u) << msg;
  }
  EXPECT_THROW(readCsv((dir_ / "absent.csv").string()), std::runtime_error);
}

TEST_F(TableDiff, RunDiffExitCodesAndReport) {
  const std::string ref = write("ref.csv", kRef);
  std::string changed = kRef;
  changed.replace(changed.find("0.598"), 5, "0.599");
  const std::string cand = write("cand.csv", changed);
  ::testing::internal::CaptureStdout();
  const int same = runDiff(ref, ref, {});
  const int differs = runDiff(ref, cand, {});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(same, 0);
  EXPECT_EQ(differs, 1);
  EXPECT_NE(out.find("diff: OK (6 values within rtol=1e-09, atol=1e-12)"), std::string::npos)
      << out;
  EXPECT_NE(out.find("diff: FAILED (1 difference)"), std::string::npos) << out;
  EXPECT_NE(out.find("| packing_fraction |"), std::string::npos) << out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(runDiff(ref, (dir_ / "absent.csv").string(), {}), 2);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("absent.csv:0:"), std::string::npos);
}
