#pragma once
// What adit-studio does with its command line: open the files in the main window and
// either run interactively, or (--screenshot) wait for every loading job, show the chosen
// view, render, write the whole window to a PNG and return.

#include <QApplication>
#include <QStringList>

namespace adit::studio {

class MainWindow;

struct LaunchOptions {
  QStringList files;
  QString screenshot;  ///< "" = interactive
  QString view;        ///< "", "3d", "grid"
  QString page;        ///< "", "results", "plots", "replay", "review", "zones", "merge", "bundle"
  QString run;         ///< with a run's page: the project's run ("" for the newest with results)
  QString map;         ///< with review, zones, bundle: MAP[@VERSION] ("" for the first map's current version)
  double time = -1;    ///< with the replay page: the time shown [s] (< 0: halfway)
  QString size = "1280x800";
};

/// Checks --view, --page, --run and --size; false and *error for bad values.
bool validate(const LaunchOptions& o, QString* error);
/// Shows a page (LaunchOptions::page) of the opened project; false and *error when it cannot.
/// `time`: the replay page's time [s] (< 0: halfway).
bool showPage(MainWindow& w, const LaunchOptions& o, QString* error);
/// Runs the application; returns the exit code.
int launch(QApplication& app, const LaunchOptions& o);
/// --screenshot on an open window: waits for jobs, renders, writes `out`. 0 if written
/// and every file opened, 1 otherwise.
int writeScreenshot(MainWindow& w, const LaunchOptions& o, bool openedAll);

}  // namespace adit::studio
