#pragma once
// GridMapView: a 2D occupancy grid map in world coordinates (x right, y up, metres), with
// layers that can be shown, hidden and faded: the map's occupancy, its probability in
// colour, another version of the map (the truth, or the map before a blast) as an
// overlay of its occupied cells, trajectories, and keepout / speed zones when a map has
// them. Mouse: wheel zooms about the cursor, drag pans, the measure tool drags a
// distance; the cursor's world and cell coordinates are reported. QGraphicsView based
// (no OpenGL), so it renders offscreen.

#include <QColor>
#include <QPointF>
#include <QTransform>
#include <QWidget>
#include <memory>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/core/trajectory.hpp"

class QGraphicsScene;
class QGraphicsView;
class QGraphicsItem;
class QGraphicsPixmapItem;
class QToolButton;

namespace adit::widgets {

class LayerList;

class GridMapView : public QWidget {
  Q_OBJECT
 public:
  /// Pose: press at a position and drag towards the heading (a localization's start pose).
  enum class Tool { Navigate, Measure, Pose };
  struct Zone {
    enum class Kind { Keepout, Speed };
    Kind kind = Kind::Keepout;
    std::vector<QPointF> polygon;  ///< world [m]
    double speed_limit_kmh = 0;    ///< Speed zones
    QString name;
  };

  explicit GridMapView(QWidget* parent = nullptr);
  ~GridMapView() override;

  /// The map (replaces the previous one; keeps the view if the extent is the same).
  void setMap(const core::GridMap& map, const QString& name);
  /// Another version of the map shown over it (the truth, the map before a blast).
  void setOverlay(const core::GridMap& map, const QString& name, const QColor& colour = QColor(230, 40, 120));
  void clearOverlay();
  /// Draws the other version moved by a planar transform of the world (a merge's guess of B in A).
  void setOverlayPlacement(const QTransform& view_T_overlay);
  /// Returns the layer's id ("trajectory:N"; "" for an empty trajectory).
  QString addTrajectory(const core::Trajectory& t, const QString& name, const QColor& colour);
  /// Where a trajectory layer is drawn, in world coordinates [m] (null when no such layer).
  QRectF layerBounds(const QString& id) const;
  /// Draws a trajectory layer moved by a planar transform of the world (its frame -> the map's).
  void setLayerPlacement(const QString& id, const QTransform& view_T_layer);
  void clearTrajectories();
  /// Removes a trajectory, the other version or the zones (the map itself stays).
  void removeLayer(const QString& id);
  void setZones(const std::vector<Zone>& zones);
  void clear();
  bool hasMap() const { return map_ != nullptr; }
  const core::GridMap* map() const { return map_.get(); }
  QString mapName() const { return map_name_; }

  /// Layer ids: "occupancy", "probability", "overlay", "zones", and "trajectory:N" for each
  /// trajectory (one layer each, with its colour).
  QStringList layers() const;
  void setLayerVisible(const QString& id, bool visible);
  bool isLayerVisible(const QString& id) const;
  void setLayerOpacity(const QString& id, double opacity);
  double layerOpacity(const QString& id) const;
  LayerList* layerList() const { return layerList_; }

  void fitToWindow();
  /// One map cell per screen pixel.
  void zoomOneToOne();
  void zoomBy(double factor);
  /// Shows a region of the world [m] (a review finding with a margin).
  void zoomToRect(const QRectF& world);
  double pixelsPerCell() const;

  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  /// Measures between two world points (the measure tool does this on drag) [m].
  double measure(const QPointF& a, const QPointF& b);
  void clearMeasurement();

  QGraphicsView* view() const;
  /// View pixel <-> world [m].
  QPointF worldAt(const QPoint& viewPos) const;
  QPoint viewPosOf(const QPointF& world) const;
  /// The cell under a world point; false outside the map.
  bool cellAt(const QPointF& world, int& cx, int& cy) const;
  /// What the view shows, as an image.
  QImage renderImage() const;

 signals:
  /// value: cell occupancy (0..100, -1 unknown), meaningful when inside.
  void cursorMoved(const QPointF& world, int cellX, int cellY, int value, bool inside);
  void measured(double distance_m);
  /// The pose tool set a pose: position [m] and heading [deg] in the map's frame.
  void poseSet(double x, double y, double yaw_deg);

 private:
  class View;
  void applyLayer(const QString& id);
  QList<QGraphicsItem*> itemsOf(const QString& id) const;
  void addLayerRow(const QString& id, const QString& name);
  /// Picks the occupancy image for the zoom: below one pixel per cell a reduced one whose
  /// walls stay visible (core::reducedForDisplay).
  void updateDetail();

  QGraphicsScene* scene_;
  View* view_;
  LayerList* layerList_;
  QToolButton* measureButton_;
  QToolButton* poseButton_;
  QList<QGraphicsItem*> pose_;  // the arrow the pose tool draws
  void showPose(const QPointF& from, const QPointF& to);
  std::unique_ptr<core::GridMap> map_;
  QString map_name_;
  QGraphicsPixmapItem* occupancy_ = nullptr;
  int occupancyLevel_ = 0;  ///< the shown image has 2^level x 2^level cells per pixel
  QGraphicsPixmapItem* probability_ = nullptr;
  QGraphicsPixmapItem* overlay_ = nullptr;
  QTransform overlayImageToWorld_;                      // the other version's pixels to its own world [m]
  QHash<QString, QList<QGraphicsItem*>> trajectories_;  // by layer id
  int trajectoryCount_ = 0;
  QList<QGraphicsItem*> zones_;
  QList<QGraphicsItem*> measurement_;
  QHash<QString, bool> visible_;
  QHash<QString, double> opacity_;
  Tool tool_ = Tool::Navigate;
};

}  // namespace adit::widgets
