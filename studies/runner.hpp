#pragma once
// The study runner: expands a manifest into jobs (shared stages first, then runs), runs each
// job in its own process, N at a time, resumes whatever is unfinished, and writes the
// study tables.
//
// Layout under OUT:
//   cache/specimen-<key>/   specimen.h5, specimen.json (done marker), stage.json, log.txt
//   <study>/manifest.toml   the manifest as last run
//   <study>/<run id>/       run.json, result.json, profile.csv, consolidated.h5, log.txt
//   <study>/summary.csv ... the study tables
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/manifest.hpp"
#include "studies/study.hpp"
#include "studies/windowed_rate.hpp"

namespace regolith::studies {

// The command line's log pattern (a job's log.txt has its own, with the date).
inline constexpr const char* kConsoleLogPattern = "[%H:%M:%S] %^%l%$ %v";

struct RunOptions {
  std::string manifest;
  std::string out = "runs";
  int jobs = 0, threads = 0;  // 0: fill the machine
  std::string only;           // comma-separated: run-id prefixes or axis=value terms
  std::vector<std::string> reuse;  // other studies' folders whose finished runs may be copied in
  double checkpoint_interval = 0;  // > 0: wall seconds between checkpoints, for this invocation
};

// Wall seconds between a job's checkpoints in this process and the jobs it starts, in place of
// each run's output.checkpoint_interval (0: the manifest's). How often a job checkpoints never
// changes its results (a resumed job continues bit for bit), so it is not part of any run id:
// a run begun with one interval is resumed, not run again, with another.
void setCheckpointIntervalOverride(double seconds);

// Copies into study `s` each finished run of the folders `from` that `s` has not run yet (no
// folder of its own): the same run id with the same parameters (sameIdentity) is the same
// computation. The copy goes to a temporary name, then is renamed; its run.json gains
// "reused_from". Returns how many were copied.
int reuseFinishedRuns(const Study& s, const std::vector<const RunSpec*>& runs, const std::vector<std::string>& from);

// Exit status of `run`: 0 every selected run done, 1 a job failed, 130 stopped (jobs
// checkpointed), kExitHeldByAnother: every job this runner could take is done, but runs that
// another runner holds are not yet.
inline constexpr int kExitHeldByAnother = 4;
int runStudy(const RunOptions& options);

// Executes one job ("specimen:<key>" or "run:<id>") of the study in OUT/<study> in this
// process. Exit codes: 0 done, 1 failed, 3 interrupted (checkpoint written), 4 locked by
// another process.
int runJob(const std::string& study_dir, const std::string& job, int threads);

int studyStatus(const std::string& study_dir);
// Writes the study's tables from its finished runs; with `reduce_again`, first works each
// run's reductions out again from its recorded series (the scenario's reduce_again).
int summarizeStudy(const std::string& study_dir, bool reduce_again = false);

// A job's share of the study's ETA: its estimated particle-steps (estimateJobWork), and how far
// it was when this runner first saw it and is now (0..1; done, failed or skipped: 1).
struct JobShare {
  double weight = 0, first = 0, now = 0;
};
// Whether a job's progress.json was written by the job process `pid`. A resumed job's folder
// still holds the last report of the process before it, which is ahead of the checkpoint the
// job resumes from: taken as where the job started, it would hide its progress from the ETA.
bool progressIsFrom(const nlohmann::json& progress, long pid);

// The weighted share of the work that was left when this runner started that it has done since
// (0..1; 1 when none was left).
double shareDone(const std::vector<JobShare>& jobs);

// Seconds left, from the rate at which the share done grew over the last `window` seconds (over
// the whole run until then). A pause (a suspended allocation, jobs stopped by hand) leaves the
// estimate once it is a window behind, instead of inflating it for the rest of the study.
class EtaEstimate {
 public:
  explicit EtaEstimate(double window_s = 600) : rate_(window_s) {}
  // The share done `t` seconds after the runner started; returns the seconds left, negative
  // (unknown) while under 1 % is done or nothing moved in the window.
  double update(double t, double share_done);

 private:
  WindowedRate rate_;  // of the share done, from (0, 0)
};

// How the jobs' OpenMP threads wait at a barrier, as an environment variable for them, where
// the user set neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT (user_set) and a job has a team to
// wait in (threads > 1). Jobs x threads beyond the cores: OMP_WAIT_POLICY=PASSIVE, sleep at once
// (a thread spinning at a barrier takes a core from another job's work). Otherwise
// GOMP_SPINCOUNT=10000, a short spin, then sleep: on idle cores as fast as libgomp's default
// spin (300,000), which collapses when other work takes a core mid-study (2 threads, the bench's
// 10k bed, one busy process beside it: 1.0e6 particle-steps/s against 4.2-4.7e7; alone 5.3-5.7e7
// against 5.4-6.0e7; PASSIVE 2.6-3.1e7 either way; tests/bench/RESULTS.md).
struct WaitSetting {
  std::string name, value;
};
std::optional<WaitSetting> jobWaitSetting(int jobs, int threads, int cores, bool user_set);

// Cores at work between two readings of /proc/stat's first ("cpu ...") line, of a machine of
// `cores`: the share of the time not idle (nor waiting on I/O), rounded; 0 when unreadable.
// Other users' work, or another runner's jobs, which the default of filling the machine does
// not see. (The load average would lag: just after a build it still counts the compilers.)
int busyCores(const std::string& cpu_before, const std::string& cpu_after, int cores);

// A run's name on the progress line: "run " and its id's first 6 characters, then its value of
// each axis in `varying` (those with more than one value among the runs being run), the
// environment bare, the seed as "s2", others by the last part of their name ("confining_kPa=20").
// The full label, every axis, stays for the log.
std::string progressLabel(const RunSpec& run, const std::vector<std::string>& varying);

// Whether a run matches an --only filter.
bool matchesFilter(const RunSpec& run, const std::string& filter);

}  // namespace regolith::studies
