// The `regolith` command line.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "studies/bench.hpp"
#include "analysis/commands.hpp"  // analysis/: render, figures, report, excavator
#include "core/build_info.hpp"
#include "studies/expand.hpp"
#include "studies/manifest.hpp"
#include "studies/parameters.hpp"
#include "studies/peer.hpp"
#include "tables/run_filter.hpp"
#include "studies/runner.hpp"
#include "studies/slurm.hpp"
#include "studies/study.hpp"
#include "tables/table_diff.hpp"

int main(int argc, char** argv) {
  using namespace regolith;
  spdlog::set_default_logger(spdlog::stderr_color_mt("regolith"));
  spdlog::set_pattern(kConsoleLogPattern);

  CLI::App app{"regolith: 2D DEM studies of soil-tool interaction under extraterrestrial conditions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    const auto& b = buildInfo();
    return fmt::format("regolith {} ({}{}) {} {}, engine fingerprint {}", b.version, b.git_commit,
                       b.git_dirty ? ", dirty" : "", b.compiler, b.flags, thisEngine());
  });

  BenchOptions bench;
  auto* cmd_bench = app.add_subcommand("bench", "Time the benchmark workload on a generated bed (--generate N) or a bed file");
  auto* bed_opt = cmd_bench->add_option("--bed", bench.bed, "bed CSV (id,x,y,radius) in a bin 0.5 m wide")
                      ->check(CLI::ExistingFile);
  auto* gen_opt = cmd_bench->add_option("--generate", bench.generate,
                                        "a bed the project makes: about N disks (deposited once, cached)")
                      ->check(CLI::Range(std::int64_t{100}, std::int64_t{100000000}))
                      ->excludes(bed_opt);
  cmd_bench->add_option("--seed", bench.seed, "seed of the generated bed")->capture_default_str()->needs(gen_opt);
  cmd_bench->add_option("--bed-cache", bench.bed_cache, "folder of cached generated beds")->capture_default_str();
  cmd_bench->add_option("--width", bench.width, "bin width of a --bed file, m")->capture_default_str()->needs(bed_opt)
      ->check(CLI::PositiveNumber);
  cmd_bench->add_option("--save-bed", bench.save_bed, "also write the bed benchmarked to this CSV");
  cmd_bench->add_option("--steps", bench.steps, "time steps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--threads", bench.threads, "OpenMP threads")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--environment", bench.environment, "terrestrial | lunar")
      ->capture_default_str()->check(CLI::IsMember({"terrestrial", "lunar"}));
  cmd_bench->add_option("--kernel", bench.kernel, "disk-disk kernel: simd | scalar (the reference, same bits)")
      ->capture_default_str()->check(CLI::IsMember({"simd", "scalar"}));
  cmd_bench->add_option("--simd-target", bench.simd_target,
                        "instruction set of the SIMD kernel (AVX2, AVX3, ...; default: the best this machine runs)");
  cmd_bench->add_option("--dt", bench.dt, "time step, s")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--skin", bench.skin, "Verlet skin, m (default 0.1 r_min)")->check(CLI::NonNegativeNumber);
  cmd_bench->add_option("--sort-interval", bench.sort_interval, "steps between spatial re-sorts (0: never)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);

  std::string expand_manifest;
  auto* cmd_expand = app.add_subcommand("expand", "Print a manifest's run table and work estimate; run nothing");
  cmd_expand->add_option("MANIFEST", expand_manifest, "manifest (TOML)")->required();

  RunOptions run;
  auto* cmd_run = app.add_subcommand("run", "Run a study: every run of a manifest, resuming what is unfinished");
  cmd_run->footer("Exit status: 0 every selected run done; 1 a job failed; 2 a bad manifest; 4 runs that another "
                  "runner holds are not done yet; 130 stopped (running jobs checkpointed)");
  cmd_run->add_option("MANIFEST", run.manifest, "manifest (TOML)")->required();
  cmd_run->add_option("--out", run.out, "output folder; the study goes to OUT/<study name>")->capture_default_str();
  cmd_run->add_option("--jobs", run.jobs, "runs at once (default: fill the machine)")->check(CLI::PositiveNumber);
  cmd_run->add_option("--threads", run.threads, "threads per run (default: cores / jobs)")->check(CLI::PositiveNumber);
  cmd_run->add_option("--only", run.only, "comma-separated filter: run-id prefixes or axis=value (gravity=1,environment=lunar)");
  cmd_run->add_option("--reuse", run.reuse,
                      "another study's folder (repeatable): its finished runs with this study's run ids are copied in, not run again")
      ->check(CLI::ExistingDirectory);

  std::string job_study, job_name;
  int job_threads = 1;
  auto* cmd_job = app.add_subcommand("_job", "(internal) execute one job of a study in this process");
  cmd_job->group("");
  cmd_job->add_option("STUDY_DIR", job_study)->required();
  cmd_job->add_option("JOB", job_name)->required();
  cmd_job->add_option("--threads", job_threads);

  std::string status_dir;
  auto* cmd_status = app.add_subcommand("status", "Show done / running / pending / failed runs of a study folder");
  cmd_status->add_option("DIR", status_dir, "study folder (OUT/<study name>)")->required()->check(CLI::ExistingDirectory);

  std::string summarize_dir;
  auto* cmd_summarize = app.add_subcommand("summarize", "Write a study's tables (summary.csv, ...) from its finished runs");
  cmd_summarize->add_option("DIR", summarize_dir, "study folder")->required()->check(CLI::ExistingDirectory);

  std::string diff_ref, diff_cand;
  DiffOptions diff;
  auto* cmd_diff = app.add_subcommand("diff", "Compare two summary tables within tolerances (exit 1 on differences)");
  cmd_diff->add_option("REFERENCE", diff_ref, "reference CSV")->required();
  cmd_diff->add_option("CANDIDATE", diff_cand, "candidate CSV")->required();
  cmd_diff->add_option("--rtol", diff.rtol, "relative tolerance")->capture_default_str();
  cmd_diff->add_option("--atol", diff.atol, "absolute tolerance")->capture_default_str();
  cmd_diff->add_option("--columns", diff.columns, "compare only these columns")->delimiter(',');

  auto* cmd_params = app.add_subcommand("parameters", "Print every manifest parameter as a Markdown table");

  SubmitOptions submit;
  bool submit_slurm = false;
  auto* cmd_submit = app.add_subcommand("submit", "Submit a study to a cluster scheduler (Slurm job arrays)");
  cmd_submit->add_option("MANIFEST", submit.manifest, "study manifest (TOML)")->required()->check(CLI::ExistingFile);
  cmd_submit->add_flag("--slurm", submit_slurm, "submit to Slurm with sbatch (the one scheduler supported)")->required();
  cmd_submit->add_option("--out", submit.out, "output root on a file system every node shares")->capture_default_str();
  cmd_submit->add_option("--partition", submit.partition, "Slurm partition");
  cmd_submit->add_option("--time", submit.time, "time limit per task, HH:MM:SS (a task stopped at it resumes when resubmitted)");
  cmd_submit->add_option("--cpus-per-run", submit.cpus_per_run, "cores (OpenMP threads) per task")->capture_default_str();
  cmd_submit->add_option("--max-parallel", submit.max_parallel, "at most this many tasks of an array at once (%K)");
  cmd_submit->add_option("--account", submit.account, "Slurm account");
  cmd_submit->add_flag("--dry-run", submit.dry_run, "print the run table and the scripts; submit nothing");

  std::string peer_run, peer_ground, peer_out;
  std::vector<std::string> peer_set;
  int peer_threads = 1;
  auto* cmd_peer = app.add_subcommand("peer", "The cutting test handed to LAMMPS and back (docs/peer-cutting.md)");
  cmd_peer->require_subcommand(1);
  auto* cmd_peer_export = cmd_peer->add_subcommand(
      "export", "Write a cutting run's starting ground (LAMMPS data file) and set-up (LAMMPS variables) to --out");
  auto* cmd_peer_cut = cmd_peer->add_subcommand(
      "cut", "regolith's cut of a run on a ground given as a LAMMPS data file, parameters overridden with --set");
  for (auto* c : {cmd_peer_export, cmd_peer_cut}) {
    c->add_option("RUN_DIR", peer_run, "a cutting run's folder (STUDY/RUN_ID) with its run.json")->required()
        ->check(CLI::ExistingDirectory);
    c->add_option("--ground", peer_ground, "LAMMPS data file standing in for the run's consolidated ground")
        ->check(CLI::ExistingFile);
    c->add_option("--out", peer_out, "output folder")->required();
  }
  std::string peer_series;
  auto* cmd_peer_series = cmd_peer->add_subcommand(
      "lammps-series", "Read LAMMPS's series of a run's cut (tests/peer/in.cutting) as ours: --out gets series.csv, result.json");
  cmd_peer_series->add_option("RUN_DIR", peer_run, "the cutting run the LAMMPS cut reproduces")->required()
      ->check(CLI::ExistingDirectory);
  cmd_peer_series->add_option("SERIES", peer_series, "LAMMPS's series CSV")->required()->check(CLI::ExistingFile);
  cmd_peer_series->add_option("--out", peer_out, "output folder")->required();
  for (auto* c : {cmd_peer_export, cmd_peer_cut})
    c->add_option("--set", peer_set, "key=value parameter override (repeatable), e.g. material.lever_arm=\"contact_point\"");
  cmd_peer_cut->add_option("--threads", peer_threads, "OpenMP threads")->capture_default_str()->check(CLI::PositiveNumber);

  auto analysis = addAnalysisCommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*cmd_bench) return runBench(bench);
    if (const int rc = runAnalysisCommand(*analysis); rc >= 0) return rc;
    if (*cmd_expand) return runExpand(expand_manifest);
    if (*cmd_run) return runStudy(run);
    if (*cmd_job) return runJob(job_study, job_name, job_threads);
    if (*cmd_status) return studyStatus(status_dir);
    if (*cmd_summarize) return summarizeStudy(summarize_dir);
    if (*cmd_diff) return runDiff(diff_ref, diff_cand, diff);
    if (*cmd_submit) return submitStudy(submit);
    const auto peerOverrides = [&] {
      ParamSet overrides;
      for (const auto& a : peer_set) overrides.insert(parseParameterAssignment(a, "--set"));
      return overrides;
    };
    if (*cmd_peer_export) {
      exportCutForLammps(loadCuttingRun(peer_run), peer_ground, peerOverrides(), peer_out);
      return 0;
    }
    if (*cmd_peer_series) {
      importLammpsSeries(loadCuttingRun(peer_run), peer_series, peer_out);
      return 0;
    }
    if (*cmd_peer_cut) {
      runPeerCut(loadCuttingRun(peer_run), peer_ground, peerOverrides(), peer_out, peer_threads);
      return 0;
    }
    if (*cmd_params) {
      fmt::print("{}", parameterTableMarkdown());
      return 0;
    }
  } catch (const ManifestError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const OnlyFilterError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
