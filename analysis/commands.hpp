#pragma once
// The analysis subcommands of `regolith` (render, figures, report, excavator, ladder, peer-report, and
// diff, the gate CI compares summary tables with), kept here so
// cli/main.cpp only registers them and dispatches.
#include <memory>

namespace CLI {
class App;
}

namespace regolith::analysis {

struct AnalysisCommands;

// Adds the subcommands to `app`; the returned object holds their parsed options.
std::shared_ptr<AnalysisCommands> addAnalysisCommands(CLI::App& app);

// Runs the analysis subcommand that was given; -1 when none of them was.
int runAnalysisCommand(const AnalysisCommands& commands);

}  // namespace regolith::analysis
