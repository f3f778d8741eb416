#pragma once
// Studies across a cluster: a manifest submitted to Slurm as job arrays, one array per stage
// (specimens, consolidated grounds, runs) chained with --dependency=afterok, then a job that
// writes the study tables. Every array task runs one job through `regolith _job`, the code
// path of a local run, on a shared file system: same outputs, ids and checkpoints.
#include <map>
#include <string>

namespace regolith::studies {

struct SubmitOptions {
  std::string manifest;
  std::string out = "runs";
  std::string partition, time, account;
  int cpus_per_run = 1;
  int max_parallel = 0;  // 0: no throttle
  bool dry_run = false;
};

// Writes OUT/<study>/slurm/*.sh and the task lists, submits them with sbatch (unless dry run),
// records the job ids in OUT/<study>/slurm/submitted.json. Only unfinished work is submitted.
int submitStudy(const SubmitOptions& options);

// Job name ("run:<id>", ...) -> Slurm state of its task ("PENDING 123_4", "RUNNING 123_4",
// "FAILED 123_4", "CANCELLED 123_4", ..., "ended 123_4" once Slurm forgot it) for a study that
// was submitted; empty otherwise.
std::map<std::string, std::string> slurmTaskStates(const std::string& study_dir);

}  // namespace regolith::studies
