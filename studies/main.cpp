// The `regolith` command line.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "bench.hpp"
#include "build_info.hpp"
#include "expand.hpp"
#include "manifest.hpp"

int main(int argc, char** argv) {
  using namespace regolith;
  spdlog::set_default_logger(spdlog::stderr_color_mt("regolith"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");

  CLI::App app{"regolith: 2D DEM studies of soil-tool interaction under extraterrestrial conditions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    const auto& b = buildInfo();
    return fmt::format("regolith {} ({}{}) {} {}", b.version, b.git_commit, b.git_dirty ? ", dirty" : "",
                       b.compiler, b.flags);
  });

  BenchOptions bench;
  auto* cmd_bench = app.add_subcommand("bench", "Time the benchmark workload on a bed (../shared/bench)");
  cmd_bench->add_option("--bed", bench.bed, "bed CSV (id,x,y,radius)")->required()->check(CLI::ExistingFile);
  cmd_bench->add_option("--steps", bench.steps, "time steps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--threads", bench.threads, "OpenMP threads")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--environment", bench.environment, "terrestrial | lunar")
      ->capture_default_str()->check(CLI::IsMember({"terrestrial", "lunar"}));
  cmd_bench->add_option("--dt", bench.dt, "time step, s")->capture_default_str()->check(CLI::PositiveNumber);
  cmd_bench->add_option("--skin", bench.skin, "Verlet skin, m (default 0.1 r_min)")->check(CLI::NonNegativeNumber);
  cmd_bench->add_option("--sort-interval", bench.sort_interval, "steps between spatial re-sorts (0: never)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);

  std::string expand_manifest;
  auto* cmd_expand = app.add_subcommand("expand", "Print a manifest's run table and work estimate; run nothing");
  cmd_expand->add_option("MANIFEST", expand_manifest, "manifest (TOML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*cmd_bench) return runBench(bench);
    if (*cmd_expand) return runExpand(expand_manifest);
  } catch (const ManifestError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
