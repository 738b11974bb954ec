// Every registered engine step as an `adit <step>` command; simulate and merge add their
// own extras (cmd_simulate.cpp, cmd_merge.cpp).
#include "app/adit/cmd_extras.hpp"
#include "app/adit/step_command.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::cli {

void addStepCommands(CLI::App& app, Streams io) {
  for (const project::Step& step : project::steps()) {
    if (!step.cli_command) continue;
    StepCommandExtras extras;
    if (step.name == "simulate") extras = simulateExtras();
    if (step.name == "merge") extras = mergeExtras();
    addStepCommand(app, step, io, extras);
  }
}

}  // namespace adit::cli
