#include <CLI/CLI.hpp>
#include <iostream>

#include "app/adit/commands.hpp"
#include "app/adit/step_command.hpp"
#include "engine/core/outcome.hpp"
#include "engine/core/report_header.hpp"

namespace adit::cli {

int runCli(int argc, const char* const* argv, Streams io) {
  CLI::App app{"Adit: commissioning and mapping workstation for autonomous vehicles in underground mines", "adit"};
  app.set_version_flag("--version", core::toolVersion());
  app.require_subcommand(1);
  addInfoCommand(app, io);
  addConvertCommand(app, io);
  addExportCommand(app, io);
  addStepCommands(app, io);
  addRunCommand(app, io);
  addProjectCommand(app, io);
  addReviewCommand(app, io);
  addZonesCommand(app, io);
  addBundleCommand(app, io);
  addKeysCommand(app, io);
  addPipelineCommand(app, io);
  addBenchCommand(app, io);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    app.exit(e, io.out, io.err);
    return 0;
  } catch (const CLI::ParseError& e) {
    app.exit(e, io.out, io.err);
    return 2;
  } catch (const CliExit& e) {
    return e.code;
  } catch (...) {
    // core::Error is bad input, core::Cancelled a cancel, anything else a bug in Adit.
    const core::Outcome o = core::outcomeOf(std::current_exception());
    io.err << "adit: " << (o.kind == core::OutcomeKind::Failed ? "error: " : "") << o.message << "\n";
    return core::exitCodeOf(o.kind);
  }
  return 0;
}

}  // namespace adit::cli
