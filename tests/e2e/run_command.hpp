#pragma once
// Runs a shell command line and captures its exit code, stdout and stderr.

#include <string>

namespace adit::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CommandResult runCommand(const std::string& commandLine);
/// Runs the built adit CLI with the given (already quoted) arguments.
CommandResult runAdit(const std::string& args);
/// Single-quotes a string for the shell.
std::string quote(const std::string& s);

}  // namespace adit::test
