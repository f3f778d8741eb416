// The `regolith` command line: each part registers its own subcommands (studies/commands.hpp,
// analysis/commands.hpp); here they are parsed, dispatched and their errors turned into exit codes.
#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "analysis/commands.hpp"
#include "core/build_info.hpp"
#include "studies/commands.hpp"
#include "studies/manifest.hpp"
#include "studies/runner.hpp"
#include "studies/study.hpp"
#include "tables/run_filter.hpp"

int main(int argc, char** argv) {
  using namespace regolith;
  spdlog::set_default_logger(spdlog::stderr_color_mt("regolith"));
  spdlog::set_pattern(studies::kConsoleLogPattern);

  CLI::App app{"regolith: 2D DEM studies of soil-tool interaction under extraterrestrial conditions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    const auto& b = core::buildInfo();
    return fmt::format("regolith {} ({}{}) {} {}, engine fingerprint {}", b.version, b.git_commit,
                       b.git_dirty ? ", dirty" : "", b.compiler, b.flags, studies::thisEngine());
  });
  const auto study_commands = studies::addStudyCommands(app);
  const auto analysis_commands = analysis::addAnalysisCommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (const int rc = studies::runStudyCommand(*study_commands); rc >= 0) return rc;
    if (const int rc = analysis::runAnalysisCommand(*analysis_commands); rc >= 0) return rc;
  } catch (const studies::ManifestError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const tables::OnlyFilterError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
