#pragma once
// The `adit` subcommands. The engine steps (simulate, slam, correct, grid, mapcheck,
// localize, merge, eval) are built from the step registry (step_command.hpp), with a
// command's own extras in cmd_<step>.cpp; the tools (info, convert, export) and `adit
// project` are written here. A command reports bad input by throwing core::Error, which
// runCli turns into a message on stderr and exit code 1.

#include <iosfwd>

namespace CLI {
class App;
}

namespace adit::cli {

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

/// Thrown by a command that has printed its own message: runCli returns `code`.
struct CliExit {
  int code = 1;
};

void addInfoCommand(CLI::App& app, Streams io);
void addConvertCommand(CLI::App& app, Streams io);
void addExportCommand(CLI::App& app, Streams io);
void addProjectCommand(CLI::App& app, Streams io);
void addReviewCommand(CLI::App& app, Streams io);
void addZonesCommand(CLI::App& app, Streams io);
void addBundleCommand(CLI::App& app, Streams io);
void addKeysCommand(CLI::App& app, Streams io);
/// `adit pipeline` and `adit report`.
void addPipelineCommand(CLI::App& app, Streams io);
/// `adit bench`: the benchmark programs' table.
void addBenchCommand(CLI::App& app, Streams io);
/// Every registered step, with the extras of simulate (--cache) and merge (history).
void addStepCommands(CLI::App& app, Streams io);

/// Parses and runs. Exit codes: 0 ok, 1 bad input, 2 usage error, 3 internal error.
int runCli(int argc, const char* const* argv, Streams io);

}  // namespace adit::cli
