#pragma once
// The `adit` subcommands. Each add*Command registers one subcommand on the CLI11 app;
// its callback runs the engine step and reports bad input by throwing core::Error, which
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

void addInfoCommand(CLI::App& app, Streams io);
void addConvertCommand(CLI::App& app, Streams io);
void addExportCommand(CLI::App& app, Streams io);
void addSimulateCommand(CLI::App& app, Streams io);
void addEvalCommand(CLI::App& app, Streams io);
void addSlamCommand(CLI::App& app, Streams io);
void addGridCommand(CLI::App& app, Streams io);
void addMapcheckCommand(CLI::App& app, Streams io);
void addLocalizeCommand(CLI::App& app, Streams io);
void addCorrectCommand(CLI::App& app, Streams io);
void addMergeCommand(CLI::App& app, Streams io);

/// Parses and runs. Exit codes: 0 ok, 1 bad input, 2 usage error.
int runCli(int argc, const char* const* argv, Streams io);

}  // namespace adit::cli
