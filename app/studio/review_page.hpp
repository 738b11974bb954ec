#pragma once
// The Review tab: the human consistency check of a map version. The version (MapVersionBox)
// with its findings (engine/review, found by a run of the review step) in a list beside the
// map; a finding chosen zooms to it and shows its evidence and, when the project has a 3D map
// behind the version, the 3D map's wall band at the 2D LiDARs' height at that spot beside the
// grid. The engineer marks each finding accepted, fixed or noted, fixes the map with the edit
// tools (MapEditTools: undo / redo; applying them makes the map's next version) and signs the
// review off (name, role, statement), which is refused while blocking findings are open.

#include <QWidget>
#include <memory>

#include "app/studio/map_edit_tools.hpp"

class QDoubleSpinBox;
class QGraphicsItem;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QToolButton;
class QTreeWidget;

namespace adit::project {
class Project;
}
namespace adit::review {
struct Review;
struct Finding;
}  // namespace adit::review
namespace adit::widgets {
class GridMapView;
class Job;
}  // namespace adit::widgets

namespace adit::studio {

class MapVersionBox;
class PageHost;
class PointsItem;

class ReviewPage : public QWidget {
  Q_OBJECT
 public:
  explicit ReviewPage(PageHost* host, QWidget* parent = nullptr);
  ~ReviewPage() override;

  /// The project changed (or another one was opened): the version list and the shown review again.
  void refresh();
  /// Shows a version of a map with its review (if it has one). False when there is no such version.
  bool showVersion(const QString& mapId, const QString& version);
  QString mapId() const;
  QString version() const;
  /// The shown version's review (nullptr when it has none yet).
  const review::Review* shownReview() const;

  /// Finds the version's findings (a run of the review step, as a job); again for an unsigned review.
  widgets::Job* findFindings();
  /// Chooses a finding: the list, the zoom and the evidence. False for an unknown id.
  bool selectFinding(const QString& id);
  QString selectedFinding() const;
  /// Marks a finding (open, accepted, fixed, noted) with a note, saved in the project. False and
  /// the reason reported when refused (a signed review, "noted" without a note).
  bool markFinding(const QString& id, const QString& status, const QString& note);
  MapEditTools* editTools() const { return tools_; }
  /// The pending edits applied by a run of the edit step; returns the new version's id ("" when
  /// refused, reported), which the page then shows.
  QString applyEdits();
  /// Signs the shown version's review off. False and the reason reported when refused.
  bool signOff(const QString& name, const QString& role, const QString& statement);

  widgets::GridMapView* mapView() const { return map_; }
  /// The 3D map's wall band beside the grid (hidden when the project has no 3D map behind the version).
  widgets::GridMapView* wallBandView() const { return band_; }
  std::size_t wallBandPointsShown() const;
  /// What the state line says (the review's state, or why sign-off is blocked).
  QString stateText() const;
  QString evidenceText() const;

 private:
  void showReview();
  void showFindingOutlines();
  void showEvidence(const review::Finding* f);
  void loadWallBand();
  void previewEdits();
  void setDecisionEnabled();
  std::vector<std::string> findingsUnder(const review::MapEdit& e) const;

  PageHost* host_;
  MapVersionBox* versions_;
  QPushButton *find_, *apply_, *discard_, *sign_;
  QTreeWidget* findings_;
  QLabel *state_, *evidence_, *bandNote_;
  QLineEdit *note_, *name_, *role_;
  QPlainTextEdit* statement_;
  QList<QToolButton*> decisions_;
  QDoubleSpinBox* brush_;
  widgets::GridMapView* map_;
  widgets::GridMapView* band_;
  QWidget* bandPanel_ = nullptr;
  MapEditTools* tools_;
  struct Shown;
  std::unique_ptr<Shown> shown_;
  QList<QGraphicsItem*> outlines_;
  PointsItem* bandPoints_ = nullptr;
};

}  // namespace adit::studio
