#include "app/studio/main_window.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QUndoStack>
#include <cmath>
#include <cstdio>

#include "app/studio/info_page.hpp"
#include "app/studio/project_tree.hpp"
#include "app/studio/replay_page.hpp"
#include "app/studio/results_page.hpp"
#include "app/studio/run_plots.hpp"
#include "app/studio/step_page.hpp"
#include "app/studio/undo_commands.hpp"
#include "app/studio/view_frames.hpp"
#include "app/studio/welcome_page.hpp"
#include "engine/core/error.hpp"
#include "engine/project/frames.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"
#include "widgets/job_panel.hpp"
#include "widgets/log_panel.hpp"
#include "widgets/plot_view.hpp"

namespace adit::studio {
namespace {
constexpr int kMaxRecent = 8;
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

MainWindow::MainWindow(Options options)
    : options_(options),
      cloud_(new widgets::CloudView),
      grid_(new widgets::GridMapView),
      welcome_(new WelcomePage),
      results_(new ResultsPage),
      plots_(new widgets::PlotView),
      replay_(new ReplayPage),
      tabs_(new QTabWidget),
      tree_(new ProjectTree),
      properties_(new QStackedWidget),
      stepPage_(new StepPage),
      infoPage_(new InfoPage),
      jobs_(new widgets::JobPanel),
      log_(new widgets::LogPanel),
      undo_(new QUndoStack(this)),
      cursor_(new QLabel) {
  setObjectName("mainWindow");
  setWindowIcon(widgets::icon("adit-studio"));
  setAcceptDrops(true);
  tabs_->setObjectName("views");
  tabs_->setDocumentMode(true);
  tabs_->addTab(welcome_, widgets::icon("adit-studio"), tr("Welcome"));
  tabs_->addTab(cloud_, widgets::icon("cloud"), tr("3D View"));
  tabs_->addTab(grid_, widgets::icon("grid"), tr("Grid Map"));
  tabs_->addTab(results_, widgets::icon("file"), tr("Results"));
  tabs_->addTab(plots_, widgets::icon("time"), tr("Plots"));
  tabs_->addTab(replay_, widgets::icon("play"), tr("Replay"));
  buildPages();
  setCentralWidget(tabs_);
  cursor_->setObjectName("cursorCoordinates");
  cursor_->setMinimumWidth(360);
  statusBar()->addPermanentWidget(cursor_);
  buildDocks();
  buildMenus();
  refreshFrames();  // no project yet: files are in the frames of their folders
  defaultState_ = saveState();
  resize(1280, 800);
  if (options_.persistSettings) {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
  }
  widgets::LogPanel::captureQtMessages(log_);

  connect(grid_, &widgets::GridMapView::cursorMoved, this,
          [this](const QPointF& w, int cx, int cy, int value, bool inside) {
            QString text = tr("map x %1 m  y %2 m").arg(w.x(), 0, 'f', 2).arg(w.y(), 0, 'f', 2);
            if (inside)
              text += tr("   cell (%1, %2) %3")
                          .arg(cx)
                          .arg(cy)
                          .arg(value < 0     ? tr("unknown")
                               : value >= 65 ? tr("occupied")
                               : value <= 25 ? tr("free")
                                             : tr("%1 %").arg(value));
            setStatusCursor(text);
          });
  // The pose tools of the grid and of the replay fill a localize form's start pose.
  connect(grid_, &widgets::GridMapView::poseSet, this,
          [this](double x, double y, double yaw) { useStartPose(x, y, yaw, {}); });
  connect(replay_, &ReplayPage::poseChosen, this,
          [this](const QString& map, double x, double y, double yaw) { useStartPose(x, y, yaw, map); });
  connect(grid_, &widgets::GridMapView::measured, this,
          [this](double d) { statusBar()->showMessage(tr("distance %1 m").arg(d, 0, 'f', 3), 10000); });
  connect(cloud_, &widgets::CloudView::pointPicked, this, [this](const QVector3D& p) {
    const auto& pick = cloud_->lastPick();
    QString text = tr("point x %1 m  y %2 m  z %3 m").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3);
    if (!pick.layer.isEmpty()) text += tr("  — %1").arg(pick.layer);
    if (!std::isnan(pick.intensity)) text += tr(", intensity %1").arg(pick.intensity, 0, 'g', 4);
    setStatusCursor(text);
    info(text);
    infoPage_->showPoint(p, pick.layer, pick.intensity);
    properties_->setCurrentWidget(infoPage_);
  });
  connect(cloud_, &widgets::CloudView::distanceMeasured, this, [this](double d, const QVector3D&, const QVector3D&) {
    statusBar()->showMessage(tr("distance %1 m").arg(d, 0, 'f', 3), 10000);
    info(tr("measured %1 m in the 3D view").arg(d, 0, 'f', 3));
  });
  connect(welcome_, &WelcomePage::newProjectRequested, this, &MainWindow::newProjectDialog);
  connect(welcome_, &WelcomePage::openProjectRequested, this, &MainWindow::openProjectDialog);
  connect(welcome_, &WelcomePage::openFileRequested, this, &MainWindow::openFileDialog);
  connect(welcome_, &WelcomePage::recentProjectRequested, this, &MainWindow::openProject);
  connect(welcome_, &WelcomePage::sampleRequested, this, &MainWindow::simulateSample);
  welcome_->setSamples(findSampleScenarios());
  refreshRecent();
  updateTitle();
  statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() {
  widgets::LogPanel::captureQtMessages(nullptr);
  jobs_->cancelAll();
}

void MainWindow::buildDocks() {
  const auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  auto* projectDock = dock(tr("Project"), "projectDock", tree_, Qt::LeftDockWidgetArea);
  projectDock->setMinimumWidth(180);
  auto* empty = new QLabel(tr("Select an item in the project, or choose a step in the Run menu."));
  empty->setWordWrap(true);
  empty->setAlignment(Qt::AlignCenter);
  properties_->addWidget(empty);
  properties_->addWidget(stepPage_);
  properties_->addWidget(infoPage_);
  auto* propertiesDock = dock(tr("Properties"), "propertiesDock", properties_, Qt::RightDockWidgetArea);
  propertiesDock->setMinimumWidth(260);
  auto* jobsDock = dock(tr("Jobs"), "jobsDock", jobs_, Qt::BottomDockWidgetArea);
  auto* logDock = dock(tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(jobsDock, logDock);
  jobsDock->raise();
  resizeDocks({jobsDock}, {170}, Qt::Vertical);
  resizeDocks({projectDock, propertiesDock}, {200, 320}, Qt::Horizontal);

  connect(tree_, &ProjectTree::openRequested, this, [this](const QString& path, const QString& kind) {
    if (kind == "run") {
      openRunFolder(path);
      return;
    }
    if (kind == "report") {
      openReport(path);
      return;
    }
    openPath(path);
  });
  connect(tree_, &ProjectTree::openAsOverlayRequested, this, &MainWindow::openOverlayMap);
  connect(tree_, &ProjectTree::itemSelected, this, &MainWindow::showItem);
  connect(tree_, &ProjectTree::rerunRequested, this, &MainWindow::rerun);
  connect(tree_, &ProjectTree::removeLogRequested, this, [this](const QString& path) {
    if (project_) undo_->push(new RemoveLogCommand(this, path));
  });
  connect(infoPage_, &InfoPage::rerunRequested, this, &MainWindow::rerun);
  connect(stepPage_, &StepPage::runRequested, this, &MainWindow::runShownStep);
  connect(stepPage_, &StepPage::edited, this,
          [this](const QString& key, const QVariant& before, const QVariant& after) {
            undo_->push(new ParamEditCommand(stepPage_, key, before, after));
          });
  connect(stepPage_, &StepPage::replaced, undo_, &QUndoStack::clear);
  connect(stepPage_, &StepPage::message, this, [this](const QString& text, bool error) {
    if (error)
      reportError(tr("Parameters"), text);
    else
      info(text);
  });
}

QAction* MainWindow::action(const QString& objectName) const { return findChild<QAction*>(objectName); }

void MainWindow::info(const QString& message) {
  log_->info(message);
  statusBar()->showMessage(message, 8000);
}

void MainWindow::reportError(const QString& title, const QString& message) {
  ++errors_;
  log_->error(title + ": " + message);
  statusBar()->showMessage(message, 15000);
  if (options_.interactive)
    QMessageBox::critical(this, title, message);
  else
    std::fprintf(stderr, "adit-studio: %s: %s\n", qPrintable(title), qPrintable(message));
}

bool MainWindow::ask(const QString& title, const QString& question) {
  if (!options_.interactive) return true;
  return QMessageBox::question(this, title, question) == QMessageBox::Yes;
}

void MainWindow::setStatusCursor(const QString& text) { cursor_->setText(text); }

void MainWindow::updateTitle() {
  QString t = tr("Adit Studio");
  if (project_) t = QString("%1%2 — %3").arg(q(project_->name()), project_->modified() ? "*" : "", t);
  setWindowTitle(t);
  if (QAction* a = action("saveProject")) a->setEnabled(project_ != nullptr);
  if (QAction* a = action("closeProject")) a->setEnabled(project_ != nullptr);
  if (QAction* a = action("addLog")) a->setEnabled(project_ != nullptr);
}

void MainWindow::refreshProject() {
  tree_->setProject(project_.get());
  refreshFrames();  // a new eval or aligned grid run can link frames
  QStringList candidates;
  QHash<QString, QString> logOf;  // what each run's files were made from
  if (project_) {
    for (const auto& l : project_->logs()) candidates << q(project_->absolutePath(l.path));
    for (const auto& r : project_->runs()) {
      const project::RunInput* log = r.input("log");
      for (const auto& a : project_->outputs(r)) {
        candidates << q(a.path);
        if (log) logOf.insert(q(a.path), q(project_->absolutePath(log->value)));
      }
    }
  }
  stepPage_->setCandidates(candidates, logOf);
  refreshPages();
  updateTitle();
}

bool MainWindow::newProject(const QString& folder, const QString& name) {
  if (!closeProject()) return false;
  try {
    project_ = std::make_unique<project::Project>(project::Project::create(folder.toStdString(), name.toStdString()));
  } catch (const core::Error& e) {
    reportError(tr("New project"), q(e.what()));
    return false;
  }
  ++project_generation_;
  rememberRecent(q(project_->folder()));
  refreshProject();
  info(tr("created project %1 in %2").arg(name, q(project_->folder())));
  return true;
}

bool MainWindow::openProject(const QString& path) {
  if (!closeProject()) return false;
  try {
    project_ = std::make_unique<project::Project>(project::Project::open(path.toStdString()));
  } catch (const core::Error& e) {
    reportError(tr("Open project"), q(e.what()));
    return false;
  }
  ++project_generation_;
  rememberRecent(q(project_->folder()));
  refreshProject();
  info(tr("opened project %1 (%2 logs, %3 runs)")
           .arg(q(project_->name()))
           .arg(project_->logs().size())
           .arg(project_->runs().size()));
  return true;
}

bool MainWindow::saveProject() {
  if (!project_) return false;
  try {
    project_->save();
  } catch (const core::Error& e) {
    reportError(tr("Save project"), q(e.what()));
    return false;
  }
  updateTitle();
  info(tr("saved %1").arg(q(project_->file())));
  return true;
}

bool MainWindow::closeProject() {
  if (!project_) return true;
  if (jobs_->runningCount() > 0) {
    if (!ask(tr("Close project"), tr("Jobs are running. Cancel them and close the project?"))) return false;
    jobs_->cancelAll();
    waitForJobs(600000);
  }
  if (project_->modified()) {
    if (options_.interactive) {
      const auto answer =
          QMessageBox::question(this, tr("Close project"), tr("Save the changes to %1?").arg(q(project_->name())),
                                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
      if (answer == QMessageBox::Cancel) return false;
      if (answer == QMessageBox::Save && !saveProject()) return false;
    } else {
      saveProject();
    }
  }
  project_.reset();
  ++project_generation_;
  undo_->clear();
  // Nothing of the closed project stays on screen: its layers, its step form, its results.
  cloud_->clear();
  grid_->clear();
  cloudFrames_->clear();
  gridFrames_->clear();
  placementSaid_.clear();
  hiddenApart_.clear();
  logs_.clear();
  results_->clear();
  plots_->clear();
  replay_->clear();
  stepPage_->setStep(nullptr);
  infoPage_->clear();
  properties_->setCurrentWidget(infoPage_);
  showView(View::Welcome);
  refreshProject();
  return true;
}

bool MainWindow::addLogToProject(const QString& path) {
  if (!project_) return false;
  if (project_->hasLog(path.toStdString())) return true;
  undo_->push(new AddLogCommand(this, path));
  return project_->hasLog(path.toStdString());
}

void MainWindow::rememberRecent(const QString& path) {
  if (!options_.persistSettings) return;
  QSettings s;
  QStringList recent = s.value("recentProjects").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue("recentProjects", recent);
  refreshRecent();
}

void MainWindow::refreshRecent() {
  const QStringList recent =
      options_.persistSettings ? QSettings().value("recentProjects").toStringList() : QStringList();
  // Each project's name, read once for the welcome page and the menu ("" when it cannot be opened).
  QStringList names;
  for (const QString& p : recent) {
    try {
      names << q(project::Project::open(p.toStdString(), project::Project::Access::ReadOnly).name());
    } catch (const std::exception&) {
      names << QString();
    }
  }
  welcome_->setRecentProjects(recent, names);
  if (!recentMenu_) return;
  recentMenu_->clear();
  for (int k = 0; k < recent.size(); ++k) {
    const QString& p = recent[k];
    recentMenu_->addAction(names[k].isEmpty() ? p : names[k] + " — " + p, this, [this, p] { openProject(p); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::showView(View v) { tabs_->setCurrentIndex(static_cast<int>(v)); }
MainWindow::View MainWindow::currentView() const { return static_cast<View>(tabs_->currentIndex()); }

bool MainWindow::saveImage(const QString& path) {
  QImage img;
  switch (currentView()) {
    case View::Cloud: img = cloud_->grabImage(); break;
    case View::Grid: img = grid_->renderImage(); break;
    case View::Welcome: img = welcome_->grab().toImage(); break;
    case View::Results: img = results_->grab().toImage(); break;
    case View::Plots: img = plots_->grab().toImage(); break;
    case View::Replay: img = replay_->grab().toImage(); break;
    default: img = tabs_->currentWidget()->grab().toImage(); break;
  }
  if (img.isNull() || !img.save(path)) {
    reportError(tr("Save image"), tr("%1: cannot be written").arg(path));
    return false;
  }
  info(tr("saved the view as %1 (%2 x %3)").arg(path).arg(img.width()).arg(img.height()));
  return true;
}

bool MainWindow::waitForJobs(int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (jobs_->runningCount() > 0) {
    if (t.elapsed() > timeoutMs) return false;
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  QApplication::processEvents();
  return true;
}

bool MainWindow::showRunResults(const QString& runId) {
  const project::RunRecord* r = project_ ? project_->run(runId.toStdString()) : nullptr;
  if (!r) return false;
  showItem(q(project_->outputFolder(*r)), "run", runId);
  return true;
}

void MainWindow::showItem(const QString& path, const QString& kind, const QString& runId) {
  if (path.isEmpty() || kind == "section") return;
  if (kind == "run" && project_) {
    if (const auto* r = project_->run(runId.toStdString())) {
      results_->showRun(*r, *project_);
      const RunPlots plots = runPlots(r->step, q(project_->outputFolder(*r)));
      plots_->setPlots(plots.plots, plots.note);
      replay_->showRun(*r, *project_);
      infoPage_->showRun(*r, path, results_->warnings(), results_->failures());
      properties_->setCurrentWidget(infoPage_);
    }
    return;
  }
  if (kind == "log" && logs_.contains(path))
    infoPage_->showLog(*logs_.value(path));
  else
    infoPage_->showFile(path, kind);
  properties_->setCurrentWidget(infoPage_);
}

void MainWindow::useStartPose(double x, double y, double yaw, const QString& mapPath) {
  const QString pose = QString("%1,%2,%3").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2).arg(yaw, 0, 'f', 1);
  if (!mapPath.isEmpty()) {
    // From the replay: a new localize run on the same map, from here.
    showStep("localize");
    stepPage_->setInput("map", mapPath);
  }
  if (stepPage_->step() && stepPage_->setInput("initial-pose", pose))
    info(tr("start pose %1 set in the %2 form").arg(pose, q(stepPage_->step()->title)));
  else
    info(tr("pose %1 (open the Localize form first to use it as the start pose)").arg(pose));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!closeProject()) {
    e->ignore();
    return;
  }
  if (jobs_->runningCount() > 0) {
    if (!ask(tr("Quit"), tr("Jobs are running. Cancel them and quit?"))) {
      e->ignore();
      return;
    }
    jobs_->cancelAll();
    waitForJobs(600000);
  }
  if (options_.persistSettings) {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
  }
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls())
    for (const QUrl& u : e->mimeData()->urls())
      if (u.isLocalFile()) return e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  QStringList paths;
  for (const QUrl& u : e->mimeData()->urls())
    if (u.isLocalFile()) paths << u.toLocalFile();
  e->acceptProposedAction();
  openPaths(paths);
}

}  // namespace adit::studio
