// The study runner: its ETA (each job weighs its estimated particle-steps), its thread policy and
// its --only filter; tables written by two runners at once.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "studies/manifest.hpp"
#include "studies/runner.hpp"
#include "studies/study.hpp"
#include "tables/results.hpp"
#include "tables/run_filter.hpp"

using namespace regolith::core;
using namespace regolith::tables;
using namespace regolith::studies;

TEST(RunnerProgress, NamesARunByTheAxesThatVaryAmongTheRuns) {
  // biaxial.toml: gravity is not swept (every run has 1), so the line shows what tells runs apart.
  RunSpec r;
  r.id = "1225ff0a9b3c";
  r.swept = {{"gravity", Value{1.0}},
             {"environment", Value{std::string("lunar")}},
             {"seed", Value{std::int64_t{2}}},
             {"biaxial.confining_kPa", Value{20.0}}};
  EXPECT_EQ(progressLabel(r, {"environment", "seed", "biaxial.confining_kPa"}), "run 1225ff lunar s2 confining_kPa=20");
  EXPECT_EQ(progressLabel(r, {"seed"}), "run 1225ff s2");
  EXPECT_EQ(progressLabel(r, {}), "run 1225ff");
}

// The ETA after `t` seconds of steady progress from the runner's start.
static double etaAfter(const std::vector<JobShare>& jobs, double t) { return EtaEstimate().update(t, shareDone(jobs)); }

TEST(RunnerEta, WeighsEachJobByItsEstimatedWork) {
  // A small job (1) done in 10 s, a large one (8) and another small one not begun: a tenth of
  // the work in 10 s leaves 90 s. Counting jobs, a third done, it would say 20 s.
  EXPECT_DOUBLE_EQ(etaAfter({{1, 0, 1}, {8, 0, 0}, {1, 0, 0}}, 10.0), 90.0);
  // Half of the large one too: 5 of 10 done in 10 s.
  EXPECT_DOUBLE_EQ(etaAfter({{1, 0, 1}, {8, 0, 0.5}, {1, 0, 0}}, 10.0), 10.0);
}

TEST(RunnerEta, CountsOnlyWhatThisRunnerDid) {
  // Done before it started: not in the estimate. A resumed job found at 50 %, now at 75 %:
  // half of what was left in 100 s, so 100 s to go.
  EXPECT_DOUBLE_EQ(etaAfter({{5, 1, 1}, {10, 0.5, 0.75}}, 100.0), 100.0);
  // Restarted from a checkpoint behind its last progress: no negative work.
  EXPECT_DOUBLE_EQ(etaAfter({{10, 0.5, 0.4}, {10, 0, 0.5}}, 100.0), 100.0 * (1 - 1 / 3.0) / (1 / 3.0));
  // Under 1 % done: unknown. Nothing left: none.
  EXPECT_LT(etaAfter({{100, 0, 0.005}}, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(etaAfter({{1, 1, 1}}, 10.0), 0.0);
}

TEST(RunnerEta, APauseLeavesTheEstimateOnceItIsAWindowBehind) {
  // 0.1 % of the work a second for 100 s, an hour with the jobs stopped, then the same rate again.
  EtaEstimate eta(600);
  double e = 0;
  for (int t = 10; t <= 100; t += 10) e = eta.update(t, 0.001 * t);
  EXPECT_NEAR(e, 900, 1e-6);
  for (int t = 110; t <= 3700; t += 10) e = eta.update(t, 0.1);
  EXPECT_LT(e, 0.0);  // nothing moved in the last window: unknown, not a number of days
  for (int t = 3710; t <= 4400; t += 10) e = eta.update(t, 0.1 + 0.001 * (t - 3700));
  // 80 % done, 0.1 %/s over the last 600 s: 200 s. Over the whole run it would say 1100 s.
  EXPECT_NEAR(e, 200, 1e-6);
}

TEST(RunnerEta, ReadsOnlyTheProgressOfTheJobProcessItStarted) {
  const nlohmann::json fresh = {{"phase", "slump"}, {"fraction", 0.47}, {"pid", 4242}};
  EXPECT_TRUE(progressIsFrom(fresh, 4242));
  EXPECT_FALSE(progressIsFrom(fresh, 4243));  // the last report of the attempt before
  EXPECT_FALSE(progressIsFrom({{"phase", "slump"}, {"fraction", 0.54}}, 4242));  // written before reports had a pid
  EXPECT_FALSE(progressIsFrom(nlohmann::json(), 4242));  // none yet
}

namespace {
std::string waitOf(int jobs, int threads, int cores, bool user_set) {
  const auto w = jobWaitSetting(jobs, threads, cores, user_set);
  return w ? w->name + "=" + w->value : "";
}
}  // namespace

TEST(RunnerThreads, OversubscribedTeamsSleepAtBarriersAndOthersSpinBriefly) {
  EXPECT_EQ(waitOf(2, 2, 2, false), "OMP_WAIT_POLICY=PASSIVE");  // 4 threads on 2 cores
  EXPECT_EQ(waitOf(1, 2, 2, false), "GOMP_SPINCOUNT=10000");     // fits: a short spin, then sleep
  EXPECT_EQ(waitOf(4, 1, 2, false), "");                         // single-thread jobs: no barrier to wait at
  EXPECT_EQ(waitOf(2, 2, 2, true), "");                          // the user's own setting stands
  EXPECT_EQ(waitOf(1, 2, 2, true), "");
}

TEST(RunnerProgress, AJobsRateIsItsLastMinutesSoAPauseLeavesIt) {
  // 1e7 particle-steps/s for 120 s, stopped 600 s (kill -STOP), then 1e7/s again.
  WindowedRate r(60.0, 0.0, 0.0);
  double rate = 0;
  for (int t = 1; t <= 120; ++t) rate = r.update(t, 1e7 * t);
  EXPECT_DOUBLE_EQ(rate, 1e7);
  rate = r.update(720, 1.2e9);  // the first report after the pause
  EXPECT_LT(rate, 1e7 / 5);     // the pause is in the window
  for (int t = 721; t <= 800; ++t) rate = r.update(t, 1.2e9 + 1e7 * (t - 720));
  EXPECT_DOUBLE_EQ(rate, 1e7);  // a minute on, it has left the window
  // A resumed job starts its window at the checkpoint's count, not at 0.
  r.start(0.0, 5e10);
  EXPECT_DOUBLE_EQ(r.update(10.0, 5e10 + 1e8), 1e7);
  WindowedRate z(60.0, 5.0, 1.0);
  EXPECT_EQ(z.update(5.0, 2.0), 0.0);  // no time since the window's start: no rate
}

TEST(RunnerThreads, BusyCoresAreTheShareOfTimeNotIdleBetweenTwoReadings) {
  // /proc/stat's first line: user nice system idle iowait irq softirq steal guest guest_nice.
  const std::string before = "cpu  945248 3112262 320434 285561 11408 0 4761 0 0 0";
  // 40 jiffies later on 2 cores: 36 busy (nice, as two reniced jobs), 4 idle: 2 cores at work.
  EXPECT_EQ(busyCores(before, "cpu  945250 3112294 320436 285565 11408 0 4761 0 0 0", 2), 2);
  // 40 later, 30 idle or waiting on I/O: a quarter of 2 cores, which rounds to 1.
  EXPECT_EQ(busyCores(before, "cpu  945253 3112262 320439 285581 11418 0 4761 0 0 0", 2), 1);
  EXPECT_EQ(busyCores(before, "cpu  945249 3112262 320434 285599 11408 0 4761 0 0 0", 2), 0);
  EXPECT_EQ(busyCores("", before, 2), 0);           // no /proc/stat
  EXPECT_EQ(busyCores(before, before, 2), 0);       // no time between the readings
  EXPECT_EQ(busyCores("cpu0 1 2 3 4 5 6 7 8", before, 2), 0);  // not the machine's line
  // Two busy cores of 2 take the passive wait for a 2-thread job that would fit an idle machine.
  EXPECT_EQ(waitOf(1, 2, 2, false), "GOMP_SPINCOUNT=10000");
  EXPECT_EQ(waitOf(1, 2, std::max(1, 2 - busyCores(before, "cpu  945250 3112294 320436 285565 11408 0 4761 0 0 0", 2)), false),
            "OMP_WAIT_POLICY=PASSIVE");
}

TEST(RunFilter, TermsAreRunIdPrefixesOrAxisValues) {
  const auto terms = parseOnlyFilter("ab12,gravity=1,,repose.damping_ratio=0.40");
  ASSERT_EQ(terms.size(), 3u);
  EXPECT_EQ(terms[0].axis, "");
  EXPECT_EQ(terms[0].value, "ab12");
  EXPECT_EQ(terms[1].axis, "gravity");
  EXPECT_EQ(terms[2].value, "0.40");
}

TEST(RunFilter, ARunMatchesEveryTermAndNumbersByValue) {
  const std::map<std::string, std::string> run = {{"gravity", "1.0"}, {"environment", "lunar"}};
  const auto value_of = [&](const std::string& axis) -> std::optional<std::string> {
    const auto it = run.find(axis);
    return it == run.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
  EXPECT_TRUE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("")));
  EXPECT_TRUE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("gravity=1,environment=lunar")));
  EXPECT_TRUE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("ab1,gravity=1.00")));
  EXPECT_FALSE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("gravity=5")));
  EXPECT_FALSE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("b12")));  // a prefix, not a substring
  EXPECT_FALSE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("gravity=1,environment=terrestrial")));
  EXPECT_FALSE(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("environment=lunar2")));
  EXPECT_THROW(matchesOnlyFilter("ab12cd", value_of, parseOnlyFilter("seed=1")), OnlyFilterError);
}

TEST(RunRecord, TheBinaryIsTheProvenancesCommitElseUnknown) {
  EXPECT_EQ(recordedBinary({{"provenance", {{"git_commit", "5fb37ed"}}}}), "5fb37ed");
  EXPECT_EQ(recordedBinary({{"provenance", {{"git_commit", ""}}}}), "unknown");
  EXPECT_EQ(recordedBinary({{"provenance", {{"host", "vm"}}}}), "unknown");
  EXPECT_EQ(recordedBinary({{"provenance", "5fb37ed"}}), "unknown");
  EXPECT_EQ(recordedBinary({{"status", "done"}}), "unknown");
  EXPECT_EQ(recordedBinary(nlohmann::json()), "unknown");
}

TEST(RunRecord, TheEngineIsJudgedOnTheRunsOwnMaterialWhereTheRecordSays) {
  // The smoke study's runs: terrestrial and lunar at 3 gravities, one material.
  const Manifest m = loadManifest(std::string(REGOLITH_SOURCE_DIR) + "/manifests/smoke.toml");
  const std::vector<RunSpec> runs = expand(m);
  const auto in = [&](const char* env) {
    for (const auto& r : runs)
      if (std::get<std::string>(r.params.at("run.environment")) == env) return r.params;
    throw std::runtime_error(env);
  };
  const ParamSet terrestrial = in("terrestrial"), lunar = in("lunar");
  ParamSet kappa1 = terrestrial, slump = terrestrial;
  kappa1["material.rolling_kappa"] = 1.0;
  ASSERT_TRUE(slump.contains("run.gravity"));
  slump["run.gravity"] = 5.0;  // not the material nor the environment
  EXPECT_NE(thisEngineFor(terrestrial), thisEngineFor(lunar));
  EXPECT_NE(thisEngineFor(terrestrial), thisEngineFor(kappa1));
  EXPECT_EQ(thisEngineFor(terrestrial), thisEngineFor(slump));

  const auto record = [](nlohmann::json provenance) { return nlohmann::json{{"provenance", provenance}}; };
  const auto verdict = [&](const nlohmann::json& rec, const ParamSet& p) {
    const EngineVerdict v = engineVerdict(rec, p);
    return std::pair{v.match, v.own};
  };
  using M = EngineMatch;
  const std::string mine = thisEngineFor(lunar), other = "00000000000000ff";
  // The run's own fingerprint decides where the record has it, whatever the default one says.
  EXPECT_EQ(verdict(record({{"engine_fingerprint", other}, {"run_engine_fingerprint", mine}}), lunar),
            std::pair(M::Same, true));
  EXPECT_EQ(verdict(record({{"engine_fingerprint", thisEngine()}, {"run_engine_fingerprint", other}}), lunar),
            std::pair(M::Other, true));
  // ... and it is the run's own: the lunar one is not the terrestrial run's.
  EXPECT_EQ(verdict(record({{"run_engine_fingerprint", mine}}), terrestrial), std::pair(M::Other, true));
  // Records from before it: the default material's; before either: unknown.
  EXPECT_EQ(verdict(record({{"engine_fingerprint", thisEngine()}}), lunar), std::pair(M::Same, false));
  EXPECT_EQ(verdict(record({{"engine_fingerprint", other}}), lunar), std::pair(M::Other, false));
  EXPECT_EQ(verdict(record({{"git_commit", "5fb37ed"}}), lunar), std::pair(M::Unknown, false));
}

TEST(Results, WritersOfOneTableAtOnceEachRenameAWholeFileIntoPlace) {
  // Two runners on one study write its tables at the same moment. With one temporary name for
  // all, one truncates the other's half-written file or renames it away from under it.
  const auto dir = std::filesystem::temp_directory_path() / ("regolith-atomic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "summary.csv").string();
  std::vector<std::string> texts;
  for (int w = 0; w < 4; ++w) texts.push_back(std::string(200000, static_cast<char>('a' + w)) + "\n");
  std::atomic<int> errors{0};
  std::vector<std::thread> writers;
  for (int w = 0; w < 4; ++w)
    writers.emplace_back([&, w] {
      for (int k = 0; k < 50; ++k) try {
          writeTextAtomically(path, texts[w]);
        } catch (const std::exception&) {
          ++errors;
        }
    });
  for (auto& t : writers) t.join();
  EXPECT_EQ(errors.load(), 0);
  std::ifstream in(path, std::ios::binary);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(std::find(texts.begin(), texts.end(), got), texts.end()) << "a mixed or partial file";
  int files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "temporary files left behind";
  std::filesystem::remove_all(dir);
}

TEST(StudyStages, ASpecimenIsNeededOnlyUntilEveryGroundThatReadsItIsMade) {
  // The smoke study: one seed, 3 gravities x 2 environments, so 6 grounds from 1 specimen.
  const auto dir = std::filesystem::temp_directory_path() / ("regolith-stages-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const Study s{prepareStudyDir(std::string(REGOLITH_SOURCE_DIR) + "/manifests/smoke.toml", dir.string())};
  std::vector<const RunSpec*> all;
  for (const auto& r : s.runs) all.push_back(&r);
  ASSERT_EQ(all.size(), 6u);
  const auto make_ground = [&](const RunSpec& r) {
    const auto g = s.consolidatedDir(s.consolidationKey(r));
    std::filesystem::create_directories(g);
    for (const char* f : {"result.json", "consolidated.h5"}) std::ofstream(g / f) << "{}";
  };
  NeededStages n = neededStages(s, all);
  EXPECT_EQ(n.specimens.size(), 1u);
  EXPECT_EQ(n.consolidations.size(), 6u);
  EXPECT_EQ(pendingWork(s).specimens.size(), 1u);

  for (std::size_t i = 0; i + 1 < all.size(); ++i) make_ground(*all[i]);
  n = neededStages(s, all);
  ASSERT_EQ(n.specimens.size(), 1u) << "the last ground still needs the specimen";
  EXPECT_EQ(n.specimens[0].run, all.back());
  EXPECT_EQ(pendingWork(s).consolidations, std::vector<std::string>{"consolidation:" + s.consolidationKey(*all.back())});

  make_ground(*all.back());
  n = neededStages(s, all);
  EXPECT_TRUE(n.specimens.empty()) << "every ground is made: nothing reads the specimen";
  EXPECT_EQ(n.consolidations.size(), 6u) << "the grounds stay, as the runs' prerequisites";
  const PendingWork w = pendingWork(s);
  EXPECT_TRUE(w.specimens.empty());
  EXPECT_TRUE(w.consolidations.empty());
  EXPECT_EQ(w.runs.size(), 6u);
  std::filesystem::remove_all(dir);
}
