#include "studies/runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "core/build_info.hpp"
#include "core/engine_fingerprint.hpp"
#include "core/state_hash.hpp"
#include "studies/biaxial.hpp"
#include "studies/consolidation.hpp"
#include "studies/cutting.hpp"
#include "studies/repose.hpp"
#include "studies/scenario_table.hpp"
#include "studies/slurm.hpp"
#include "studies/specimen.hpp"
#include "studies/study.hpp"
#include "studies/study_tables.hpp"
#include "tables/bodies.hpp"
#include "tables/reductions.hpp"
#include "tables/results.hpp"
#include "tables/run_filter.hpp"

extern char** environ;

namespace regolith::studies {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_stop = 0;
double g_checkpoint_override = 0;  // setCheckpointIntervalOverride
void onStopSignal(int) { g_stop = 1; }

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string hostName() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string plain(const Value& v) {
  std::string s = describe(v);
  if (s.size() >= 2 && s.front() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// An exclusive lock on a job folder, held while the job runs (released when the process ends);
// `wait` blocks until it is free instead of giving up.
class JobLock {
 public:
  explicit JobLock(const fs::path& dir, bool wait = false) {
    fd_ = ::open((dir / ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    locked_ = fd_ >= 0 && ::flock(fd_, wait ? LOCK_EX : LOCK_EX | LOCK_NB) == 0;
  }
  ~JobLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool locked() const { return locked_; }

 private:
  int fd_ = -1;
  bool locked_ = false;
};

bool isLockedByOther(const fs::path& dir) {
  if (!fs::exists(dir / ".lock")) return false;
  JobLock probe(dir);
  return !probe.locked();
}

// "regolith 40a2291 on vm, 1 thread(s)": who runs a job, for its log.txt.
std::string jobOrigin(int threads) {
  return fmt::format("regolith {} on {}, {} thread(s)", core::buildInfo().git_commit.substr(0, 7), hostName(), threads);
}

// Who makes a run or a stage: the binary and its engine fingerprint, and for a run that engine's
// fingerprint on the material and environment the manifest gives the run (a stage serves runs of
// several environments, and nothing compares a stage's record).
nlohmann::json provenance(int threads, const ParamSet* run_params = nullptr) {
  const auto& b = core::buildInfo();
  nlohmann::json p = {{"program", "regolith"},         {"version", b.version}, {"git_commit", b.git_commit},
                      {"git_dirty", b.git_dirty},      {"compiler", b.compiler}, {"flags", b.flags},
                      {"engine_fingerprint", thisEngine()},
                      {"host", hostName()},            {"threads", threads}};
  if (run_params) p["run_engine_fingerprint"] = thisEngineFor(*run_params);
  return p;
}

// One attempt at a run, from its run.json record: when, by which binary, how it ended.
nlohmann::json attemptOf(const nlohmann::json& rec) {
  nlohmann::json a = {{"started", rec.value("started", "")}, {"status", rec.value("status", "")}};
  if (rec.contains("ended")) a["ended"] = rec["ended"];
  if (rec.contains("provenance") && rec["provenance"].is_object()) {
    a["git_commit"] = tables::recordedBinary(rec);
    a["git_dirty"] = rec["provenance"].value("git_dirty", false);
    a["host"] = rec["provenance"].value("host", "");
  }
  return a;
}

// Throttled progress file the runner reads.
std::function<void(const Progress&)> progressWriter(const fs::path& dir) {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [dir, last](const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(500)) return;
    *last = now;
    writeJson(dir / "progress.json", {{"phase", p.phase},
                                      {"fraction", p.fraction},
                                      {"particle_steps", p.particle_steps},
                                      {"rate", p.rate},
                                      {"pid", static_cast<long>(getpid())}});
  };
}

JobContext jobContext(const fs::path& dir, const ParamSet& params, int threads) {
  JobContext ctx;
  ctx.dir = dir.string();
  ctx.threads = threads;
  ctx.checkpoint_interval_s =
      g_checkpoint_override > 0 ? g_checkpoint_override : getReal(params, "output.checkpoint_interval");
  ctx.stop_requested = [] { return g_stop != 0; };
  ctx.report = progressWriter(dir);
  return ctx;
}

// A cached stage ("specimen" or "consolidation") of the runs that share `key`.
int executeStage(const Study& s, const std::string& kind, const std::string& key, int threads) {
  const bool specimen = kind == "specimen";
  const RunSpec* run = nullptr;
  for (const auto& r : s.runs)
    if ((specimen ? s.specimenKey(r) : s.consolidationKey(r)) == key) run = &r;
  if (!run) throw std::runtime_error(fmt::format("no run of {} uses {} {}", s.dir.string(), kind, key));
  const fs::path dir = specimen ? s.specimenDir(key) : s.consolidatedDir(key);
  fs::create_directories(dir);
  JobLock lock(dir);
  if (!lock.locked()) return 4;
  if (specimen ? s.specimenDone(key) : s.consolidationDone(key)) return 0;
  const JobContext ctx = jobContext(dir, run->params, threads);
  const Stage stage_id = specimen ? Stage::Specimen : Stage::Consolidation;
  nlohmann::json stage = {{"stage", kind}, {"key", key}, {"status", "running"}, {"started", nowIso()},
                          {"provenance", provenance(threads)}};
  stage["parameters"] = toJson(stageParameters(run->params, stage_id));
  writeJson(dir / "stage.json", stage);
  spdlog::info("{} {} started by {}", kind, key, jobOrigin(threads));
  try {
    double wall = 0, steps = 0;
    if (specimen) {
      const SpecimenReport rep = generateSpecimen(run->params, ctx);
      wall = rep.wall_time;
      steps = rep.particle_steps;
    } else {
      const std::string sk = s.specimenKey(*run);
      if (!s.specimenDone(sk)) throw std::runtime_error(fmt::format("specimen {} is not ready", sk));
      runConsolidation(run->params, (s.specimenDir(sk) / "specimen.h5").string(), ctx);
      const tables::JobResult res = tables::readResult(ctx.path("result.json"));
      wall = res.wall_seconds;
      steps = res.particle_steps;
    }
    stage["status"] = "done";
    stage["ended"] = nowIso();
    stage["wall_time_s"] = wall;
    stage["particle_steps_per_s"] = steps / std::max(1e-9, wall);
    writeJson(dir / "stage.json", stage);
    spdlog::info("{} {} done: {:.3g} particle-steps in {:.0f} s", kind, key, steps, wall);
    return 0;
  } catch (const Interrupted&) {
    stage["status"] = "interrupted";
    writeJson(dir / "stage.json", stage);
    spdlog::info("{} {} interrupted", kind, key);
    return 3;
  } catch (const std::exception& e) {
    stage["status"] = "failed";
    stage["reason"] = e.what();
    writeJson(dir / "stage.json", stage);
    spdlog::error("{} {}: {}", kind, key, e.what());
    return 1;
  }
}

// A run's record as it starts: who runs it, on what, with which parameters.
nlohmann::json runRecordAtStart(const Study& s, const RunSpec& run, int threads) {
  nlohmann::json rec = {{"run_id", run.id},
                        {"study", s.manifest.name},
                        {"scenario", s.manifest.scenario},
                        {"status", "running"},
                        {"started", nowIso()},
                        {"specimen", s.specimenKey(run)},
                        {"consolidated", s.cachesConsolidation() ? s.consolidationKey(run) : ""},
                        {"provenance", provenance(threads, &run.params)},
                        {"parameters", toJson(run.params)}};
  nlohmann::json swept = nlohmann::json::object();
  for (const auto& [k, v] : run.swept) swept[k] = plain(v);
  rec["swept"] = swept;
  if (const auto body = tables::bodyOfGravityFactor(getReal(run.params, "run.gravity"))) rec["gravity_body"] = *body;
  return rec;
}

// The attempts an earlier record `old` lists, with its own last one where it does not list it:
// one still "running" was cut off (its process died without a word).
nlohmann::json earlierAttempts(const nlohmann::json& old) {
  nlohmann::json attempts = nlohmann::json::array();
  if (old.is_null() || !old.contains("started")) return attempts;
  const bool listed = old.contains("attempts") && old["attempts"].is_array();
  if (listed) attempts = old["attempts"];
  if (old.value("status", "") == "running") {
    nlohmann::json cut = attemptOf(old);
    cut["status"] = "cut off";
    attempts.push_back(cut);
  } else if (!listed) {  // written before run.json listed attempts
    attempts.push_back(attemptOf(old));
  }
  return attempts;
}

int executeRun(const Study& s, const std::string& id, int threads) {
  const RunSpec* run = s.findRun(id);
  if (!run) throw std::runtime_error(fmt::format("no run {} in {}", id, s.dir.string()));
  const fs::path dir = s.runDir(*run);
  fs::create_directories(dir);
  JobLock lock(dir);
  if (!lock.locked()) return 4;
  if (s.runDone(*run)) return 0;
  const nlohmann::json old = readJson(dir / "run.json");  // an earlier attempt's record, if any
  // A folder of another run (same id, other parameters) is never reused.
  if (!old.is_null() && old.contains("parameters") && !sameIdentity(old["parameters"], run->params))
    throw std::runtime_error(fmt::format("{}: holds a run with other parameters; refusing to touch it", dir.string()));

  const std::string key = s.specimenKey(*run);
  nlohmann::json rec = runRecordAtStart(s, *run, threads);
  // Every attempt at the run, oldest first: a resumed run's provenance names only the binary that
  // finished it, so each attempt keeps its own binary, times and outcome.
  nlohmann::json attempts = earlierAttempts(old);
  if (!old.is_null() && old.contains("started"))
    rec["first_started"] = old.value("first_started", old["started"].get<std::string>());
  const auto finish = [&](const std::string& status) {
    rec["status"] = status;
    rec["ended"] = nowIso();
    rec["attempts"] = attempts;
    rec["attempts"].push_back(attemptOf(rec));
    writeJson(dir / "run.json", rec);
    spdlog::info("run {} {} (attempt {})", run->id, status, attempts.size() + 1);
  };
  rec["attempts"] = attempts;
  writeJson(dir / "run.json", rec);
  spdlog::info("run {} started (attempt {}) by {}: {}", run->id, attempts.size() + 1, jobOrigin(threads), rec["swept"].dump());

  JobContext ctx = jobContext(dir, run->params, threads);
  ctx.stamp = {{"program", "regolith"},
               {"version", core::buildInfo().version},
               {"git_commit", core::buildInfo().git_commit},
               {"study", s.manifest.name},
               {"run_id", run->id}};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    // A run reads the cached consolidated ground where its scenario starts from one, and the
    // specimen otherwise: only what it reads must be there (neededStages).
    const fs::path specimen = s.specimenDir(key) / "specimen.h5";
    std::string ground;
    if (s.cachesConsolidation()) {
      const std::string ck = s.consolidationKey(*run);
      if (!s.consolidationDone(ck)) throw std::runtime_error(fmt::format("consolidated ground {} is not ready", ck));
      ground = (s.consolidatedDir(ck) / "consolidated.h5").string();
    } else if (!s.specimenDone(key)) {
      throw std::runtime_error(fmt::format("specimen {} is not ready", key));
    }
    const ScenarioKind& kind = scenarioKind(s.manifest.scenario);
    kind.run(run->params, kind.starts_from_ground ? ground : specimen.string(), ctx);
    const tables::JobResult res = tables::readResult(ctx.path("result.json"));
    rec["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rec["particle_steps"] = res.particle_steps;
    rec["particle_steps_per_s"] = res.particle_steps / std::max(1e-9, res.wall_seconds);
    spdlog::info("run {}: {:.3g} particle-steps at {:.3g} per s over all its attempts; this one took {:.0f} s", run->id,
                 res.particle_steps, rec["particle_steps_per_s"].get<double>(), rec["wall_time_s"].get<double>());
    finish("done");
    return 0;
  } catch (const Interrupted&) {
    finish("interrupted");
    return 3;
  } catch (const std::exception& e) {
    rec["reason"] = e.what();
    finish("failed");
    spdlog::error("run {}: {}", id, e.what());
    return 1;
  }
}

// A job the runner schedules: a process running `regolith _job`.
struct Job {
  std::string name{};  // "specimen:<key>" or "run:<id>"
  fs::path dir{};
  std::string label{};  // every axis, for the log
  std::string short_label{};  // the progress line's (progressLabel); the label where empty
  std::string needs{};  // name of the job this one waits for ("" for none)
  pid_t pid = 0;
  int threads = 1;
  // Held: another runner holds its lock (two runners on one study): a stage is waited for, a run
  // left to that runner; either is taken back if its lock frees with the job undone.
  enum State { Pending, Running, Done, Failed, Skipped, Interrupted, Held } state = Pending;
  std::string reason{};
  double fraction = 0, rate = 0;
  double first_fraction = -1;  // as first seen by this runner (-1: not yet; counts as 0): a resumed job starts part done
  std::string phase{};
  double work = 1;  // estimated particle-steps, the job's weight in the ETA
};

// Whether a job's record says it is done (by this runner or another).
bool jobFinished(const Study& s, const Job& j) {
  const auto colon = j.name.find(':');
  const std::string kind = j.name.substr(0, colon), key = j.name.substr(colon + 1);
  if (kind == "specimen") return s.specimenDone(key);
  if (kind == "consolidation") return s.consolidationDone(key);
  const RunSpec* r = s.findRun(key);
  return r && s.runDone(*r);
}

// A job another runner holds: a run is left to it, a stage waited for (the runs that need it
// are work for both). Its progress, by the other runner, counts in the study's ETA from here on.
void holdJob(Job& j) {
  j.state = Job::Held;
  j.first_fraction = -1;
  j.reason = "held by another runner";
  const bool stage = j.name.rfind("run:", 0) != 0;
  spdlog::info("{}: held by another runner; {}", j.label, stage ? "waiting for it" : "left to it");
}

// Jobs another runner holds: done by it, or let go undone (it stopped) and so taken back; and
// pending jobs it has taken meanwhile (only a folder with a lock file is probed).
void pollHeldJobs(std::vector<Job>& jobs, const Study& s, bool tty) {
  for (auto& j : jobs) {
    if (j.state == Job::Pending) {
      if (isLockedByOther(j.dir)) holdJob(j);
      continue;
    }
    if (j.state != Job::Held) continue;
    if (!jobFinished(s, j) && isLockedByOther(j.dir)) continue;  // still the other's
    if (jobFinished(s, j)) {  // asked again: it may have ended as the lock was probed
      j.state = Job::Done;
      if (!tty) spdlog::info("{}: done by another runner", j.label);
    } else {
      j.state = Job::Pending;
      j.first_fraction = -1;
      j.fraction = 0;
      spdlog::info("{}: let go undone by another runner; taking it", j.label);
    }
  }
}

// Jobs run this very binary: /proc/self/exe stays valid even if the file is rebuilt meanwhile.
constexpr const char* kSelfExe = "/proc/self/exe";
std::string selfName() { return fs::read_symlink(kSelfExe).string(); }

pid_t spawnJob(const fs::path& study_dir, const Job& job, int threads) {
  fs::create_directories(job.dir);
  const std::string exe = selfName(), log = (job.dir / "log.txt").string(), t = std::to_string(threads);
  const std::string sd = study_dir.string();
  std::vector<std::string> args = {exe, "_job", sd, job.name, "--threads", t};
  if (g_checkpoint_override > 0) args.insert(args.end(), {"--checkpoint-interval", fmt::format("{}", g_checkpoint_override)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, kSelfExe, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", exe, std::strerror(rc)));
  return pid;
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 90) return fmt::format("{:.0f}s", s);
  if (s < 5400) return fmt::format("{:.0f}m", s / 60);
  return fmt::format("{:.1f}h", s / 3600);
}

}  // namespace

bool progressIsFrom(const nlohmann::json& progress, long pid) {
  return progress.is_object() && progress.contains("pid") && progress["pid"].is_number_integer() &&
         progress["pid"].get<long>() == pid;
}

double shareDone(const std::vector<JobShare>& jobs) {
  double left = 0, done = 0;  // of what was left when this runner started
  for (const auto& j : jobs) {
    left += j.weight * (1.0 - j.first);
    done += j.weight * std::max(0.0, j.now - j.first);
  }
  return left > 0 ? done / left : 1.0;
}

double EtaEstimate::update(double t, double share_done) {
  if (share_done >= 1.0) return 0.0;
  const double rate = rate_.update(t, share_done);
  return share_done > 0.01 && rate > 0 ? (1 - share_done) / rate : -1.0;
}

std::string progressLabel(const RunSpec& run, const std::vector<std::string>& varying) {
  std::string label = "run " + run.id.substr(0, 6);
  for (const auto& [k, v] : run.swept) {
    if (std::find(varying.begin(), varying.end(), k) == varying.end()) continue;
    if (k == "environment")
      label += " " + plain(v);
    else if (k == "seed")
      label += " s" + plain(v);
    else
      label += fmt::format(" {}={}", k.substr(k.rfind('.') + 1), plain(v));
  }
  return label;
}

bool matchesFilter(const RunSpec& run, const std::string& filter) {
  return tables::matchesOnlyFilter(
      run.id,
      [&](const std::string& axis) -> std::optional<std::string> {
        for (const auto& [k, v] : run.swept)
          if (k == axis) return plain(v);
        return std::nullopt;
      },
      tables::parseOnlyFilter(filter));
}

int runJob(const std::string& study_dir, const std::string& job, int threads) {
  installStopHandlers();
  spdlog::set_pattern("[%Y-%m-%d %H:%M:%S] %l %v");  // the job's log.txt spans days, so each line has its date
  const Study s{fs::path(study_dir)};
  omp_set_num_threads(threads);
  const auto colon = job.find(':');
  const std::string kind = job.substr(0, colon), key = colon == std::string::npos ? "" : job.substr(colon + 1);
  if (kind == "specimen" || kind == "consolidation") return executeStage(s, kind, key, threads);
  if (kind == "run") return executeRun(s, key, threads);
  throw std::runtime_error(fmt::format("unknown job '{}'", job));
}

std::optional<WaitSetting> jobWaitSetting(int jobs, int threads, int cores, bool user_set) {
  if (user_set || threads <= 1) return std::nullopt;
  if (jobs * threads > cores) return WaitSetting{"OMP_WAIT_POLICY", "PASSIVE"};
  return WaitSetting{"GOMP_SPINCOUNT", "10000"};
}

int busyCores(const std::string& cpu_before, const std::string& cpu_after, int cores) {
  // (busy, total) jiffies: user nice system idle iowait irq softirq steal (guest time is in user).
  const auto read = [](const std::string& line) -> std::optional<std::pair<double, double>> {
    std::istringstream in(line);
    std::string name;
    if (!(in >> name) || name != "cpu") return std::nullopt;
    double v[8], total = 0;
    for (double& x : v) {
      if (!(in >> x)) return std::nullopt;
      total += x;
    }
    return std::pair{total - v[3] - v[4], total};
  };
  const auto a = read(cpu_before), b = read(cpu_after);
  if (!a || !b || !(b->second > a->second)) return 0;
  const double share = std::clamp((b->first - a->first) / (b->second - a->second), 0.0, 1.0);
  return static_cast<int>(std::lround(share * cores));
}

int reuseFinishedRuns(const Study& s, const std::vector<const RunSpec*>& runs, const std::vector<std::string>& from) {
  int copied = 0;
  for (const RunSpec* r : runs) {
    const fs::path dest = s.runDir(*r);
    if (fs::exists(dest)) continue;  // run or begun here: never replaced
    for (const auto& dir : from) {
      const fs::path src = fs::path(dir) / r->id;
      const nlohmann::json rec = finishedRunRecord(src);
      if (rec.is_null() || !rec.contains("parameters") || !sameIdentity(rec["parameters"], r->params)) continue;
      const fs::path tmp = s.dir / (r->id + ".reuse.tmp");
      fs::remove_all(tmp);
      try {
        fs::create_directories(tmp);
        for (const auto& f : fs::directory_iterator(src)) {
          const std::string name = f.path().filename().string();
          if (name == ".lock" || name == "progress.json") continue;  // another process's state
          fs::copy(f.path(), tmp / name, fs::copy_options::recursive);
        }
        nlohmann::json copy = rec;
        copy["reused_from"] = {{"folder", fs::absolute(src).lexically_normal().string()}, {"copied", nowIso()}};
        writeJson(tmp / "run.json", copy);
        fs::rename(tmp, dest);
      } catch (...) {
        std::error_code ignored;  // a half-made copy is not left beside the runs
        fs::remove_all(tmp, ignored);
        throw;
      }
      ++copied;
      break;
    }
  }
  return copied;
}

namespace {

int countJobs(const std::vector<Job>& jobs, Job::State st) {
  return static_cast<int>(std::count_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.state == st; }));
}

// What `run` was asked to do: the selected runs and the jobs they need, in order (stages first).
struct StudyPlan {
  std::vector<const RunSpec*> selected;
  std::vector<Job> jobs;
  std::size_t specimens = 0, grounds = 0;
};

// The stage jobs the unfinished runs need: a finished study moved with its records alone (no
// stage cache) has nothing to make again. The specimen job of a run whose ground is made is left
// out (nothing left reads it); the ground jobs stay in, done or not, as the runs' prerequisites.
void addStageJobs(const Study& s, const std::vector<const RunSpec*>& unfinished, StudyPlan& plan) {
  const NeededStages needed = neededStages(s, unfinished);
  for (const auto& [key, r] : needed.specimens) {
    Job j{.name = "specimen:" + key, .dir = s.specimenDir(key), .label = "specimen " + key.substr(0, 6),
          .work = estimateJobWork(r->params, s.manifest.scenario).specimen};
    if (s.specimenDone(key)) j.state = Job::Done;
    plan.jobs.push_back(j);
  }
  for (const auto& [key, r] : needed.consolidations) {
    std::string label = "ground " + key.substr(0, 6);
    for (const auto& [k, v] : r->swept)
      if (k == "gravity" || k == "environment" || k == "seed") label += fmt::format(" {}={}", k, plain(v));
    Job j{.name = "consolidation:" + key, .dir = s.consolidatedDir(key), .label = label,
          .needs = "specimen:" + s.specimenKey(*r), .work = estimateJobWork(r->params, s.manifest.scenario).consolidation};
    if (s.consolidationDone(key)) j.state = Job::Done;
    plan.jobs.push_back(j);
  }
  plan.specimens = needed.specimens.size();
  plan.grounds = needed.consolidations.size();
}

// The axes whose value differs among the selected runs: the progress line names only those.
std::vector<std::string> varyingAxes(const std::vector<const RunSpec*>& selected) {
  std::vector<std::string> varying;
  if (selected.empty()) return varying;
  for (const auto& [k, v0] : selected.front()->swept) {
    std::set<std::string> values;
    for (const RunSpec* r : selected)
      for (const auto& [k2, v] : r->swept)
        if (k2 == k) values.insert(plain(v));
    if (values.size() > 1) varying.push_back(k);
  }
  return varying;
}

StudyPlan planStudy(const Study& s, const RunOptions& o) {
  StudyPlan plan;
  for (const auto& r : s.runs)
    if (matchesFilter(r, o.only)) plan.selected.push_back(&r);
  if (!o.reuse.empty())
    spdlog::info("reused {} finished run(s) of {} (the same run ids and parameters), copied in",
                 reuseFinishedRuns(s, plan.selected, o.reuse), fmt::join(o.reuse, ", "));
  std::vector<const RunSpec*> unfinished;
  std::set<const RunSpec*> finished;  // each run.json read once
  for (const RunSpec* r : plan.selected)
    if (s.runDone(*r))
      finished.insert(r);
    else
      unfinished.push_back(r);
  addStageJobs(s, unfinished, plan);
  const std::vector<std::string> varying = varyingAxes(plan.selected);
  for (const RunSpec* r : plan.selected) {
    std::string label = "run " + r->id.substr(0, 6);
    for (const auto& [k, v] : r->swept) label += fmt::format(" {}={}", k, plain(v));
    Job j{.name = "run:" + r->id, .dir = s.runDir(*r), .label = label, .short_label = progressLabel(*r, varying),
          .needs = s.prerequisite(*r), .work = estimateJobWork(r->params, s.manifest.scenario).run};
    if (finished.count(r)) j.state = Job::Done;
    plan.jobs.push_back(j);
  }
  for (auto& j : plan.jobs)
    if (j.state == Job::Done) j.first_fraction = 1.0;  // nothing of it is left to this runner
  return plan;
}

// Finished runs made by another binary: whether they belong with this binary's, from the
// engine fingerprints their records carry.
void warnAboutOtherMakers(const Study& s) {
  for (const auto& [maker, n] : finishedRunMakers(s)) {
    const std::string other = maker.binary.substr(0, 7), mine = core::buildInfo().git_commit.substr(0, 7);
    const bool another_binary = maker.binary != core::buildInfo().git_commit;
    const auto [match, own] = maker.verdict;
    if (match == EngineMatch::Unknown && another_binary)
      spdlog::warn("{} finished run(s) were made by binary {}, not this one ({}), before records carried an "
                   "engine fingerprint: run ids leave out the code version, so they belong with this binary's "
                   "runs only if the physics is the same",
                   n, other, mine);
    else if (match == EngineMatch::Other && own)
      spdlog::warn("{} finished run(s) were made by binary {}, whose engine steps their own material and "
                   "environment to other bits than this binary's ({}): keep this binary's runs apart (another "
                   "--out) or make those again",
                   n, other, mine);
    else if (match == EngineMatch::Other)
      spdlog::warn("{} finished run(s) were made by binary {}, whose engine fingerprint {} is not this binary's "
                   "({}, {}): its engine steps to other bits, so keep this binary's runs apart (another --out) "
                   "or make those again",
                   n, other, maker.engine, mine, thisEngine());
    else if (match == EngineMatch::Same && own && another_binary)
      spdlog::info("{} finished run(s) were made by binary {}, not this one ({}), whose engine steps their own "
                   "material and environment to this binary's bits (the scenarios' own code is not covered by "
                   "the fingerprint)",
                   n, other, mine);
    else if (match == EngineMatch::Same && another_binary)
      spdlog::info("{} finished run(s) were made by binary {}, not this one ({}), with this binary's engine "
                   "fingerprint {}: the engine steps them to the same bits on the default material (their "
                   "records predate the fingerprint on a run's own material; the scenarios' own code is not "
                   "covered by it)",
                   n, other, mine, thisEngine());
  }
}

// How many jobs at once, with how many threads each (0 in the options: fill the machine).
struct CoreShare {
  int jobs = 1, threads = 1;
};
CoreShare shareCores(const RunOptions& o, int pending, int ncpu) {
  CoreShare c;
  c.jobs = o.jobs > 0 ? o.jobs : (o.threads > 0 ? std::max(1, ncpu / o.threads) : std::clamp(pending, 1, ncpu));
  c.threads = o.threads > 0 ? o.threads : std::max(1, ncpu / c.jobs);
  return c;
}

// Other work on the machine as the study starts: said, and where the jobs' threads would
// outnumber the free cores they sleep at barriers instead of spinning.
void fitToBusyMachine(const CoreShare& c, int ncpu) {
  const auto cpu_line = [] {
    std::string line;
    if (std::ifstream in("/proc/stat"); in) std::getline(in, line);
    return line;
  };
  const std::string before = cpu_line();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const int busy = busyCores(before, cpu_line(), ncpu);
  if (busy > 0 && c.jobs * c.threads + busy > ncpu)
    spdlog::warn("the machine is already busy ({} of its {} cores at work as the study starts): {} job(s) x {} "
                 "thread(s) share the cores with that work; --jobs and --threads leave it room (results are the "
                 "same for any thread count)",
                 busy, ncpu, c.jobs, c.threads);
  const int free_cores = std::max(1, ncpu - busy);
  const bool user_set = std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr;
  if (const auto wait = jobWaitSetting(c.jobs, c.threads, free_cores, user_set)) {
    setenv(wait->name.c_str(), wait->value.c_str(), 1);  // the jobs inherit it
    if (wait->name == "OMP_WAIT_POLICY")
      spdlog::info("{} jobs x {} threads exceed the {} free cores: the jobs' threads sleep at barriers "
                   "(OMP_WAIT_POLICY=PASSIVE) instead of spinning", c.jobs, c.threads, free_cores);
  }
}

// The jobs' processes that ended: done, interrupted (checkpointed), held by another runner, or
// failed with the reason their record gives.
void reapJobs(std::vector<Job>& jobs, bool tty) {
  for (auto& j : jobs) {
    if (j.state != Job::Running) continue;
    int status = 0;
    if (waitpid(j.pid, &status, WNOHANG) != j.pid) continue;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 0) {
      j.state = Job::Done;
    } else if (code == 3) {
      j.state = Job::Interrupted;
      j.reason = "interrupted (checkpoint written; run again to resume)";
    } else if (code == 4) {
      holdJob(j);
    } else {
      j.state = Job::Failed;
      const auto rec = readJson(j.dir / (j.name.rfind("run:", 0) == 0 ? "run.json" : "stage.json"));
      if (!rec.is_null() && rec.contains("reason")) j.reason = rec["reason"].get<std::string>();
      else if (WIFSIGNALED(status)) j.reason = fmt::format("killed by signal {}", WTERMSIG(status));
      else j.reason = fmt::format("exit code {}", code);
      spdlog::error("{} failed: {} (log: {})", j.label, j.reason, (j.dir / "log.txt").string());
    }
    if (!tty && j.state != Job::Held)
      spdlog::info("{}: {}", j.label,
                   j.state == Job::Done ? "done" : j.state == Job::Interrupted ? "interrupted" : "FAILED");
  }
  // A job whose prerequisite failed cannot start.
  for (auto& j : jobs)
    if (j.state == Job::Pending && !j.needs.empty())
      for (const auto& sp : jobs)
        if (sp.name == j.needs && (sp.state == Job::Failed || sp.state == Job::Skipped)) {
          j.state = Job::Skipped;
          j.reason = fmt::format("its {} failed", sp.name.substr(0, sp.name.find(':')));
        }
}

// Starts what is ready, up to `c.jobs` at once. Without --threads (`fixed_threads` false), the
// cores are shared among the jobs that can run now: a lone job (the specimen, typically) gets
// them all. Thread counts never change results.
void startReadyJobs(std::vector<Job>& jobs, const Study& s, const CoreShare& c, bool fixed_threads, bool tty) {
  const auto ready = [&](const Job& j) {
    if (j.state != Job::Pending) return false;
    if (j.needs.empty()) return true;
    // (A prerequisite not in the list is never one left to make: neededStages.)
    const auto sp = std::find_if(jobs.begin(), jobs.end(), [&](const Job& x) { return x.name == j.needs; });
    return sp == jobs.end() || sp->state == Job::Done;
  };
  int running = countJobs(jobs, Job::Running), busy = 0;
  for (const auto& j : jobs)
    if (j.state == Job::Running) busy += j.threads;
  int waiting = static_cast<int>(std::count_if(jobs.begin(), jobs.end(), ready));
  for (auto& j : jobs) {
    if (running >= c.jobs || busy >= c.jobs * c.threads) break;
    if (!ready(j)) continue;
    if (jobFinished(s, j)) {  // made meanwhile by another runner on this study: nothing to spawn
      j.state = Job::Done;
      j.first_fraction = 1.0;  // none of it was this runner's work
      --waiting;
      if (!tty) spdlog::info("{}: done by another runner", j.label);
      continue;
    }
    const int free = c.jobs * c.threads - busy;
    j.threads = fixed_threads ? c.threads : std::max(1, free / std::max(1, std::min(waiting, c.jobs - running)));
    j.pid = spawnJob(s.dir, j, j.threads);
    j.state = Job::Running;
    ++running;
    --waiting;
    busy += j.threads;
  }
}

// The progress line: jobs done of all, what runs now and how far, particle-steps/s, the ETA.
// Reads each running (or held) job's progress.json into its Job.
std::string progressLine(std::vector<Job>& jobs, EtaEstimate& eta_estimate, double elapsed) {
  double rate = 0;
  std::string current;
  std::vector<JobShare> shares;
  for (auto& j : jobs) {
    // A held job's progress is its holder's (another pid): shown, and counted in the ETA, which
    // is so the study's with both runners on it; its rate is the other runner's to show.
    const bool held = j.state == Job::Held;
    if (j.state == Job::Running || held) {
      const auto pj = readJson(j.dir / "progress.json");
      if (held ? pj.is_object() : progressIsFrom(pj, j.pid)) {
        j.fraction = pj.value("fraction", 0.0);
        j.rate = held ? 0.0 : pj.value("rate", 0.0);
        j.phase = pj.value("phase", "");
        if (j.first_fraction < 0) j.first_fraction = j.fraction;
      }
      rate += j.rate;
      current += fmt::format(" | {} {} {:.0f}%{}", (j.short_label.empty() ? j.label : j.short_label).substr(0, 80),
                             j.phase, 100 * j.fraction, held ? " (other runner)" : "");
    }
    // Progress made since this runner started (for the ETA): a resumed job's earlier part is not.
    const bool finished = j.state != Job::Pending && j.state != Job::Running && j.state != Job::Interrupted && !held;
    shares.push_back({j.work, std::max(0.0, j.first_fraction), finished ? 1.0 : j.fraction});
  }
  const double eta = eta_estimate.update(elapsed, shareDone(shares));
  const int held = countJobs(jobs, Job::Held);
  return fmt::format("{}/{} done, {} running, {} failed{}{} | {:.3g} particle-steps/s | ETA {}",
                     countJobs(jobs, Job::Done), jobs.size(), countJobs(jobs, Job::Running),
                     countJobs(jobs, Job::Failed) + countJobs(jobs, Job::Skipped),
                     held ? fmt::format(", {} held by another runner", held) : "", current, rate,
                     eta >= 0 ? duration(eta) : "?");
}

// Runs the jobs to the end (or to a stop signal, when running jobs are asked to checkpoint):
// reaps, starts, asks after held jobs, and shows progress (redrawn in place on a terminal, a
// log line every 30 s otherwise). Returns whether it was stopped.
bool scheduleJobs(std::vector<Job>& jobs, const Study& s, const CoreShare& c, bool fixed_threads) {
  installStopHandlers();
  const bool tty = isatty(STDERR_FILENO);
  // On a terminal the progress line is redrawn in place: a log line first clears it, so as
  // not to be glued to its end.
  if (tty) spdlog::set_pattern(std::string("\r\033[K") + kConsoleLogPattern);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_line = t0 - std::chrono::hours(1);
  auto last_held_check = t0 - std::chrono::hours(1);  // the first pass asks at once
  EtaEstimate eta_estimate;
  bool stopping = false;
  for (;;) {
    reapJobs(jobs, tty);
    if (const auto now = std::chrono::steady_clock::now(); now - last_held_check >= std::chrono::seconds(2)) {
      last_held_check = now;
      pollHeldJobs(jobs, s, tty);
    }
    if (g_stop && !stopping) {
      stopping = true;
      spdlog::warn("stopping: asking running jobs to checkpoint and exit");
      for (auto& j : jobs)
        if (j.state == Job::Running) kill(j.pid, SIGTERM);
    }
    if (!stopping) startReadyJobs(jobs, s, c, fixed_threads, tty);
    if (countJobs(jobs, Job::Running) == 0 && (stopping || countJobs(jobs, Job::Pending) == 0)) {
      // Before leaving, ask the held jobs once more: one the other runner finished is done here
      // too, and one it let go undone is taken back (it is work left in this study).
      if (stopping || countJobs(jobs, Job::Held) == 0) break;
      pollHeldJobs(jobs, s, tty);
      last_held_check = std::chrono::steady_clock::now();
      if (countJobs(jobs, Job::Pending) == 0) break;
      continue;
    }
    const auto now = std::chrono::steady_clock::now();
    const std::string line = progressLine(jobs, eta_estimate, std::chrono::duration<double>(now - t0).count());
    if (tty) {
      fmt::print(stderr, "\r\033[K{}", line.substr(0, 200));
      std::fflush(stderr);
    } else if (now - last_line >= std::chrono::seconds(30)) {
      spdlog::info("{}", line);
      last_line = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (tty) {
    fmt::print(stderr, "\n");
    spdlog::set_pattern(kConsoleLogPattern);
  }
  return stopping;
}

}  // namespace

void setCheckpointIntervalOverride(double seconds) { g_checkpoint_override = seconds; }

int runStudy(const RunOptions& o) {
  if (o.checkpoint_interval > 0) setCheckpointIntervalOverride(o.checkpoint_interval);
  // The whole manifest is validated (by prepareStudyDir) before anything runs.
  const fs::path study_dir = prepareStudyDir(o.manifest, o.out);
  const Study s{study_dir};
  const Manifest& m = s.manifest;
  StudyPlan plan = planStudy(s, o);
  std::vector<Job>& jobs = plan.jobs;
  const int total = static_cast<int>(jobs.size()), pending = total - countJobs(jobs, Job::Done);
  const int ncpu = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const CoreShare cores = shareCores(o, pending, ncpu);
  spdlog::info(
      "study {}: {} runs ({} selected), {} specimen(s), {} consolidated ground(s); {} job(s) to do, {} at a time x {} "
      "thread(s); out {}",
      m.name, s.runs.size(), plan.selected.size(), plan.specimens, plan.grounds, pending, cores.jobs, cores.threads,
      study_dir.string());
  warnAboutOtherMakers(s);
  if (pending > 0) fitToBusyMachine(cores, ncpu);
  const bool stopped = scheduleJobs(jobs, s, cores, o.threads > 0);

  summarizeStudy(study_dir.string());
  const int failed = countJobs(jobs, Job::Failed) + countJobs(jobs, Job::Skipped);
  spdlog::info("study {}: {} of {} jobs done, {} failed, {} held by another runner, {} interrupted, {} not started; "
               "tables in {}",
               m.name, countJobs(jobs, Job::Done), total, failed, countJobs(jobs, Job::Held),
               countJobs(jobs, Job::Interrupted), countJobs(jobs, Job::Pending), study_dir.string());
  for (const auto& j : jobs)
    if (j.state == Job::Failed || j.state == Job::Skipped) spdlog::warn("  {}: {}", j.label, j.reason);
  if (countJobs(jobs, Job::Interrupted))
    spdlog::info("interrupted jobs resume from their checkpoints when the study is run again");
  if (stopped) return 130;
  if (failed) return 1;
  // Runs still held: the study is not complete yet, so a script's `run && report` waits for
  // the runner that holds them (the last runner to finish exits 0).
  return countJobs(jobs, Job::Held) ? kExitHeldByAnother : 0;
}

namespace {

// A job's state for `status`, from its folder: done, running (another process holds its lock:
// its progress), pending (resumes or restarts), failed (the reason).
std::pair<std::string, std::string> jobState(const fs::path& dir, const std::string& json, bool done) {
  if (done) return {"done", ""};
  if (isLockedByOther(dir)) {
    const auto pj = readJson(dir / "progress.json");
    return {"running", pj.is_null() ? "" : fmt::format("{} {:.0f}%", pj.value("phase", ""), 100 * pj.value("fraction", 0.0))};
  }
  const auto rec = readJson(dir / json);
  if (rec.is_null()) return {"pending", ""};
  const std::string st = rec.value("status", "pending");
  if (st == "failed") return {"failed", rec.value("reason", "")};
  if (st == "interrupted" || st == "running")
    return {"pending", fs::exists(dir / "checkpoint.h5") ? "resumes from its checkpoint" : "restarts"};
  return {st, ""};
}

// The finished runs by binary, by engine fingerprint and by their engine's match with this one.
void printRunMakers(const Study& s) {
  std::map<std::string, int> by_binary, by_engine, by_match;
  for (const auto& [maker, n] : finishedRunMakers(s)) {
    by_binary[maker.binary.substr(0, 7)] += n;
    by_engine[maker.engine] += n;
    const auto [match, own] = maker.verdict;
    by_match[match == EngineMatch::Unknown
                 ? std::string("unknown")
                 : fmt::format("{} on {}", match == EngineMatch::Same ? "same" : "other",
                               own ? "own material" : "default material")] += n;
  }
  const auto counts = [](const std::map<std::string, int>& m) {
    std::string out;
    for (const auto& [k, n] : m) out += fmt::format(" {} ({})", k, n);
    return out;
  };
  if (!by_binary.empty()) {
    fmt::print("finished runs by binary:{}\n", counts(by_binary));
    fmt::print("finished runs by engine fingerprint:{} (this binary: {})\n", counts(by_engine), thisEngine());
    fmt::print("finished runs by engine against this binary's:{}\n", counts(by_match));
  }
}

}  // namespace

int studyStatus(const std::string& study_dir_s) {
  const Study s{fs::path(study_dir_s)};
  // A submitted study: each job's Slurm task beside its state.
  const auto slurm = slurmTaskStates(study_dir_s);
  const auto scheduler = [&](const std::string& job) {
    const auto it = slurm.find(job);
    return it == slurm.end() ? std::string() : " [slurm " + it->second + "]";
  };
  std::map<std::string, int> tally;
  fmt::print("study {} ({}): {} runs\n", s.manifest.name, s.manifest.scenario, s.runs.size());
  fmt::print("{:<14} {:<12} {}\n", "run_id", "state", "sweep / reason");
  std::set<std::string> keys;
  // The stages still to make, as run and submit see them (pendingWork): job names.
  const PendingWork work = pendingWork(s);
  std::set<std::string> to_make(work.specimens.begin(), work.specimens.end());
  to_make.insert(work.consolidations.begin(), work.consolidations.end());
  const auto stage_state = [&](const std::string& job, const fs::path& dir, bool done) -> std::pair<std::string, std::string> {
    // A stage whose runs are all done (a study moved with its records alone), or a specimen
    // whose grounds are all made, is not made again.
    if (!done && !to_make.count(job) && !isLockedByOther(dir))
      return {"not needed", "(what reads it is done) "};
    return jobState(dir, "stage.json", done);
  };
  for (const auto& r : s.runs) {
    const std::string key = s.specimenKey(r);
    if (keys.insert(key).second) {
      const std::string job = "specimen:" + key;
      const auto [st, why] = stage_state(job, s.specimenDir(key), s.specimenDone(key));
      fmt::print("{:<14} {:<12} specimen (seed {}) {}{}\n", key, st, getInt(r.params, "run.seed"), why, scheduler(job));
      ++tally["specimen " + st];
    }
  }
  if (s.cachesConsolidation())
    for (const auto& r : s.runs) {
      const std::string key = s.consolidationKey(r);
      if (!keys.insert(key).second) continue;
      const std::string job = "consolidation:" + key;
      const auto [st, why] = stage_state(job, s.consolidatedDir(key), s.consolidationDone(key));
      fmt::print("{:<14} {:<12} ground (seed {}, gravity {}, {}) {}{}\n", key, st, getInt(r.params, "run.seed"),
                 getReal(r.params, "run.gravity"), getString(r.params, "run.environment"), why, scheduler(job));
      ++tally["ground " + st];
    }
  for (const auto& r : s.runs) {
    const auto [st, why] = jobState(s.runDir(r), "run.json", s.runDone(r));
    std::string sweep;
    for (const auto& [k, v] : r.swept) sweep += fmt::format("{}={} ", k, plain(v));
    fmt::print("{:<14} {:<12} {}{}{}\n", r.id, st, sweep, why, scheduler("run:" + r.id));
    ++tally["run " + st];
  }
  printRunMakers(s);
  std::string line;
  for (const auto& [k, n] : tally) line += fmt::format("{}: {}  ", k, n);
  fmt::print("{}\n", line);
  return 0;
}

int summarizeStudy(const std::string& study_dir_s, bool reduce_again) {
  const Study s{fs::path(study_dir_s)};
  // Runners on one study summarize it one after another, each from the runs finished when it
  // begins, so a table is never replaced by an older one.
  const JobLock tables_lock(s.dir, true);
  const auto& m = s.manifest;
  std::vector<std::string> extra_axes;
  for (const auto& axis : m.sweep)
    if (axis.path != "gravity" && axis.path != "environment" && axis.path != "seed") extra_axes.push_back(axis.path);
  const ScenarioKind& kind = scenarioKind(m.scenario);
  if (reduce_again && !kind.reduce_again)
    throw std::runtime_error(fmt::format("summarize --reduce-again: a {} run records no series to reduce again", m.scenario));
  std::vector<std::string> scenario_cols = kind.columns();
  if (kind.derived_columns)
    scenario_cols.insert(scenario_cols.end(), kind.derived_columns().begin(), kind.derived_columns().end());
  for (const char* c : {"wall_time_s", "particle_steps_per_s"}) scenario_cols.push_back(c);
  std::vector<std::string> header = {"run_id", "scenario", "gravity", "environment", "seed"};
  header.insert(header.end(), extra_axes.begin(), extra_axes.end());
  header.insert(header.end(), scenario_cols.begin(), scenario_cols.end());
  tables::CsvWriter summary((s.dir / "summary.csv").string(), header);

  int rows = 0;
  std::vector<ResultRow> results;
  for (const auto& r : s.runs) {
    if (!s.runDone(r)) continue;
    if (reduce_again) {
      const auto changed = kind.reduce_again(r.params, s.runDir(r).string());
      spdlog::info("run {}: {}", r.id, changed.empty() ? "reductions unchanged" : "rewrote " + fmt::format("{}", fmt::join(changed, ", ")));
    }
    tables::JobResult res = tables::readResult((s.runDir(r) / "result.json").string());
    if (kind.derive) res.columns.merge(kind.derive(r.params, res.columns));
    res.columns["wall_time_s"] = tables::fmtNumber(res.wall_seconds);
    res.columns["particle_steps_per_s"] = tables::fmtNumber(res.particle_steps / std::max(1e-9, res.wall_seconds));
    std::map<std::string, std::string> swept;
    for (const auto& [k, v] : r.swept) swept[k] = plain(v);
    std::vector<std::string> row = {r.id, m.scenario, swept["gravity"], swept["environment"], swept["seed"]};
    for (const auto& a : extra_axes) row.push_back(swept[a]);
    for (const auto& c : scenario_cols) row.push_back(res.columns.count(c) ? res.columns.at(c) : "");
    summary.row(row);
    ++rows;
    ResultRow rr{swept["gravity"], swept["environment"], swept["seed"], {}, res.columns};
    for (const auto& a : extra_axes) rr.extra.push_back(swept[a]);
    results.push_back(rr);
  }
  summary.commit();

  if (kind.study_tables) kind.study_tables(s.dir, extra_axes, results);
  spdlog::info("summarize {}: {} of {} runs in summary.csv", s.dir.string(), rows, s.runs.size());
  return 0;
}

}  // namespace regolith::studies
