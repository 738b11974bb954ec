#include "app/studio/project_tree.hpp"
#include "engine/review/review.hpp"

#include <algorithm>

#include <QApplication>
#include <QClipboard>
#include <QDateTime>
#include <QDesktopServices>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenu>
#include <QUrl>

#include "engine/project/project.hpp"
#include "widgets/icons.hpp"

namespace adit::studio {
namespace {

using widgets::icon;

QString q(const std::string& s) { return QString::fromStdString(s); }

QIcon iconOfKind(const QString& kind) {
  if (kind == "log") return icon("log");
  if (kind == "cloud") return icon("cloud");
  if (kind == "grid_map") return icon("grid");
  if (kind == "trajectory") return icon("trajectory");
  return icon("file");
}

QIcon iconOfStatus(project::RunStatus s) {
  switch (s) {
    case project::RunStatus::Succeeded: return icon("run-ok");
    case project::RunStatus::Running: return icon("run-running");
    case project::RunStatus::Cancelled:
    case project::RunStatus::Interrupted: return icon("run-cancelled");
    case project::RunStatus::Failed: return icon("run-failed");
  }
  return {};
}

QTreeWidgetItem* fileItem(QTreeWidgetItem* parent, const QString& path, const QString& kind, const QString& run) {
  auto* item = new QTreeWidgetItem(parent, {QFileInfo(path).fileName()});
  item->setData(0, ProjectTree::PathRole, path);
  item->setData(0, ProjectTree::KindRole, kind);
  item->setData(0, ProjectTree::RunRole, run);
  item->setToolTip(0, path);
  item->setIcon(0, iconOfKind(kind));
  if (!QFileInfo::exists(path)) {
    item->setText(0, item->text(0) + QObject::tr(" (missing)"));
    item->setForeground(0, QBrush(Qt::gray));
  }
  return item;
}

}  // namespace

ProjectTree::ProjectTree(QWidget* parent) : QTreeWidget(parent) {
  setHeaderHidden(true);
  setColumnCount(1);
  setContextMenuPolicy(Qt::CustomContextMenu);
  setObjectName("projectTree");
  connect(this, &QTreeWidget::customContextMenuRequested, this, &ProjectTree::contextMenu);
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    const QString kind = item->data(0, KindRole).toString();
    if (kind != "section" && !item->data(0, PathRole).toString().isEmpty())
      emit openRequested(item->data(0, PathRole).toString(), kind);
  });
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return emit itemSelected({}, {}, {});
    emit itemSelected(item->data(0, PathRole).toString(), item->data(0, KindRole).toString(),
                      item->data(0, RunRole).toString());
  });
}

void ProjectTree::setProject(const project::Project* project) {
  project_ = project;
  refresh();
}

QTreeWidgetItem* ProjectTree::section(const QString& name) const {
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (topLevelItem(i)->data(0, PathRole).toString() == name) return topLevelItem(i);
  return nullptr;
}

void ProjectTree::refresh() {
  QSet<QString> collapsed;
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (!topLevelItem(i)->isExpanded()) collapsed << topLevelItem(i)->data(0, PathRole).toString();
  clear();
  if (!project_) return;
  const auto makeSection = [&](const QString& key, const QString& title, const char* iconName) {
    auto* s = new QTreeWidgetItem(this, {title});
    s->setData(0, PathRole, key);
    s->setData(0, KindRole, "section");
    s->setIcon(0, icon(iconName));
    QFont f = s->font(0);
    f.setBold(true);
    s->setFont(0, f);
    return s;
  };
  auto* logs = makeSection("logs", tr("Logs (%1)").arg(project_->logs().size()), "log");
  for (const auto& l : project_->logs()) fileItem(logs, q(project_->absolutePath(l.path)), "log", {});

  auto* runs = makeSection("runs", tr("Runs (%1)").arg(project_->runs().size()), "run-ok");
  for (auto it = project_->runs().rbegin(); it != project_->runs().rend(); ++it) {
    const project::RunRecord& r = *it;
    const QString id = q(r.id);
    auto* item = new QTreeWidgetItem(runs, {QString("%1 %2 — %3").arg(id, q(r.step), q(toString(r.status)))});
    item->setData(0, PathRole, q(project_->outputFolder(r)));
    item->setData(0, KindRole, "run");
    item->setData(0, RunRole, id);
    item->setIcon(0, iconOfStatus(r.status));
    QString tip = tr("started %1").arg(q(r.started));
    if (!r.finished.empty()) tip += tr("\nfinished %1").arg(q(r.finished));
    if (!r.error.empty()) tip += "\n" + q(r.error);
    item->setToolTip(0, tip);
    for (const auto& a : project_->outputs(r)) fileItem(item, q(a.path), q(toString(a.kind)), id);
  }
  // Every map with its versions, newest first: what a merge, a restore or a remap made.
  auto* mapSection = makeSection("maps", tr("Maps (%1)").arg(project_->maps().size()), "grid");
  for (const project::MapRecord& m : project_->maps()) {
    const QString kind = q(toString(m.kind));
    auto* mapItem = new QTreeWidgetItem(mapSection, {q(m.id)});
    mapItem->setData(0, PathRole, q(project_->absolutePath(m.current().path)));
    mapItem->setData(0, KindRole, kind);
    mapItem->setIcon(0, iconOfKind(kind));
    mapItem->setData(0, MapVersionRole, q(m.id + "@" + m.current().id));
    mapItem->setToolTip(0, tr("%1 versions; current %2").arg(m.versions.size()).arg(q(m.current().id)));
    for (auto v = m.versions.rbegin(); v != m.versions.rend(); ++v) {
      auto* item = fileItem(mapItem, q(project_->absolutePath(v->path)), kind, q(v->run));
      item->setData(0, MapVersionRole, q(m.id + "@" + v->id));
      QString text = q(v->id) + " " + q(v->operation);
      if (!v->run.empty()) text += tr(" (run %1)").arg(q(v->run));
      if (!v->parent.empty()) text += tr(" of %1").arg(q(v->parent));
      if (&*v == &m.current()) text += tr(" — current");
      // Where its human check stands, and whether it went to the vehicles.
      if (const auto* review = project_->reviewOf(m.id, v->id)) text += tr(" — review %1").arg(q(review->state()));
      const auto exported = std::count_if(project_->bundles().begin(), project_->bundles().end(),
                                          [&](const auto& b) { return b.map_id == m.id && b.version == v->id; });
      if (exported > 0) text += tr(" — exported");
      item->setText(0, text);
    }
  }
  // The last pipeline report (adit pipeline writes <project>/report/index.html): opens in the
  // system browser.
  const QString report = q(project_->folder()) + "/report/index.html";
  if (QFileInfo::exists(report)) {
    auto* reports = makeSection("reports", tr("Report"), "file");
    auto* item = fileItem(reports, report, "report", {});
    item->setText(0, tr("Pipeline report (%1)").arg(QFileInfo(report).lastModified().toString("yyyy-MM-dd hh:mm")));
  }
  for (int i = 0; i < topLevelItemCount(); ++i)
    topLevelItem(i)->setExpanded(!collapsed.contains(topLevelItem(i)->data(0, PathRole).toString()));
}

void ProjectTree::contextMenu(const QPoint& pos) {
  QTreeWidgetItem* item = itemAt(pos);
  if (!item) return;
  const QString path = item->data(0, PathRole).toString();
  const QString kind = item->data(0, KindRole).toString();
  const QString run = item->data(0, RunRole).toString();
  if (kind == "section") return;
  QMenu menu(this);
  menu.addAction(kind == "report" ? tr("Open in the browser") : tr("Open"), this,
                 [=] { emit openRequested(path, kind); });
  if (kind == "grid_map")
    menu.addAction(tr("Compare with the shown map"), this, [=] { emit openAsOverlayRequested(path); });
  if (kind == "run") menu.addAction(tr("Run again with these parameters"), this, [=] { emit rerunRequested(run); });
  const QString version = item->data(0, MapVersionRole).toString();
  if (kind == "grid_map" && !version.isEmpty()) {
    menu.addSeparator();
    const QString id = version.section('@', 0, 0), v = version.section('@', 1);
    for (const auto& [page, text] : {std::pair{"review", tr("Review and sign off %1")},
                                     {"zones", tr("Vehicle zones over %1")},
                                     {"merge", tr("Merge an update into %1")},
                                     {"bundle", tr("Export %1 as a bundle")}})
      menu.addAction(text.arg(version), this, [=] { emit workflowRequested(page, id, v); });
  }
  if (kind == "log" && run.isEmpty())
    menu.addAction(tr("Remove from project"), this, [=] { emit removeLogRequested(path); });
  menu.addSeparator();
  menu.addAction(tr("Copy path"), this, [=] { QApplication::clipboard()->setText(path); });
  menu.addAction(tr("Show in file manager"), this, [=] {
    const QFileInfo info(path);
    QDesktopServices::openUrl(QUrl::fromLocalFile(info.isDir() ? path : info.absolutePath()));
  });
  menu.exec(viewport()->mapToGlobal(pos));
}

}  // namespace adit::studio
