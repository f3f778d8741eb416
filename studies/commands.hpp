#pragma once
// The runner's subcommands of `regolith` (bench, expand, run, status, summarize, parameters,
// submit, peer, and the internal _job), kept here so cli/main.cpp only registers them and
// dispatches, as it does analysis's.
#include <memory>

namespace CLI {
class App;
}

namespace regolith::studies {

struct StudyCommands;

// Adds the subcommands to `app`; the returned object holds their parsed options.
std::shared_ptr<StudyCommands> addStudyCommands(CLI::App& app);

// Runs the runner's subcommand that was given; -1 when none of them was.
int runStudyCommand(const StudyCommands& commands);

}  // namespace regolith::studies
