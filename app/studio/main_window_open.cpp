// Opening files in the main window: each kind goes to the view that shows it; slow reads
// (clouds, logs) run as jobs; every failure reports the engine's own message.
#include <QDir>
#include <QFileInfo>

#include "app/studio/documents.hpp"
#include "app/studio/info_page.hpp"
#include "app/studio/main_window.hpp"
#include "app/studio/replay_page.hpp"
#include "app/studio/results_page.hpp"
#include "app/studio/step_page.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/project/artifacts.hpp"
#include "engine/report/run_results.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/job_panel.hpp"

#include <QStackedWidget>

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
// On the light grid map the 3D view's white ground truth would vanish.
QColor gridColorOf(widgets::CloudView::TrajectoryKind k) {
  return k == widgets::CloudView::TrajectoryKind::GroundTruth ? QColor(0, 90, 200) : widgets::CloudView::colorOf(k);
}
}  // namespace

bool MainWindow::openPaths(const QStringList& paths) {
  bool ok = true;
  for (const QString& p : paths) ok = openPath(p) && ok;
  return ok;
}

bool MainWindow::openPath(const QString& input) {
  const QString path = QFileInfo(input).absoluteFilePath();
  if (!QFileInfo::exists(path)) {
    reportError(tr("Open"), tr("%1: no such file or folder").arg(path));
    return false;
  }
  using K = project::ArtifactKind;
  switch (project::artifactKindOf(path.toStdString())) {
    case K::Project: return openProject(path);
    case K::Log: openLog(path); return true;
    case K::Cloud: openCloud(path); return true;
    case K::Trajectory: return openTrajectory(path);
    case K::GridMap: return openMap(path);
    case K::Scenario: return openScenario(path);
    case K::Manifest: return openRunFolder(QFileInfo(path).absolutePath());
    case K::RunFolder: return openRunFolder(path);
    case K::Bundle:
      // What a bundle holds (its manifest, unverified; `adit bundle verify` checks it).
      try {
        for (const QString& line : q(bundle::bundleSummaryText(bundle::readBundleSummary(path.toStdString())))
                                       .split('\n', Qt::SkipEmptyParts))
          info(line);
        return true;
      } catch (const core::Error& e) {
        reportError(tr("Open"), q(e.what()));
        return false;
      }
    case K::Other: break;
  }
  // Reports: Markdown rendered, a step's result JSON as its folder's results page; a step's
  // output folder (adit slam --out DIR) opens as a run folder with its results.
  const QFileInfo file(path);
  if (file.isDir() && !project::listArtifacts(path.toStdString()).empty()) {
    results_->showFolder(path);
    if (report::stepOfFolder(path.toStdString()) == "localize") replay_->showFolder(path);
    return openRunFolder(path);
  }
  if (file.suffix() == "md" && results_->showMarkdown(path)) {
    showView(View::Results);
    return true;
  }
  if (file.suffix() == "json" && results_->showFolder(file.absolutePath())) {
    showView(View::Results);
    return true;
  }
  reportError(tr("Open"), tr("%1: not a file Adit opens (logs .bag, clouds .pcd/.ply, maps .yaml, trajectories "
                             ".tum/.kitti, scenarios, projects, reports .md, a step's .json results)")
                              .arg(path));
  return false;
}

void MainWindow::openCloud(const QString& path, bool visible) {
  auto result = std::make_shared<std::shared_ptr<widgets::CloudData>>();
  const std::string p = path.toStdString();
  widgets::Job* job = jobs_->run(tr("Load %1").arg(QFileInfo(path).fileName()),
                                 [result, p](core::Progress& progress) { *result = loadCloudData(p, progress); });
  connect(job, &widgets::Job::finished, this, [this, job, result, path, visible](widgets::Job::State s) {
    if (s == widgets::Job::State::Failed) return reportError(tr("Open cloud"), job->error());
    if (s != widgets::Job::State::Succeeded) return info(tr("loading %1 cancelled").arg(path));
    const auto& d = **result;
    cloud_->setCloud(path, *result, visible);
    placeCloudLayer(path, frameOfFile(path), true);
    QString msg = tr("opened %1: %2 points").arg(path).arg(d.points);
    if (d.hasOverview()) msg += tr(", overview %1 points (voxel %2 m)").arg(d.overview_points).arg(d.voxel, 0, 'f', 3);
    if (d.dropped_non_finite) msg += tr(", %1 non-finite points dropped").arg(d.dropped_non_finite);
    info(msg);
    showView(View::Cloud);
  });
}

void MainWindow::openLog(const QString& path) {
  auto result = std::make_shared<LogContents>();
  const std::string p = path.toStdString();
  widgets::Job* job = jobs_->run(tr("Open %1").arg(QFileInfo(path).fileName()),
                                 [result, p](core::Progress& progress) { *result = readLog(p, progress); });
  connect(job, &widgets::Job::finished, this, [this, job, result, path](widgets::Job::State s) {
    if (s == widgets::Job::State::Failed) return reportError(tr("Open log"), job->error());
    if (s != widgets::Job::State::Succeeded) return info(tr("opening %1 cancelled").arg(path));
    showLog(*result, true);
  });
}

void MainWindow::showLog(const LogContents& log, bool addToProject) {
  logs_.insert(log.path, std::make_shared<LogContents>(log));
  for (const NamedTrajectory& t : log.trajectories) {
    const std::string frame = frameOfLogTrajectory(log.path, t.kind == widgets::CloudView::TrajectoryKind::GroundTruth);
    cloud_->addTrajectory(t.id, t.name, t.trajectory, t.kind);
    placeCloudLayer(t.id, frame, false);
    placeGridLayer(grid_->addTrajectory(t.trajectory, t.name, gridColorOf(t.kind)), frame, false);
  }
  infoPage_->showLog(log);
  properties_->setCurrentWidget(infoPage_);
  if (addToProject && project_) addLogToProject(log.path);
  info(tr("opened log %1: %2 topics, %3 s, %4 trajectories")
           .arg(log.path)
           .arg(log.topics.size())
           .arg(log.duration_s, 0, 'f', 1)
           .arg(log.trajectories.size()));
  if (!log.trajectories.empty()) showView(View::Cloud);
}

bool MainWindow::openTrajectory(const QString& path) {
  try {
    const core::Trajectory t = io::readTrajectory(path.toStdString());
    const auto kind = trajectoryKindOf(path);
    const QString name = widgets::CloudView::nameOf(kind) + " " + QFileInfo(path).fileName();
    const std::string frame = frameOfFile(path);
    cloud_->addTrajectory(path, name, t, kind);
    placeCloudLayer(path, frame, false);
    placeGridLayer(grid_->addTrajectory(t, name, gridColorOf(kind)), frame, false);
    info(tr("opened trajectory %1: %2 poses, %3 m").arg(path).arg(t.size()).arg(t.length(), 0, 'f', 1));
    showView(View::Cloud);
    return true;
  } catch (const core::Error& e) {
    reportError(tr("Open trajectory"), q(e.what()));
    return false;
  }
}

bool MainWindow::openMap(const QString& path) {
  try {
    const io::LoadedMap m = io::readGridMap(path.toStdString());
    grid_->setMap(m.map, QFileInfo(path).fileName());
    placeGridLayer("occupancy", frameOfFile(path), true);
    info(tr("opened map %1: %2 x %3 cells of %4 m").arg(path).arg(m.map.width).arg(m.map.height).arg(m.map.resolution));
    showView(View::Grid);
    return true;
  } catch (const core::Error& e) {
    reportError(tr("Open map"), q(e.what()));
    return false;
  }
}

bool MainWindow::openOverlayMap(const QString& path) {
  if (!grid_->hasMap()) return openMap(path);
  try {
    const io::LoadedMap m = io::readGridMap(path.toStdString());
    grid_->setOverlay(m.map, QFileInfo(path).fileName());
    info(tr("comparing %1 with %2").arg(grid_->mapName(), path));
    showView(View::Grid);
    return true;
  } catch (const core::Error& e) {
    reportError(tr("Compare maps"), q(e.what()));
    return false;
  }
}

bool MainWindow::openScenario(const QString& path) {
  showStep("simulate");
  QString error;
  if (!stepPage_->loadParamsFile(path, &error)) {
    reportError(tr("Open scenario"), error);
    return false;
  }
  info(tr("scenario %1 ready to simulate (Run > Run Shown Step)").arg(path));
  return true;
}

bool MainWindow::openRunFolder(const QString& folder) {
  const auto artifacts = project::listArtifacts(folder.toStdString());
  if (artifacts.empty()) {
    reportError(tr("Open run"), tr("%1: no outputs (the run failed, was cancelled or was removed)").arg(folder));
    return false;
  }
  bool ok = true, firstMap = true;
  for (const auto& a : artifacts) {
    const QString p = q(a.path);
    switch (a.kind) {
      case project::ArtifactKind::Cloud:
        // The truth cloud shown; the survey (the prior map) loaded but hidden.
        openCloud(p, !QFileInfo(p).fileName().contains("survey"));
        break;
      case project::ArtifactKind::Trajectory: ok = openTrajectory(p) && ok; break;
      case project::ArtifactKind::GridMap:
        ok = (firstMap ? openMap(p) : openOverlayMap(p)) && ok;
        firstMap = false;
        break;
      case project::ArtifactKind::Manifest: try { cloud_->setMarkers(manifestMarkers(p));
        } catch (const core::Error& e) {
          reportError(tr("Open run"), q(e.what()));
          ok = false;
        }
        break;
      default: break;
    }
  }
  return ok;
}

}  // namespace adit::studio
