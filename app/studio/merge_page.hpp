#pragma once
// The Merge tab: a map update after blasting, reviewed before it is taken. The engineer
// chooses the base version A and the update map B, gives the initial guess of B in A by
// dragging / rotating B over A (or from the update drive's localization on A), and runs the
// merge step. Then A, B and the result C side by side, or B over A with a blend slider; the
// changed regions outlined dashed with their areas; the alignment's correlation, overlap,
// omega and wall agreement, and the refusal reason when refused. A refused or wrong-looking
// alignment is re-run from a dragged guess, or merged anyway after looking (the reason is
// recorded). Accept keeps C as the current version; Reject restores A as a new version. The
// version history lists every merge, restore, edit and remap, and restores any of them.

#include <QPointF>
#include <QWidget>
#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QGraphicsItem;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QStackedWidget;
class QTreeWidget;

namespace adit::core {
struct Pose2;
}
namespace adit::widgets {
class GridMapView;
class Job;
}  // namespace adit::widgets

namespace adit::studio {

class MapVersionBox;
class PageHost;

class MergePage : public QWidget {
  Q_OBJECT
 public:
  explicit MergePage(PageHost* host, QWidget* parent = nullptr);
  ~MergePage() override;

  void refresh();
  /// The base A (a map version of the project) and the update B (a map file).
  bool setBase(const QString& mapId, const QString& version);
  bool setUpdate(const QString& mapYaml);
  /// B's placement in A [m, m, deg]: what dragging B does (drawn at once).
  void setGuess(double x, double y, double yawDeg);
  /// What a drag of B from `from` to `to` does (world [m]): moves it; with `rotate`, turns it
  /// about the middle of its footprint.
  void dragUpdate(const QPointF& from, const QPointF& to, bool rotate);
  double guessX() const;
  double guessY() const;
  double guessYawDeg() const;
  /// From a localize run of the update drive on A: its first pose.
  bool guessFromLocalization(const QString& runId);

  /// Runs the merge step from the guess; with `acceptReason`, merges even if refused (recorded).
  widgets::Job* runMerge(const QString& acceptReason = QString());
  /// A finished merge run of the project: A, B, C and the numbers.
  bool showMergeRun(const QString& runId);
  QString shownRun() const { return run_; }
  bool refused() const { return refused_; }
  /// B's placement found by the shown run [m, m, deg] (zeros when refused).
  QPointF foundShift() const { return found_shift_; }
  double foundYawDeg() const { return found_yaw_; }
  QString numbersText() const;
  /// Keeps C (the shown run's version) as the current version; false if it is not the current one.
  bool accept();
  /// Restores A (the shown run's base) as a new current version; returns its id.
  QString reject();
  /// Restores a version of the shown map as the current one (a new version); returns its id.
  QString restore(const QString& version);
  QStringList history() const;
  /// 0 = B over A (blend slider), 1 = A, B and C side by side.
  void setLayout(int mode);
  void setBlend(int percent);
  int changedRegionsShown() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void placeUpdate();
  void listHistory();
  void clearResult();

  PageHost* host_;
  MapVersionBox* base_;
  QComboBox* update_;
  QDoubleSpinBox *x_, *y_, *yaw_;
  QComboBox *fromRun_, *layout_;
  QLineEdit* acceptReason_;
  QPushButton *run_button_, *force_, *accept_, *reject_, *restore_, *drag_;
  QSlider* blend_;
  QLabel* numbers_;
  QStackedWidget* views_;
  widgets::GridMapView *overlay_, *a_, *b_, *c_;
  QTreeWidget* history_;
  QList<QGraphicsItem*> regions_;  // outlines and labels, on the overlay and on C
  int regionCount_ = 0;
  QString map_id_, base_version_, run_;
  bool refused_ = false;
  QPointF found_shift_;
  double found_yaw_ = 0;
  QPointF updateCentre_;  // middle of B's footprint in B's own frame [m]
  bool dragging_ = false, rotating_ = false;
  QPointF dragFrom_;
};

}  // namespace adit::studio
