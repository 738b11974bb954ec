// adit-studio: the Qt + VTK workstation. `adit-studio [FILE...]` opens logs, maps, clouds,
// trajectories, scenarios, run folders or a project; with --screenshot OUT.png it renders
// them, writes the window to OUT.png and exits (exit code 1 if a file could not be opened).
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "adit_version.hpp"
#include "app/studio/screenshot.hpp"

namespace {

struct Options {
  QCommandLineOption shot{"screenshot", "Render the files, write the window to OUT.png and exit.", "OUT.png"};
  QCommandLineOption view{"view", "View to show: 3d or grid (default: the one the files fill).", "3d|grid"};
  QCommandLineOption size{"size", "Window size for --screenshot (default 1280x800).", "WxH", "1280x800"};
  QCommandLineOption page{"page",
                          "Page to show instead of a view: results, plots or replay (of a project's run: the "
                          "newest with results, or the newest localize run for replay, unless --run); review, zones "
                          "or bundle (of a map version, --map); merge (of the newest merge run, unless --run).",
                          "results|plots|replay|review|zones|merge|bundle"};
  QCommandLineOption run{"run", "With --page: the run of the project to show (its id, e.g. 0005).", "ID"};
  QCommandLineOption map{"map",
                         "With --page review, zones or bundle: the map version, MAP or MAP@VERSION (default: the "
                         "first grid map's current version).",
                         "MAP@VERSION"};
  QCommandLineOption time{
      "time", "With --page replay: the time to show, seconds since the first scan (default: halfway).", "SECONDS"};
};

void describe(QCommandLineParser& parser, const Options& o) {
  parser.setApplicationDescription("Adit Studio: commissioning and mapping workstation for underground mines");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("FILE",
                               "Logs (.bag), maps (.yaml), clouds (.pcd/.ply), trajectories, scenarios, "
                               "run folders or a project to open",
                               "[FILE...]");
  parser.addOptions({o.shot, o.view, o.size, o.page, o.run, o.map, o.time});
}

void name(QCoreApplication&) {
  QCoreApplication::setApplicationName("adit-studio");
  QCoreApplication::setOrganizationName("Adit");
  QCoreApplication::setApplicationVersion(ADIT_VERSION_STRING);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o;
  // --help and --version need no display.
  if (std::any_of(argv + 1, argv + argc, [](const char* a) {
        return !std::strcmp(a, "--help") || !std::strcmp(a, "-h") || !std::strcmp(a, "--help-all") ||
               !std::strcmp(a, "--version") || !std::strcmp(a, "-v");
      })) {
    QCoreApplication core(argc, argv);
    name(core);
    QCommandLineParser parser;
    describe(parser, o);
    parser.process(core);  // prints and exits
    return 0;
  }
  // VTK's view needs its OpenGL format before the application exists (docs/building.md).
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  name(app);
  QApplication::setDesktopFileName("adit-studio");
  QCommandLineParser parser;
  describe(parser, o);
  parser.process(app);

  adit::studio::LaunchOptions options;
  options.files = parser.positionalArguments();
  options.screenshot = parser.value(o.shot);
  options.view = parser.value(o.view);
  options.size = parser.value(o.size);
  options.page = parser.value(o.page);
  options.run = parser.value(o.run);
  options.map = parser.value(o.map);
  QString error;
  if (parser.isSet(o.time)) {
    bool ok = false;
    options.time = parser.value(o.time).toDouble(&ok);
    if (!ok || options.time < 0) {
      std::fprintf(stderr, "adit-studio: --time must be seconds (0 or more), not '%s'\n",
                   qPrintable(parser.value(o.time)));
      return 2;
    }
  }
  if (!adit::studio::validate(options, &error)) {
    std::fprintf(stderr, "adit-studio: %s\n", qPrintable(error));
    return 2;
  }
  return adit::studio::launch(app, options);
}
