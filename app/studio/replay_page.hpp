#pragma once
// The Replay tab: a localize run played back on its map. A timeline (play / pause, scrub,
// speed) with the run's events as marks and its state (localized, uncertain, lost, map
// disagreement) as colour; on the map the particle cloud and the scan of the nearest recorded
// frame (replay.bin), the estimate with its 95 % covariance ellipse, the ground truth when the
// run was given one, and both paths as layers. The map's pose tool chooses a start pose for a
// new localize run (poseChosen).

#include <QWidget>
#include <memory>

#include "engine/project/project.hpp"

class QCheckBox;
class QComboBox;
class QElapsedTimer;
class QGraphicsEllipseItem;
class QGraphicsPathItem;
class QLabel;
class QTimer;
class QToolButton;

namespace adit::report {
class LocalizationReplay;
}
namespace adit::widgets {
class GridMapView;
class TimelineBar;
}  // namespace adit::widgets

namespace adit::studio {

class PointsItem;

class ReplayPage : public QWidget {
  Q_OBJECT
 public:
  explicit ReplayPage(QWidget* parent = nullptr);
  ~ReplayPage() override;

  /// A project's localize run (its map and truth as the project stores them now). False, and
  /// the reason on the page, for another step or files that cannot be read.
  bool showRun(const project::RunRecord& run, const project::Project& project);
  /// A localize output folder (`adit localize --out DIR`).
  bool showFolder(const QString& folder);
  void clear();
  bool hasRun() const { return replay_ != nullptr; }
  QString runName() const { return run_name_; }

  void setTime(double t);
  double time() const { return t_; }
  double duration() const;
  void play();
  void pause();
  bool playing() const;
  void setSpeed(double factor);
  double speed() const { return speed_; }

  widgets::GridMapView* mapView() const { return map_; }
  widgets::TimelineBar* timeline() const { return timeline_; }
  const report::LocalizationReplay* replay() const { return replay_.get(); }
  /// What the page shows at the current time (the status line).
  QString statusText() const;
  /// The drawn estimate, particles and scan, for tests.
  QPointF estimateShownAt() const;
  std::size_t particlesShown() const;
  std::size_t scanPointsShown() const;
  bool truthShown() const;

 signals:
  /// The map's pose tool chose a start pose [m, m, deg] on the replay's map.
  void poseChosen(const QString& mapPath, double x, double y, double yawDeg);

 private:
  bool load(const QString& folder, const std::string& map, const std::string& truth, const QString& name);
  void showFailure(const QString& message);
  void tick();
  void redraw();

  widgets::GridMapView* map_;
  widgets::TimelineBar* timeline_;
  QToolButton* play_;
  QComboBox* speedBox_;
  QLabel *time_, *status_, *note_;
  QCheckBox *showParticles_, *showScan_, *showTruth_, *follow_;
  QTimer* timer_;
  std::unique_ptr<QElapsedTimer> clock_;
  std::unique_ptr<report::LocalizationReplay> replay_;
  QString run_name_;
  PointsItem *particles_ = nullptr, *scan_ = nullptr;
  QGraphicsPathItem *estimate_ = nullptr, *truth_ = nullptr;
  QGraphicsEllipseItem* ellipse_ = nullptr;
  double t_ = 0, speed_ = 1;
};

}  // namespace adit::studio
