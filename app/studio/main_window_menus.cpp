// The main window's menus, tool bar and the dialogs behind their actions.
#include <QVTKOpenGLNativeWidget.h>
#include <vtkVersion.h>
#include <QActionGroup>
#include <QApplication>
#include <QDesktopServices>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>

#include "app/studio/main_window.hpp"
#include "app/studio/user_guide.hpp"
#include "engine/project/step_registry.hpp"
#include "engine/project/versions.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"
#include "widgets/job_panel.hpp"
#include "widgets/log_panel.hpp"

namespace adit::studio {
namespace {

QString lastDir() { return QSettings().value("lastDir", QDir::homePath()).toString(); }
void setLastDir(const QString& path) { QSettings().setValue("lastDir", QFileInfo(path).absolutePath()); }

const char* kOpenFilter =
    "Adit files (*.bag *.pcd *.ply *.yaml *.yml *.tum *.kitti *.json);;Logs (*.bag);;Point clouds (*.pcd *.ply);;"
    "Grid maps (*.yaml *.yml);;Trajectories (*.tum *.kitti *.txt);;All files (*)";

}  // namespace

void MainWindow::buildMenus() {
  const auto make = [this](QMenu* menu, const QString& text, const QString& name, const char* iconName,
                           const QKeySequence& key, auto slot) {
    auto* a = menu->addAction(text);
    a->setObjectName(name);
    if (iconName) a->setIcon(widgets::icon(iconName));
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };

  QMenu* file = menuBar()->addMenu(tr("&File"));
  make(file, tr("&New Project..."), "newProject", "project-new", QKeySequence("Ctrl+Shift+N"),
       [this] { newProjectDialog(); });
  make(file, tr("Open &Project..."), "openProject", "project-open", QKeySequence("Ctrl+Shift+O"),
       [this] { openProjectDialog(); });
  make(file, tr("&Open..."), "open", "open", QKeySequence::Open, [this] { openFileDialog(); });
  recentMenu_ = file->addMenu(tr("Recent Projects"));
  file->addSeparator();
  make(file, tr("&Add Log to Project..."), "addLog", "log", QKeySequence("Ctrl+L"), [this] { addLogDialog(); });
  make(file, tr("&Save Project"), "saveProject", "save", QKeySequence::Save, [this] { saveProject(); });
  make(file, tr("&Close Project"), "closeProject", nullptr, QKeySequence(), [this] { closeProject(); });
  file->addSeparator();
  make(file, tr("Save &Image of View..."), "saveImage", "image", QKeySequence("Ctrl+Shift+S"),
       [this] { saveImageDialog(); });
  file->addSeparator();
  make(file, tr("&Quit"), "quit", nullptr, QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("undo");
  undo->setIcon(widgets::icon("undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redo");
  redo->setIcon(widgets::icon("redo"));
  redo->setShortcuts({QKeySequence("Ctrl+Y"), QKeySequence("Ctrl+Shift+Z")});
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  make(view, tr("&Welcome Page"), "viewWelcome", "adit-studio", QKeySequence(), [this] { showView(View::Welcome); });
  make(view, tr("&3D View"), "view3d", "cloud", QKeySequence("Ctrl+1"), [this] { showView(View::Cloud); });
  make(view, tr("&Grid Map"), "viewGrid", "grid", QKeySequence("Ctrl+2"), [this] { showView(View::Grid); });
  make(view, tr("&Results"), "viewResults", "file", QKeySequence("Ctrl+3"), [this] { showView(View::Results); });
  make(view, tr("&Plots"), "viewPlots", "time", QKeySequence("Ctrl+4"), [this] { showView(View::Plots); });
  make(view, tr("Locali&zation Replay"), "viewReplay", "play", QKeySequence("Ctrl+5"),
       [this] { showView(View::Replay); });
  view->addSeparator();
  QMenu* camera = view->addMenu(tr("3D &Camera"));
  using C = widgets::CloudView::Camera;
  make(camera, tr("&Top"), "cameraTop", "view-top", QKeySequence("Alt+1"), [this] { cloud_->setCamera(C::Top); });
  make(camera, tr("&Side"), "cameraSide", "view-side", QKeySequence("Alt+2"), [this] { cloud_->setCamera(C::Side); });
  make(camera, tr("&Free"), "cameraFree", "view-free", QKeySequence("Alt+3"), [this] { cloud_->setCamera(C::Free); });
  make(camera, tr("Fit &All"), "cameraFit", "zoom-fit", QKeySequence("Alt+0"), [this] { cloud_->resetCamera(); });
  QMenu* colour = view->addMenu(tr("3D C&olours"));
  auto* colours = new QActionGroup(this);
  QAction* byHeight = make(colour, tr("By &Height"), "colorHeight", nullptr, QKeySequence(),
                           [this] { cloud_->setColorMode(widgets::CloudView::ColorMode::Height); });
  QAction* byIntensity = make(colour, tr("By &Intensity"), "colorIntensity", nullptr, QKeySequence(),
                              [this] { cloud_->setColorMode(widgets::CloudView::ColorMode::Intensity); });
  for (QAction* a : {byHeight, byIntensity}) {
    a->setCheckable(true);
    colours->addAction(a);
  }
  byHeight->setChecked(true);
  // Intensity only for clouds that have it; the checked entry is what is drawn.
  connect(colour, &QMenu::aboutToShow, this, [this, byIntensity, byHeight] {
    byIntensity->setEnabled(cloud_->hasIntensity());
    const bool intensity = cloud_->colorMode() == widgets::CloudView::ColorMode::Intensity && cloud_->hasIntensity();
    (intensity ? byIntensity : byHeight)->setChecked(true);
  });
  colour->addSeparator();
  QAction* byTime = make(colour, tr("Trajectories by &Time"), "trajectoryTime", "time", QKeySequence(),
                         [this](bool on) { cloud_->setTrajectoryTimeColoring(on); });
  byTime->setCheckable(true);
  QMenu* gridMenu = view->addMenu(tr("Grid &Map"));
  make(gridMenu, tr("&Fit Map to Window"), "gridFit", "zoom-fit", QKeySequence("Ctrl+0"), [this] {
    showView(View::Grid);
    grid_->fitToWindow();
  });
  make(gridMenu, tr("&One Cell per Pixel"), "gridOneToOne", "zoom-1to1", QKeySequence("Ctrl+Alt+0"), [this] {
    showView(View::Grid);
    grid_->zoomOneToOne();
  });
  make(gridMenu, tr("&Compare with Map..."), "compareMap", nullptr, QKeySequence(), [this] { compareMapDialog(); });
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  make(view, tr("&Full Screen"), "fullScreen", "fullscreen", QKeySequence(Qt::Key_F11),
       [this] { isFullScreen() ? showNormal() : showFullScreen(); });
  make(view, tr("&Reset Layout"), "resetLayout", nullptr, QKeySequence(), [this] { restoreState(defaultState_); });

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  buildStepMenu(run);

  // The workflow tabs, on the current version of the map chosen there (or the first map).
  QMenu* maps = menuBar()->addMenu(tr("&Map"));
  make(maps, tr("&Review and Sign Off..."), "reviewMap", "pick", QKeySequence(), [this] { showView(View::Review); });
  make(maps, tr("Vehicle &Zones and Targets..."), "drawZones", "navigate", QKeySequence(),
       [this] { showView(View::Zones); });
  make(maps, tr("&Merge a Map Update..."), "mergeUpdate", "grid", QKeySequence(), [this] { showView(View::Merge); });
  make(maps, tr("&Export or Verify a Bundle..."), "exportBundle", "save", QKeySequence(),
       [this] { showView(View::Bundle); });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  make(help, tr("&User Guide"), "userGuide", nullptr, QKeySequence::HelpContents, [this] { showUserGuide(this); });
  make(help, tr("Pipeline &Report"), "openReport", nullptr, QKeySequence(), [this] {
    if (!project_) {
      QMessageBox::information(this, tr("Pipeline report"), tr("Open a project first: its report is in the project."));
      return;
    }
    const QString report = QString::fromStdString(project_->folder()) + "/report/index.html";
    if (!QFileInfo::exists(report)) {
      QMessageBox::information(this, tr("Pipeline report"),
                               tr("This project has no report yet: adit pipeline RECIPE.yaml --project %1 writes one.")
                                   .arg(QString::fromStdString(project_->folder())));
      return;
    }
    openReport(report);
  });
  help->addSeparator();
  make(help, tr("&About Adit Studio"), "about", "about", QKeySequence(), [this] { about(); });
  make(help, tr("About &Qt"), "aboutQt", nullptr, QKeySequence(), [] { QApplication::aboutQt(); });

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  for (const char* name : {"newProject", "openProject", "open", "saveProject", "saveImage"})
    bar->addAction(action(name));
  bar->addSeparator();
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  // One drop-down button for the steps (the registry may grow; the tool bar must not).
  auto* steps = new QToolButton(bar);
  steps->setObjectName("stepsButton");
  steps->setText(tr("Steps"));
  steps->setIcon(widgets::icon("run"));
  steps->setToolTip(tr("Show an engine step's inputs and parameters"));
  steps->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  steps->setPopupMode(QToolButton::InstantPopup);
  auto* stepsMenu = new QMenu(steps);
  for (const project::Step& s : project::steps())
    stepsMenu->addAction(action("step:" + QString::fromStdString(s.name)));
  steps->setMenu(stepsMenu);
  bar->addWidget(steps);
  bar->addAction(action("runStep"));
  bar->addAction(action("cancelJobs"));
}

void MainWindow::buildStepMenu(QMenu* menu) {
  // One entry per registered engine step: a new step appears here without GUI changes.
  for (const project::Step& s : project::steps()) {
    const QString name = QString::fromStdString(s.name);
    QAction* a = menu->addAction(widgets::icon(name).isNull() ? widgets::icon("run") : widgets::icon(name),
                                 QString::fromStdString(s.title) + "...");
    a->setObjectName("step:" + name);
    a->setToolTip(QString::fromStdString(s.description));
    a->setStatusTip(QString::fromStdString(s.description));
    connect(a, &QAction::triggered, this, [this, name] { showStep(name); });
  }
  menu->addSeparator();
  QAction* runAction = menu->addAction(widgets::icon("run"), tr("&Run Shown Step"));
  runAction->setObjectName("runStep");
  runAction->setShortcut(QKeySequence("Ctrl+R"));
  connect(runAction, &QAction::triggered, this, [this] { runShownStep(); });
  QAction* cancel = menu->addAction(widgets::icon("cancel"), tr("&Cancel All Jobs"));
  cancel->setObjectName("cancelJobs");
  cancel->setEnabled(false);
  connect(cancel, &QAction::triggered, jobs_, &widgets::JobPanel::cancelAll);
  connect(jobs_, &widgets::JobPanel::runningCountChanged, cancel, [cancel](int n) { cancel->setEnabled(n > 0); });
  QAction* clear = menu->addAction(tr("C&lear Finished Jobs"));
  clear->setObjectName("clearJobs");
  connect(clear, &QAction::triggered, jobs_, &widgets::JobPanel::clearFinished);
}

void MainWindow::newProjectDialog() {
  const QString folder = QFileDialog::getSaveFileName(this, tr("New project folder"), lastDir(), QString(), nullptr,
                                                      QFileDialog::ShowDirsOnly);
  if (folder.isEmpty()) return;
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("New project"), tr("Project name:"), QLineEdit::Normal,
                                             QFileInfo(folder).fileName(), &ok);
  if (!ok || name.isEmpty()) return;
  setLastDir(folder);
  newProject(folder, name);
}

void MainWindow::openProjectDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open project"), lastDir(), tr("Adit project (project.json)"));
  if (path.isEmpty()) return;
  setLastDir(path);
  openProject(path);
}

void MainWindow::openFileDialog() {
  const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Open"), lastDir(), tr(kOpenFilter));
  if (paths.isEmpty()) return;
  setLastDir(paths.front());
  openPaths(paths);
}

void MainWindow::addLogDialog() {
  if (!project_) return;
  const QStringList paths =
      QFileDialog::getOpenFileNames(this, tr("Add logs to the project"), lastDir(), tr("Logs (*.bag)"));
  for (const QString& p : paths) openPath(p);  // opening a log adds it to the open project
}

void MainWindow::saveImageDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save image of the view"), lastDir() + "/view.png",
                                                    tr("PNG image (*.png);;JPEG image (*.jpg)"));
  if (path.isEmpty()) return;
  setLastDir(path);
  saveImage(path);
}

void MainWindow::compareMapDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Compare with map"), lastDir(), tr("Grid maps (*.yaml *.yml)"));
  if (path.isEmpty()) return;
  setLastDir(path);
  openOverlayMap(path);
}

void MainWindow::openReport(const QString& indexHtml) {
  if (QDesktopServices::openUrl(QUrl::fromLocalFile(indexHtml)))
    log_->info(tr("Opened the report %1 in the browser").arg(indexHtml));
  else
    log_->error(tr("No browser could open %1").arg(indexHtml));
}

void MainWindow::about() {
  QString rows;
  const auto row = [&rows](const QString& k, const QString& v) {
    rows += QString("<tr><td>%1</td><td>%2</td></tr>").arg(k, v);
  };
  for (const auto& [name, version] : project::engineVersions())
    row(QString::fromStdString(name), QString::fromStdString(version));
  row("Qt", tr("%1 (built with %2)").arg(qVersion(), QT_VERSION_STR));
  row("VTK", vtkVersion::GetVTKVersion());
  QMessageBox::about(this, tr("About Adit Studio"),
                     tr("<h3>Adit Studio %1</h3><p>Commissioning and mapping workstation for autonomous vehicles in "
                        "underground mines.</p><table cellspacing=4>%2</table>")
                         .arg(QString::fromStdString(project::engineVersions().front().second), rows));
}

}  // namespace adit::studio
