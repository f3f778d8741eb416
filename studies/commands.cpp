#include "studies/commands.hpp"

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "studies/bench.hpp"
#include "studies/expand.hpp"
#include "studies/parameters.hpp"
#include "studies/peer.hpp"
#include "studies/runner.hpp"
#include "studies/slurm.hpp"
#include "studies/study.hpp"

namespace regolith::studies {

struct StudyCommands {
  CLI::App *bench_cmd = nullptr, *expand = nullptr, *run_cmd = nullptr, *job = nullptr, *status = nullptr,
           *summarize = nullptr, *params = nullptr, *submit_cmd = nullptr, *peer_export = nullptr,
           *peer_cut = nullptr, *peer_series_cmd = nullptr, *peer_reduce = nullptr;
  BenchOptions bench;
  std::string expand_manifest;
  RunOptions run;
  std::string job_study, job_name;
  int job_threads = 1;
  double job_checkpoint_interval = 0;
  std::string status_dir, summarize_dir;
  bool summarize_reduce_again = false;
  SubmitOptions submit;
  bool submit_slurm = false;
  std::string peer_run, peer_ground, peer_out, peer_series;
  std::vector<std::string> peer_set;
  int peer_threads = 1;
};

std::shared_ptr<StudyCommands> addStudyCommands(CLI::App& app) {
  auto c = std::make_shared<StudyCommands>();
  c->bench_cmd = app.add_subcommand("bench", "Time the benchmark workload on a generated bed (--generate N) or a bed file");
  auto* bed_opt = c->bench_cmd->add_option("--bed", c->bench.bed, "bed CSV (id,x,y,radius) in a bin 0.5 m wide")
                      ->check(CLI::ExistingFile);
  auto* gen_opt = c->bench_cmd->add_option("--generate", c->bench.generate,
                                        "a bed the project makes: about N disks (deposited once, cached)")
                      ->check(CLI::Range(std::int64_t{100}, std::int64_t{100000000}))
                      ->excludes(bed_opt);
  c->bench_cmd->add_option("--seed", c->bench.seed, "seed of the generated bed")->capture_default_str()->needs(gen_opt);
  c->bench_cmd->add_option("--bed-cache", c->bench.bed_cache, "folder of cached generated beds")->capture_default_str();
  c->bench_cmd->add_option("--width", c->bench.width, "bin width of a --bed file, m")->capture_default_str()->needs(bed_opt)
      ->check(CLI::PositiveNumber);
  c->bench_cmd->add_option("--save-bed", c->bench.save_bed, "also write the bed benchmarked to this CSV");
  c->bench_cmd->add_option("--steps", c->bench.steps, "time steps")->capture_default_str()->check(CLI::PositiveNumber);
  c->bench_cmd->add_option("--threads", c->bench.threads, "OpenMP threads")->capture_default_str()->check(CLI::PositiveNumber);
  c->bench_cmd->add_option("--environment", c->bench.environment, "terrestrial | lunar")
      ->capture_default_str()->check(CLI::IsMember({"terrestrial", "lunar"}));
  c->bench_cmd->add_option("--kernel", c->bench.kernel, "disk-disk kernel: simd | scalar (the reference, same bits)")
      ->capture_default_str()->check(CLI::IsMember({"simd", "scalar"}));
  c->bench_cmd->add_option("--simd-target", c->bench.simd_target,
                        "instruction set of the SIMD kernel (AVX2, AVX3, ...; default: the best this machine runs)");
  c->bench_cmd->add_option("--dt", c->bench.dt, "time step, s")->capture_default_str()->check(CLI::PositiveNumber);
  c->bench_cmd->add_option("--skin", c->bench.skin, "Verlet skin, m (default 0.1 r_min)")->check(CLI::NonNegativeNumber);
  c->bench_cmd->add_option("--sort-interval", c->bench.sort_interval, "steps between spatial re-sorts (0: never)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);

  c->expand = app.add_subcommand("expand", "Print a manifest's run table and work estimate; run nothing");
  c->expand->add_option("MANIFEST", c->expand_manifest, "manifest (TOML)")->required();

  c->run_cmd = app.add_subcommand("run", "Run a study: every run of a manifest, resuming what is unfinished");
  c->run_cmd->footer("Exit status: 0 every selected run done; 1 a job failed; 2 a bad manifest; 4 runs that another "
                  "runner holds are not done yet; 130 stopped (running jobs checkpointed)");
  c->run_cmd->add_option("MANIFEST", c->run.manifest, "manifest (TOML)")->required();
  c->run_cmd->add_option("--out", c->run.out, "output folder; the study goes to OUT/<study name>")->capture_default_str();
  c->run_cmd->add_option("--jobs", c->run.jobs, "runs at once (default: fill the machine)")->check(CLI::PositiveNumber);
  c->run_cmd->add_option("--threads", c->run.threads, "threads per run (default: cores / jobs)")->check(CLI::PositiveNumber);
  c->run_cmd->add_option("--only", c->run.only, "comma-separated filter: run-id prefixes or axis=value (gravity=1,environment=lunar)");
  c->run_cmd->add_option("--reuse", c->run.reuse,
                      "another study's folder (repeatable): its finished runs with this study's run ids are copied in, not run again")
      ->check(CLI::ExistingDirectory);
  c->run_cmd->add_option("--checkpoint-interval", c->run.checkpoint_interval,
                         "wall seconds between a job's checkpoints, in place of the manifest's output.checkpoint_interval "
                         "(not part of the run ids: a run begun with another interval resumes)")
      ->check(CLI::PositiveNumber);

  c->job = app.add_subcommand("_job", "(internal) execute one job of a study in this process");
  c->job->group("");
  c->job->add_option("STUDY_DIR", c->job_study)->required();
  c->job->add_option("JOB", c->job_name)->required();
  c->job->add_option("--threads", c->job_threads);
  c->job->add_option("--checkpoint-interval", c->job_checkpoint_interval);

  c->status = app.add_subcommand("status", "Show done / running / pending / failed runs of a study folder");
  c->status->add_option("DIR", c->status_dir, "study folder (OUT/<study name>)")->required()->check(CLI::ExistingDirectory);

  c->summarize = app.add_subcommand("summarize", "Write a study's tables (summary.csv, ...) from its finished runs");
  c->summarize->add_option("DIR", c->summarize_dir, "study folder")->required()->check(CLI::ExistingDirectory);
  c->summarize->add_flag("--reduce-again", c->summarize_reduce_again,
                         "first work each finished run's reductions out again from its recorded series (after a change in how "
                         "series are read); rewrites the result.json columns that differ");

  c->params = app.add_subcommand("parameters", "Print every manifest parameter as a Markdown table");

  c->submit_cmd = app.add_subcommand("submit", "Submit a study to a cluster scheduler (Slurm job arrays)");
  c->submit_cmd->add_option("MANIFEST", c->submit.manifest, "study manifest (TOML)")->required()->check(CLI::ExistingFile);
  c->submit_cmd->add_flag("--slurm", c->submit_slurm, "submit to Slurm with sbatch (the one scheduler supported)")->required();
  c->submit_cmd->add_option("--out", c->submit.out, "output root on a file system every node shares")->capture_default_str();
  c->submit_cmd->add_option("--partition", c->submit.partition, "Slurm partition");
  c->submit_cmd->add_option("--time", c->submit.time, "time limit per task, HH:MM:SS (a task stopped at it resumes when resubmitted)");
  c->submit_cmd->add_option("--cpus-per-run", c->submit.cpus_per_run, "cores (OpenMP threads) per task")->capture_default_str();
  c->submit_cmd->add_option("--max-parallel", c->submit.max_parallel, "at most this many tasks of an array at once (%K)");
  c->submit_cmd->add_option("--account", c->submit.account, "Slurm account");
  c->submit_cmd->add_flag("--dry-run", c->submit.dry_run, "print the run table and the scripts; submit nothing");

  auto* cmd_peer = app.add_subcommand("peer", "The cutting test handed to LAMMPS and back (docs/peer-cutting.md)");
  cmd_peer->require_subcommand(1);
  c->peer_export = cmd_peer->add_subcommand(
      "export", "Write a cutting run's starting ground (LAMMPS data file) and set-up (LAMMPS variables) to --out");
  c->peer_cut = cmd_peer->add_subcommand(
      "cut", "regolith's cut of a run on a ground given as a LAMMPS data file, parameters overridden with --set");
  for (auto* sub : {c->peer_export, c->peer_cut}) {
    sub->add_option("RUN_DIR", c->peer_run, "a cutting run's folder (STUDY/RUN_ID) with its run.json")->required()
        ->check(CLI::ExistingDirectory);
    sub->add_option("--ground", c->peer_ground, "LAMMPS data file standing in for the run's consolidated ground")
        ->check(CLI::ExistingFile);
    sub->add_option("--out", c->peer_out, "output folder")->required();
  }
  c->peer_series_cmd = cmd_peer->add_subcommand(
      "lammps-series", "Read LAMMPS's series of a run's cut (tests/peer/in.cutting) as ours: --out gets series.csv, result.json");
  c->peer_series_cmd->add_option("RUN_DIR", c->peer_run, "the cutting run the LAMMPS cut reproduces")->required()
      ->check(CLI::ExistingDirectory);
  c->peer_series_cmd->add_option("SERIES", c->peer_series, "LAMMPS's series CSV")->required()->check(CLI::ExistingFile);
  c->peer_series_cmd->add_option("--out", c->peer_out, "output folder")->required();
  c->peer_reduce = cmd_peer->add_subcommand(
      "reduce-again", "Work a finished peer cut's reductions out again from its series.csv (after a change in how series are read)");
  c->peer_reduce->add_option("RUN_DIR", c->peer_run, "the cutting run the cut reproduces")->required()
      ->check(CLI::ExistingDirectory);
  c->peer_reduce->add_option("CUT_DIR", c->peer_out, "the cut's folder (series.csv, result.json; peer.json for regolith's)")
      ->required()->check(CLI::ExistingDirectory);
  for (auto* sub : {c->peer_export, c->peer_cut})
    sub->add_option("--set", c->peer_set, "key=value parameter override (repeatable), e.g. material.lever_arm=\"contact_point\"");
  c->peer_cut->add_option("--threads", c->peer_threads, "OpenMP threads")->capture_default_str()->check(CLI::PositiveNumber);
  return c;
}

int runStudyCommand(const StudyCommands& c) {
  if (*c.bench_cmd) return runBench(c.bench);
  if (*c.expand) return runExpand(c.expand_manifest);
  if (*c.run_cmd) return runStudy(c.run);
  if (*c.job) {
    setCheckpointIntervalOverride(c.job_checkpoint_interval);
    return runJob(c.job_study, c.job_name, c.job_threads);
  }
  if (*c.status) return studyStatus(c.status_dir);
  if (*c.summarize) return summarizeStudy(c.summarize_dir, c.summarize_reduce_again);
  if (*c.submit_cmd) return submitStudy(c.submit);
  const auto overrides = [&] {
    ParamSet o;
    for (const auto& a : c.peer_set) o.insert(parseParameterAssignment(a, "--set"));
    return o;
  };
  if (*c.peer_export) {
    exportCutForLammps(loadCuttingRun(c.peer_run), c.peer_ground, overrides(), c.peer_out);
    return 0;
  }
  if (*c.peer_series_cmd) {
    importLammpsSeries(loadCuttingRun(c.peer_run), c.peer_series, c.peer_out);
    return 0;
  }
  if (*c.peer_reduce) {
    const auto changed = reducePeerCutAgain(loadCuttingRun(c.peer_run), c.peer_out);
    fmt::print("{}: {}\n", c.peer_out, changed.empty() ? "reductions unchanged" : fmt::format("rewrote {}", fmt::join(changed, ", ")));
    return 0;
  }
  if (*c.peer_cut) {
    runPeerCut(loadCuttingRun(c.peer_run), c.peer_ground, overrides(), c.peer_out, c.peer_threads);
    return 0;
  }
  if (*c.params) {
    fmt::print("{}", parameterTableMarkdown());
    return 0;
  }
  return -1;
}

}  // namespace regolith::studies
