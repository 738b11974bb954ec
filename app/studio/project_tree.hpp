#pragma once
// ProjectTree: what a commissioning project holds, as a tree: its logs, its runs (status,
// step and start time, with the files each run wrote) and its maps with their versions
// (newest first: operation, run, parent). It shows a project::Project and never changes it: opening, removing and
// re-running are requests the main window carries out. Missing log files are marked.

#include <QTreeWidget>

namespace adit::project {
class Project;
}

namespace adit::studio {

class ProjectTree : public QTreeWidget {
  Q_OBJECT
 public:
  /// Item data roles: the item's absolute path, its project::ArtifactKind name (or
  /// "run" / "section"), for runs and their outputs the run id, for maps and their versions
  /// "map@version" (a map: its current one).
  enum Role { PathRole = Qt::UserRole, KindRole, RunRole, MapVersionRole };

  explicit ProjectTree(QWidget* parent = nullptr);

  /// Shows `project` (nullptr: nothing); call again after the project changed.
  void setProject(const project::Project* project);
  void refresh();
  QTreeWidgetItem* section(const QString& name) const;  ///< "logs", "runs", "maps", "reports"

 signals:
  /// Double click / Enter on a file, or "Open" from the context menu (kind "report": the
  /// pipeline report's index.html, for the system browser).
  void openRequested(const QString& path, const QString& kind);
  void openAsOverlayRequested(const QString& path);
  void removeLogRequested(const QString& path);
  void rerunRequested(const QString& runId);
  /// A map version's context menu: "review", "zones", "merge" (as base A) or "bundle".
  void workflowRequested(const QString& page, const QString& mapId, const QString& version);
  /// The selection changed to an item (nullptr-like empty strings when none).
  void itemSelected(const QString& path, const QString& kind, const QString& runId);

 private:
  void contextMenu(const QPoint& pos);
  const project::Project* project_ = nullptr;
};

}  // namespace adit::studio
