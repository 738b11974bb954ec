// The workflow tabs (Review, and the zones, merge and bundle pages) and what they ask of the
// window as their PageHost: the project, saved and shown again when they changed it.
#include <QApplication>
#include <QTabWidget>

#include "app/studio/bundle_page.hpp"
#include "app/studio/main_window.hpp"
#include "app/studio/merge_page.hpp"
#include "app/studio/project_tree.hpp"
#include "app/studio/review_page.hpp"
#include "app/studio/zones_page.hpp"
#include "engine/core/error.hpp"
#include "engine/project/map_workflow.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/icons.hpp"

namespace adit::studio {

void MainWindow::buildPages() {
  review_ = new ReviewPage(this);
  tabs_->addTab(review_, widgets::icon("pick"), tr("Review"));
  zones_ = new ZonesPage(this);
  tabs_->addTab(zones_, widgets::icon("navigate"), tr("Zones"));
  merge_ = new MergePage(this);
  tabs_->addTab(merge_, widgets::icon("grid"), tr("Merge"));
  bundle_ = new BundlePage(this);
  tabs_->addTab(bundle_, widgets::icon("save"), tr("Bundle"));
  connect(tree_, &ProjectTree::workflowRequested, this, &MainWindow::openWorkflow);
}

bool MainWindow::openWorkflow(const QString& page, const QString& mapId, const QString& version) {
  if (page == "review") return reviewMapVersion(mapId, version);
  const bool shown = page == "zones"   ? zones_->showVersion(mapId, version)
                     : page == "merge" ? merge_->setBase(mapId, version)
                                       : bundle_->showVersion(mapId, version);
  if (shown) showView(page == "zones" ? View::Zones : page == "merge" ? View::Merge : View::Bundle);
  return shown;
}

void MainWindow::refreshPages() {
  if (review_) review_->refresh();
  if (zones_) zones_->refresh();
  if (merge_) merge_->refresh();
  if (bundle_) bundle_->refresh();
}

bool MainWindow::showRun(const QString& runId) {
  if (!showRunResults(runId)) return false;
  const project::RunRecord* r = project_->run(runId.toStdString());
  showView(r && r->step == "localize" ? View::Replay : View::Results);
  return true;
}

bool MainWindow::projectChanged() {
  bool saved = false;
  if (project_) {
    if (project_->readOnly()) {
      reportError(tr("Save project"),
                  tr("%1 is open read-only: the change is not saved").arg(QString::fromStdString(project_->file())));
    } else {
      saved = saveProject();
    }
  }
  refreshProject();
  return saved;
}

bool MainWindow::reviewMapVersion(const QString& mapId, const QString& version) {
  const project::MapRecord* m = project_ ? project_->map(mapId.toStdString()) : nullptr;
  if (!m) return false;
  const QString v = version.isEmpty() ? QString::fromStdString(m->current().id) : version;
  if (!review_->showVersion(mapId, v)) return false;
  showView(View::Review);
  return true;
}

bool MainWindow::showWorkflowPage(const QString& page, const QString& ref, QString* error) {
  if (page == "merge") {
    // The run named, or the newest merge run (refused ones too: they are what needs looking at).
    const project::RunRecord* run = ref.isEmpty() ? nullptr : project_->run(ref.toStdString());
    for (auto r = project_->runs().rbegin(); ref.isEmpty() && r != project_->runs().rend() && !run; ++r)
      if (r->step == "merge" && r->status != project::RunStatus::Running) run = &*r;
    if (!run || run->step != "merge") {
      *error = ref.isEmpty() ? tr("the project has no merge run") : tr("run %1 is not a merge run").arg(ref);
      return false;
    }
    showView(View::Merge);
    QApplication::processEvents();
    if (!merge_->showMergeRun(QString::fromStdString(run->id))) {
      *error = tr("merge run %1 cannot be shown: %2").arg(ref, merge_->numbersText());
      return false;
    }
    merge_->setLayout(1);
    return true;
  }
  std::pair<std::string, std::string> version;
  try {
    version = project::mapVersionRef(*project_, ref.toStdString(), "");
  } catch (const core::Error&) {
    // No map named: the first grid map.
    const project::MapRecord* grid = nullptr;
    for (const project::MapRecord& m : project_->maps())
      if (!grid && m.kind == project::ArtifactKind::GridMap) grid = &m;
    if (!ref.isEmpty() || !grid) {
      *error = ref.isEmpty() ? tr("the project has no grid map") : tr("the project has no map version %1").arg(ref);
      return false;
    }
    version = {grid->id, grid->current().id};
  }
  const QString mapId = QString::fromStdString(version.first), v = QString::fromStdString(version.second);
  if (page == "review") {
    if (!reviewMapVersion(mapId, v)) {
      *error = tr("%1@%2 cannot be reviewed").arg(mapId, v);
      return false;
    }
    QApplication::processEvents();  // laid out, so that the maps fit the views they have
    review_->mapView()->fitToWindow();
    review_->wallBandView()->fitToWindow();
    // The first open blocking finding (else the first finding) chosen, as an engineer starts.
    if (const review::Review* r = review_->shownReview(); r && !r->findings.empty()) {
      const auto blocking = r->openBlocking();
      review_->selectFinding(QString::fromStdString(blocking.empty() ? r->findings.front().id : blocking.front()->id));
    }
    return true;
  }
  if (page == "zones") {
    if (!zones_->showVersion(mapId, v)) {
      *error = tr("%1@%2 cannot be shown").arg(mapId, v);
      return false;
    }
    showView(View::Zones);
    QApplication::processEvents();  // laid out, so that the map fits the view it has
    zones_->mapView()->fitToWindow();
    return true;
  }
  // bundle (validate() allows no other page)
  if (!bundle_->showVersion(mapId, v)) {
    *error = tr("%1@%2 cannot be shown").arg(mapId, v);
    return false;
  }
  showView(View::Bundle);
  return true;
}

}  // namespace adit::studio
