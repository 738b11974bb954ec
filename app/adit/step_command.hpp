#pragma once
// `adit <step>` and `adit run STEP`, built from the step registry: every input becomes a
// positional argument or a --name option, every ParamOption a flag, and each step gets
// --params, --set KEY=VALUE, --print-params, --out DIR and --project DIR [--map-id ID].
// With --project the run is recorded in the project (runs/<id>-<step>/, hashes, map
// versions); without it the step writes into --out as a plain folder.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/adit/commands.hpp"
#include "engine/project/step.hpp"

namespace CLI {
class App;
}

namespace adit::cli {

/// What a command line asks of a step, collected before it runs.
struct StepRequest {
  std::string params_file;               ///< --params (or the positional scenario)
  std::vector<std::string> sets;         ///< --set KEY=VALUE, in order
  std::vector<std::string> input_pairs;  ///< adit run's --input NAME=VALUE
  std::map<std::string, std::string> inputs;
  std::map<std::string, std::string> option_values;  ///< flag -> value given
  std::vector<std::string> flags_given;              ///< fixed-value flags that were set
  std::string out, project, map_id;
  bool print_params = false;
};

/// A command's own extras (simulate's --cache, merge's history actions): `add` adds
/// options to the subcommand; `handle` runs before the step and returns true when it
/// did the whole job.
struct StepCommandExtras {
  std::function<void(CLI::App& cmd)> add;
  std::function<bool(const StepRequest& request, Streams io)> handle;
};

void addStepCommand(CLI::App& app, const project::Step& step, Streams io, const StepCommandExtras& extras = {});

/// `adit run STEP --input NAME=VALUE ... [--set KEY=VALUE ...] [--params FILE] --out DIR | --project DIR`.
void addRunCommand(CLI::App& app, Streams io);

/// The step's parameters as the request sets them (defaults, file, flags, --set).
std::unique_ptr<project::StepParams> paramsOf(const project::Step& step, const StepRequest& request);

/// Runs the step as requested, printing its summary; throws CliExit with the exit code
/// when it did not succeed (after printing the message).
void runRequest(const project::Step& step, const StepRequest& request, Streams io);

}  // namespace adit::cli
