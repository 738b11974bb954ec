#pragma once
// CloudView: the 3D view (VTK in a QVTKOpenGLNativeWidget). It shows point-cloud maps
// coloured by height (the papers' figures) or intensity with a colour bar, trajectories
// (odometry, optimised, corrected, ground truth) as lines coloured by kind or by time,
// and labelled markers; top, side and free camera presets. Large clouds keep an
// interactive frame rate through their voxel overview (CloudData): the view draws the
// overview while the camera moves, and once it has been still for a moment the full cloud
// part by part over it (CloudRefiner), so that no frame blocks the event loop for long.
// Picking: in the pick tool a click reports the point's coordinates; in the measure tool
// two clicks give the distance between two points.

#include <QColor>
#include <QVector3D>
#include <QWidget>
#include <limits>
#include <memory>
#include <vector>

#include "engine/core/trajectory.hpp"
#include "widgets/cloud_data.hpp"

class QBoxLayout;
class QVTKOpenGLNativeWidget;
class vtkRenderer;
class vtkRenderWindow;

namespace adit::widgets {

class LayerList;

class CloudView : public QWidget {
  Q_OBJECT
 public:
  enum class ColorMode { Height, Intensity };
  enum class Camera { Top, Side, Free };
  enum class Tool { Navigate, Pick, Measure };
  /// Auto: overview while moving, full when still. The others force one (benchmarks).
  enum class Lod { Auto, AlwaysFull, AlwaysOverview };
  enum class TrajectoryKind { Odometry, Optimised, Corrected, GroundTruth, Other };
  struct Marker {
    QVector3D position;  ///< [m]
    QString label;
  };

  explicit CloudView(QWidget* parent = nullptr);
  ~CloudView() override;

  /// Adds a cloud layer (replaces one with the same id) and frames the scene if it was empty.
  void setCloud(const QString& id, std::shared_ptr<CloudData> data, bool visible = true);
  void addTrajectory(const QString& id, const QString& name, const core::Trajectory& t, TrajectoryKind kind);
  void setMarkers(const std::vector<Marker>& markers);
  /// Draws a cloud or trajectory layer moved by view_T_layer (its frame -> the view's).
  void setLayerTransform(const QString& id, const core::Pose3& view_T_layer);
  void removeLayer(const QString& id);
  void clear();
  QStringList layerIds() const;
  void setLayerVisible(const QString& id, bool visible);
  bool isLayerVisible(const QString& id) const;
  bool isEmpty() const;
  /// Total points of the visible clouds.
  std::size_t visiblePoints() const;

  void setColorMode(ColorMode mode);
  ColorMode colorMode() const { return color_mode_; }
  /// A shown cloud has an intensity field (colouring by intensity is offered only then).
  bool hasIntensity() const;
  void setTrajectoryTimeColoring(bool on);
  bool trajectoryTimeColoring() const { return time_coloring_; }
  void setPointSize(int px);
  void setCamera(Camera preset);
  /// Frames everything visible, keeping the view direction.
  void resetCamera();
  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  void setLod(Lod lod);
  /// Whether the image is less than the full cloud now (while moving, until the parts are
  /// drawn, or forced).
  bool showingOverview() const { return showing_overview_; }
  /// Share of the visible clouds' points in the image (1 once fully drawn).
  double refinedShare() const;
  /// The part-by-part drawing (its step times, for benchmarks).
  const class CloudRefiner& refiner() const;
  /// Delay after the last camera move before the full cloud is drawn [ms].
  void setStillDelay(int ms);

  /// Picks the cloud point nearest to the ray through a view pixel (Qt coordinates, origin
  /// top-left). False if no cloud point is near.
  bool pickAt(const QPoint& viewPos, QVector3D& out);
  /// The last picked point's layer (its shown name) and intensity (NaN when the cloud has none).
  struct PickInfo {
    QString layer;
    double intensity = std::numeric_limits<double>::quiet_NaN();
  };
  const PickInfo& lastPick() const { return last_pick_; }
  /// As the measure tool does after two picks; returns the distance [m].
  double measure(const QVector3D& a, const QVector3D& b);
  void clearPicks();

  void render();
  /// The rendered view as an image (renders first).
  QImage grabImage();
  vtkRenderWindow* renderWindow() const;
  vtkRenderer* renderer() const;
  QVTKOpenGLNativeWidget* vtkWidget() const { return vtk_; }
  LayerList* layerList() const { return layers_; }

  static QColor colorOf(TrajectoryKind kind);
  /// "odometry", "optimised", "corrected", "ground truth", "trajectory".
  static QString nameOf(TrajectoryKind kind);

 signals:
  void pointPicked(const QVector3D& p);
  void distanceMeasured(double distance_m, const QVector3D& a, const QVector3D& b);
  /// Interaction started / the view is still again (LOD switches).
  void lodChanged(bool overview);

 private:
  struct Impl;
  void buildToolbar(QBoxLayout* layout);
  void updateColoring();
  void updateLegend();
  void showOverview(bool overview);
  void updateStatus();
  bool anyLargeShown() const;
  /// Which actors the main renderer holds and which parts the refiner draws, for the LOD mode.
  void placeActors();
  void onClick(const QPoint& pos);
  std::unique_ptr<Impl> d_;
  QVTKOpenGLNativeWidget* vtk_;
  LayerList* layers_;
  ColorMode color_mode_ = ColorMode::Height;
  PickInfo last_pick_;
  bool time_coloring_ = false;
  Tool tool_ = Tool::Navigate;
  Lod lod_ = Lod::Auto;
  bool showing_overview_ = false;
  QVector<QVector3D> picks_;
};

}  // namespace adit::widgets
