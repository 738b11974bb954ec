#include <CLI/CLI.hpp>
#include <iostream>

#include "adit_version.hpp"
#include "app/adit/commands.hpp"
#include "engine/core/error.hpp"

namespace adit::cli {

int runCli(int argc, const char* const* argv, Streams io) {
  CLI::App app{"Adit: commissioning and mapping workstation for autonomous vehicles in underground mines", "adit"};
  app.set_version_flag("--version", std::string("adit ") + ADIT_VERSION_STRING);
  app.require_subcommand(1);
  addInfoCommand(app, io);
  addConvertCommand(app, io);
  addExportCommand(app, io);
  addSimulateCommand(app, io);
  addEvalCommand(app, io);
  addSlamCommand(app, io);
  addGridCommand(app, io);
  addMapcheckCommand(app, io);
  addLocalizeCommand(app, io);
  addCorrectCommand(app, io);
  addMergeCommand(app, io);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    app.exit(e, io.out, io.err);
    return 0;
  } catch (const CLI::ParseError& e) {
    app.exit(e, io.out, io.err);
    return 2;
  } catch (const core::Error& e) {
    io.err << "adit: error: " << e.what() << "\n";
    return 1;
  } catch (const core::Cancelled&) {
    io.err << "adit: cancelled\n";
    return 1;
  } catch (const std::exception& e) {
    // Anything else is a bug in Adit, not in the user's input: say so plainly.
    io.err << "adit: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

}  // namespace adit::cli
