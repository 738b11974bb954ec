#include "app/studio/screenshot.hpp"

#include <QElapsedTimer>
#include <QImage>
#include <QRegularExpression>
#include <cstdio>

#include "app/studio/main_window.hpp"
#include "app/studio/replay_page.hpp"
#include "app/studio/results_page.hpp"
#include "engine/report/run_results.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"

namespace adit::studio {
namespace {

QSize parseSize(const QString& s) {
  const auto m = QRegularExpression(R"(^(\d+)x(\d+)$)").match(s);
  return m.hasMatch() ? QSize(m.captured(1).toInt(), m.captured(2).toInt()) : QSize();
}

void settle(int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
}

/// The whole window as a PNG: 0 when written and everything opened, 1 otherwise.
int saveWindow(MainWindow& w, const QString& path, bool openedAll) {
  const QImage img = w.grab().toImage();
  if (img.isNull() || !img.save(path)) {
    std::fprintf(stderr, "adit-studio: %s: cannot be written\n", qPrintable(path));
    return 1;
  }
  std::printf("%s\n", qPrintable(path));
  return openedAll ? 0 : 1;
}

}  // namespace

bool validate(const LaunchOptions& o, QString* error) {
  if (!o.view.isEmpty() && o.view != "3d" && o.view != "grid") {
    *error = QString("--view must be 3d or grid, not '%1'").arg(o.view);
    return false;
  }
  const QSize s = parseSize(o.size);
  if (!s.isValid() || s.width() < 320 || s.height() < 240 || s.width() > 8192 || s.height() > 8192) {
    *error = QString("--size must be WxH between 320x240 and 8192x8192, not '%1'").arg(o.size);
    return false;
  }
  if (!o.view.isEmpty() && o.screenshot.isEmpty()) {
    *error = "--view needs --screenshot";
    return false;
  }
  const QStringList pages = {"results", "plots", "replay", "review", "zones", "merge", "bundle"};
  if (!o.page.isEmpty() && !pages.contains(o.page)) {
    *error = QString("--page must be %1, not '%2'").arg(pages.join(", "), o.page);
    return false;
  }
  if (!o.map.isEmpty() && o.page != "review" && o.page != "zones" && o.page != "bundle") {
    *error = "--map needs --page review, zones or bundle";
    return false;
  }
  if (!o.page.isEmpty() && !o.view.isEmpty()) {
    *error = "--page and --view exclude each other";
    return false;
  }
  if (!o.run.isEmpty() && o.page.isEmpty()) {
    *error = "--run needs --page";
    return false;
  }
  if (o.time >= 0 && o.page != "replay") {
    *error = "--time needs --page replay";
    return false;
  }
  return true;
}

bool showPage(MainWindow& w, const LaunchOptions& o, QString* error) {
  const QString& page = o.page;
  const QString& runId = o.run;
  const double time = o.time;
  if (page.isEmpty()) return true;
  const project::Project* p = w.project();
  if (!p) {
    *error = QString("--page %1 needs a project on the command line").arg(page);
    return false;
  }
  if (page == "review" || page == "zones" || page == "merge" || page == "bundle")
    return w.showWorkflowPage(page, page == "merge" ? runId : o.map, error);
  const project::RunRecord* chosen = nullptr;
  if (!runId.isEmpty()) {
    chosen = p->run(runId.toStdString());
    if (!chosen) {
      *error = QString("the project has no run %1").arg(runId);
      return false;
    }
  } else {
    const bool replay = page == "replay";
    for (auto it = p->runs().rbegin(); it != p->runs().rend() && !chosen; ++it)
      if (it->status == project::RunStatus::Succeeded && !report::resultsSection(it->step).empty() &&
          (!replay || it->step == "localize"))
        chosen = &*it;
    if (!chosen) {
      *error = replay ? "the project has no successful localize run" : "the project has no run with results";
      return false;
    }
  }
  // As selecting the run in the project tree does: its results, plots and replay.
  w.showRunResults(QString::fromStdString(chosen->id));
  if (page == "replay") {
    ReplayPage* r = w.replayPage();
    if (!r->hasRun()) {
      *error = QString("run %1 cannot be replayed: %2").arg(QString::fromStdString(chosen->id), r->statusText());
      return false;
    }
    // By default halfway: the particles have converged and the paths are half drawn.
    r->setTime(time >= 0 ? time : 0.5 * r->duration());
    w.showView(MainWindow::View::Replay);
    return true;
  }
  w.showView(page == "plots" ? MainWindow::View::Plots : MainWindow::View::Results);
  return true;
}

int writeScreenshot(MainWindow& w, const LaunchOptions& o, bool openedAll) {
  if (!w.waitForJobs(30 * 60 * 1000)) {
    std::fprintf(stderr, "adit-studio: loading did not finish within 30 minutes\n");
    return 1;
  }
  openedAll = openedAll && w.errorCount() == 0;
  if (!o.page.isEmpty()) {
    QString error;
    if (!showPage(w, o, &error)) {
      std::fprintf(stderr, "adit-studio: %s\n", qPrintable(error));
      return 1;
    }
    settle(300);
    return saveWindow(w, o.screenshot, openedAll);
  }
  // By default the view the files fill: clouds -> 3D, else a map -> grid, else 3D.
  const bool grid =
      o.view == "grid" || (o.view.isEmpty() && w.cloudView()->visiblePoints() == 0 && w.gridView()->hasMap());
  w.showView(grid                                           ? MainWindow::View::Grid
             : w.cloudView()->isEmpty() && o.view.isEmpty() ? w.currentView()
                                                            : MainWindow::View::Cloud);
  settle(300);
  if (w.currentView() == MainWindow::View::Grid) w.gridView()->fitToWindow();
  if (w.currentView() == MainWindow::View::Cloud) w.cloudView()->setCamera(widgets::CloudView::Camera::Free);
  w.cloudView()->render();
  settle(200);
  return saveWindow(w, o.screenshot, openedAll);
}

int launch(QApplication& app, const LaunchOptions& o) {
  widgets::initResources();
  app.setStyleSheet(widgets::styleSheet());
  const bool shot = !o.screenshot.isEmpty();
  MainWindow w(MainWindow::Options{!shot, !shot});
  if (shot) w.resize(parseSize(o.size));
  w.show();
  const bool opened = w.openPaths(o.files);
  if (shot) return writeScreenshot(w, o, opened);
  QString error;
  if (!showPage(w, o, &error)) std::fprintf(stderr, "adit-studio: %s\n", qPrintable(error));
  return app.exec();
}

}  // namespace adit::studio
