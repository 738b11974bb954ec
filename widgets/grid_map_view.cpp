#include "widgets/grid_map_view.hpp"

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QScrollBar>
#include <QSplitter>
#include <QToolButton>
#include <QTransform>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <cmath>

#include "engine/core/grid_map_reduce.hpp"
#include "widgets/grid_map_images.hpp"
#include "widgets/icons.hpp"
#include "widgets/layer_list.hpp"

namespace adit::widgets {
namespace {

const char* const kLayerNames[][2] = {{"occupancy", "Occupancy"},
                                      {"probability", "Probability"},
                                      {"overlay", "Other version"},
                                      {"zones", "Keepout / speed zones"}};

QGraphicsSimpleTextItem* label(QGraphicsScene* scene, const QString& text, const QPointF& at, const QColor& colour) {
  auto* t = scene->addSimpleText(text);
  t->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  t->setBrush(colour);
  t->setPos(at);
  t->setZValue(30);
  return t;
}

}  // namespace

// The graphics view: zoom about the cursor, pan by dragging, cursor reports, measuring.
class GridMapView::View : public QGraphicsView {
 public:
  View(QGraphicsScene* scene, GridMapView* owner) : QGraphicsView(scene), owner_(owner) {
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setMouseTracking(true);
    setBackgroundBrush(QColor(60, 63, 68));
    setRenderHint(QPainter::SmoothPixmapTransform, false);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setObjectName("gridView");
    scale(1, -1);  // world y up
  }

 protected:
  void wheelEvent(QWheelEvent* e) override {
    owner_->zoomBy(std::pow(1.25, e->angleDelta().y() / 120.0));
    e->accept();
  }
  void mousePressEvent(QMouseEvent* e) override {
    if (owner_->tool_ == Tool::Measure && e->button() == Qt::LeftButton) {
      start_ = mapToScene(e->pos());
      measuring_ = true;
      owner_->measure(start_, start_);
      return;
    }
    if (owner_->tool_ == Tool::Pose && e->button() == Qt::LeftButton) {
      start_ = mapToScene(e->pos());
      posing_ = true;
      owner_->showPose(start_, start_);
      return;
    }
    QGraphicsView::mousePressEvent(e);
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    const QPointF w = mapToScene(e->pos());
    int cx = 0, cy = 0;
    const bool inside = owner_->cellAt(w, cx, cy);
    emit owner_->cursorMoved(w, cx, cy, inside ? owner_->map_->at(cx, cy) : -1, inside);
    if (measuring_) {
      owner_->measure(start_, w);
      return;
    }
    if (posing_) {
      owner_->showPose(start_, w);
      return;
    }
    QGraphicsView::mouseMoveEvent(e);
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (measuring_ && e->button() == Qt::LeftButton) {
      measuring_ = false;
      emit owner_->measured(owner_->measure(start_, mapToScene(e->pos())));
      return;
    }
    if (posing_ && e->button() == Qt::LeftButton) {
      posing_ = false;
      const QPointF end = mapToScene(e->pos());
      owner_->showPose(start_, end);
      // A click without a drag keeps heading 0 (along +x).
      const QPointF d = end - start_;
      const double yaw = std::hypot(d.x(), d.y()) > 1e-6 ? std::atan2(d.y(), d.x()) * 180.0 / M_PI : 0.0;
      emit owner_->poseSet(start_.x(), start_.y(), yaw);
      return;
    }
    QGraphicsView::mouseReleaseEvent(e);
  }

 private:
  GridMapView* owner_;
  QPointF start_;
  bool measuring_ = false;
  bool posing_ = false;
};

GridMapView::GridMapView(QWidget* parent)
    : QWidget(parent),
      scene_(new QGraphicsScene(this)),
      layerList_(new LayerList),
      measureButton_(new QToolButton),
      poseButton_(new QToolButton) {
  view_ = new View(scene_, this);
  for (const auto& l : kLayerNames) {
    visible_[l[0]] = QString(l[0]) != "probability";
    opacity_[l[0]] = QString(l[0]) == "overlay" ? 0.8 : QString(l[0]) == "zones" ? 0.5 : 1.0;
  }
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  const auto button = [&](const QString& iconName, const QString& tip, const QString& name, auto slot) {
    auto* b = new QToolButton;
    b->setIcon(icon(iconName));
    b->setToolTip(tip);
    b->setObjectName(name);
    b->setAutoRaise(true);
    connect(b, &QToolButton::clicked, this, slot);
    bar->addWidget(b);
    return b;
  };
  button("zoom-fit", tr("Fit the map to the window"), "fit", [this] { fitToWindow(); });
  button("zoom-1to1", tr("One cell per screen pixel"), "oneToOne", [this] { zoomOneToOne(); });
  button("zoom-in", tr("Zoom in"), "zoomIn", [this] { zoomBy(1.5); });
  button("zoom-out", tr("Zoom out"), "zoomOut", [this] { zoomBy(1 / 1.5); });
  measureButton_->setIcon(icon("measure"));
  measureButton_->setToolTip(tr("Measure a distance: drag from one point to another"));
  measureButton_->setObjectName("measure");
  measureButton_->setCheckable(true);
  measureButton_->setAutoRaise(true);
  connect(measureButton_, &QToolButton::toggled, this,
          [this](bool on) { setTool(on ? Tool::Measure : Tool::Navigate); });
  bar->addWidget(measureButton_);
  poseButton_->setIcon(icon("navigate"));
  poseButton_->setToolTip(
      tr("Set a pose (the start of a localization): press at the position, drag towards the heading"));
  poseButton_->setObjectName("setPose");
  poseButton_->setCheckable(true);
  poseButton_->setAutoRaise(true);
  connect(poseButton_, &QToolButton::toggled, this, [this](bool on) { setTool(on ? Tool::Pose : Tool::Navigate); });
  bar->addWidget(poseButton_);
  bar->addStretch(1);

  auto* split = new QSplitter;
  split->addWidget(view_);
  split->addWidget(layerList_);
  split->setStretchFactor(0, 1);
  split->setSizes({800, 170});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(split, 1);
  connect(layerList_, &LayerList::visibilityChanged, this, &GridMapView::setLayerVisible);
  connect(layerList_, &LayerList::opacityChanged, this, &GridMapView::setLayerOpacity);
  connect(layerList_, &LayerList::removeRequested, this, &GridMapView::removeLayer);
}

GridMapView::~GridMapView() = default;

void GridMapView::addLayerRow(const QString& id, const QString& name) {
  const bool removable = id == "overlay" || id == "zones";  // the map itself goes with Close
  layerList_->setLayer(id, name, visible_.value(id), opacity_.value(id), true, QColor(), removable);
}

void GridMapView::setMap(const core::GridMap& map, const QString& name) {
  const bool sameExtent = map_ && map_->width == map.width && map_->height == map.height &&
                          map_->resolution == map.resolution && map_->origin.x == map.origin.x &&
                          map_->origin.y == map.origin.y;
  map_ = std::make_unique<core::GridMap>(map);
  map_name_ = name;
  delete occupancy_;
  delete probability_;
  occupancy_ = scene_->addPixmap(QPixmap::fromImage(occupancyImage(map)));
  occupancyLevel_ = 0;
  probability_ = scene_->addPixmap(QPixmap::fromImage(probabilityImage(map)));
  for (QGraphicsPixmapItem* item : {occupancy_, probability_}) {
    item->setTransform(imageToWorld(map));
    item->setTransformationMode(Qt::FastTransformation);
    item->setShapeMode(QGraphicsPixmapItem::BoundingRectShape);
  }
  occupancy_->setZValue(0);
  probability_->setZValue(1);
  addLayerRow("occupancy", tr("Occupancy: %1").arg(name));
  addLayerRow("probability", tr("Probability: %1").arg(name));
  applyLayer("occupancy");
  applyLayer("probability");
  const double r = map.resolution;
  const QRectF extent(map.origin.x, map.origin.y, map.width * r, map.height * r);
  scene_->setSceneRect(extent.adjusted(-extent.width(), -extent.height(), extent.width(), extent.height()));
  if (!sameExtent) fitToWindow();
  updateDetail();
}

void GridMapView::updateDetail() {
  if (!map_ || !occupancy_) return;
  // Below one screen pixel per cell, a reduced image where a wall cell wins its pixel.
  int level = 0;
  for (double ppc = pixelsPerCell(); ppc < 1.0 && level < 12; ppc *= 2) ++level;
  if (level == occupancyLevel_) return;
  occupancyLevel_ = level;
  if (level == 0) {
    occupancy_->setPixmap(QPixmap::fromImage(occupancyImage(*map_)));
    occupancy_->setTransform(imageToWorld(*map_));
    return;
  }
  const core::GridMap reduced = core::reducedForDisplay(*map_, 1 << level);
  occupancy_->setPixmap(QPixmap::fromImage(occupancyImage(reduced)));
  occupancy_->setTransform(imageToWorld(reduced));
}

void GridMapView::setOverlay(const core::GridMap& map, const QString& name, const QColor& colour) {
  delete overlay_;
  overlay_ = scene_->addPixmap(QPixmap::fromImage(overlayImage(map, colour)));
  overlayImageToWorld_ = imageToWorld(map);
  overlay_->setTransform(imageToWorld(map));
  overlay_->setTransformationMode(Qt::FastTransformation);
  overlay_->setZValue(2);
  addLayerRow("overlay", tr("Other version: %1").arg(name));
  applyLayer("overlay");
}

void GridMapView::clearOverlay() {
  delete overlay_;
  overlay_ = nullptr;
  layerList_->removeLayer("overlay");
}

QString GridMapView::addTrajectory(const core::Trajectory& t, const QString& name, const QColor& colour) {
  if (t.empty()) return {};
  QPainterPath path;
  const auto& p0 = t[0].pose.translation();
  path.moveTo(p0.x(), p0.y());
  for (const auto& p : t.poses()) path.lineTo(p.pose.translation().x(), p.pose.translation().y());
  QPen pen(colour, 2);
  pen.setCosmetic(true);
  auto* item = scene_->addPath(path, pen);
  item->setZValue(10);
  item->setToolTip(name);
  auto* start = scene_->addEllipse(-4, -4, 8, 8, QPen(Qt::white), QBrush(colour));
  start->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  start->setPos(p0.x(), p0.y());
  start->setData(0, QPointF(p0.x(), p0.y()));  // where it is in the trajectory's own frame
  start->setZValue(11);
  // One layer per trajectory, with its colour as the legend and a switch of its own.
  const QString id = QString("trajectory:%1").arg(++trajectoryCount_);
  trajectories_[id] = {item, start};
  visible_[id] = true;
  opacity_[id] = 1.0;
  layerList_->setLayer(id, name, true, 1.0, true, colour, true);
  applyLayer(id);
  return id;
}

QRectF GridMapView::layerBounds(const QString& id) const {
  QRectF r;
  for (QGraphicsItem* item : trajectories_.value(id))
    if (!item->data(0).isValid()) r |= item->sceneBoundingRect();  // the path, not the start dot
  return r;
}

void GridMapView::setLayerPlacement(const QString& id, const QTransform& view_T_layer) {
  for (QGraphicsItem* item : trajectories_.value(id)) {
    const QVariant own = item->data(0);
    if (own.isValid())
      item->setPos(view_T_layer.map(own.toPointF()));  // the start dot keeps its size on screen
    else
      item->setTransform(view_T_layer);
  }
}

void GridMapView::clearTrajectories() {
  for (auto it = trajectories_.begin(); it != trajectories_.end(); ++it) {
    qDeleteAll(it.value());
    layerList_->removeLayer(it.key());
  }
  trajectories_.clear();
}

void GridMapView::removeLayer(const QString& id) {
  if (trajectories_.contains(id)) {
    qDeleteAll(trajectories_.take(id));
    layerList_->removeLayer(id);
  } else if (id == "overlay") {
    clearOverlay();
  } else if (id == "zones") {
    setZones({});
  }
}

void GridMapView::setZones(const std::vector<Zone>& zones) {
  qDeleteAll(zones_);
  zones_.clear();
  for (const Zone& z : zones) {
    QPolygonF poly;
    for (const QPointF& p : z.polygon) poly << p;
    const bool keepout = z.kind == Zone::Kind::Keepout;
    const QColor c = keepout ? QColor(220, 30, 30) : QColor(255, 150, 0);
    QPen pen(c, 2);
    pen.setCosmetic(true);
    QColor fill = c;
    fill.setAlpha(110);
    auto* item = scene_->addPolygon(poly, pen, QBrush(fill));
    item->setZValue(5);
    item->setToolTip(z.name);
    zones_ << item;
    const QString text = keepout ? tr("keepout %1").arg(z.name) : tr("%1 km/h %2").arg(z.speed_limit_kmh).arg(z.name);
    zones_ << label(scene_, text.trimmed(), poly.boundingRect().center(), Qt::white);
  }
  if (zones.empty()) {
    layerList_->removeLayer("zones");
    return;
  }
  addLayerRow("zones", tr("Keepout / speed zones (%1)").arg(zones.size()));
  applyLayer("zones");
}

void GridMapView::clear() {
  clearMeasurement();
  qDeleteAll(pose_);
  pose_.clear();
  clearTrajectories();
  setZones({});
  clearOverlay();
  delete occupancy_;
  delete probability_;
  occupancy_ = probability_ = nullptr;
  layerList_->removeLayer("occupancy");
  layerList_->removeLayer("probability");
  map_.reset();
  map_name_.clear();
}

QStringList GridMapView::layers() const { return layerList_->layerIds(); }

QList<QGraphicsItem*> GridMapView::itemsOf(const QString& id) const {
  if (id == "occupancy" && occupancy_) return {occupancy_};
  if (id == "probability" && probability_) return {probability_};
  if (id == "overlay" && overlay_) return {overlay_};
  if (trajectories_.contains(id)) return trajectories_.value(id);
  if (id == "zones") return zones_;
  return {};
}

void GridMapView::applyLayer(const QString& id) {
  for (QGraphicsItem* item : itemsOf(id)) {
    item->setVisible(visible_.value(id));
    item->setOpacity(opacity_.value(id, 1.0));
  }
  layerList_->showState(id, visible_.value(id), opacity_.value(id, 1.0));
}

void GridMapView::setLayerVisible(const QString& id, bool visible) {
  visible_[id] = visible;
  applyLayer(id);
}

bool GridMapView::isLayerVisible(const QString& id) const { return visible_.value(id); }

void GridMapView::setLayerOpacity(const QString& id, double opacity) {
  opacity_[id] = std::clamp(opacity, 0.0, 1.0);
  applyLayer(id);
}

double GridMapView::layerOpacity(const QString& id) const { return opacity_.value(id, 1.0); }

void GridMapView::fitToWindow() {
  if (!map_) return;
  const double r = map_->resolution;
  view_->fitInView(QRectF(map_->origin.x, map_->origin.y, map_->width * r, map_->height * r), Qt::KeepAspectRatio);
  updateDetail();
}

void GridMapView::zoomToRect(const QRectF& world) {
  view_->fitInView(world.normalized(), Qt::KeepAspectRatio);
  updateDetail();
}

void GridMapView::setOverlayPlacement(const QTransform& view_T_overlay) {
  if (overlay_) overlay_->setTransform(overlayImageToWorld_ * view_T_overlay);
}

double GridMapView::pixelsPerCell() const {
  if (!map_) return 1;
  return std::abs(view_->transform().m11()) * map_->resolution;
}

void GridMapView::zoomOneToOne() {
  if (!map_) return;
  const double s = 1.0 / map_->resolution;
  const QPointF centre = view_->mapToScene(view_->viewport()->rect().center());
  view_->setTransform(QTransform::fromScale(s, -s));
  view_->centerOn(centre);
  updateDetail();
}

void GridMapView::zoomBy(double factor) {
  const double next = std::abs(view_->transform().m11()) * factor;
  if (next < 1e-3 || next > 1e4) return;  // px per metre
  view_->scale(factor, factor);
  updateDetail();
}

void GridMapView::setTool(Tool tool) {
  tool_ = tool;
  view_->setDragMode(tool == Tool::Navigate ? QGraphicsView::ScrollHandDrag : QGraphicsView::NoDrag);
  view_->viewport()->setCursor(tool == Tool::Navigate ? Qt::OpenHandCursor : Qt::CrossCursor);
  const QSignalBlocker block(measureButton_), blockPose(poseButton_);
  measureButton_->setChecked(tool == Tool::Measure);
  poseButton_->setChecked(tool == Tool::Pose);
}

double GridMapView::measure(const QPointF& a, const QPointF& b) {
  clearMeasurement();
  const double d = std::hypot(b.x() - a.x(), b.y() - a.y());
  QPen pen(QColor(0, 200, 255), 2);
  pen.setCosmetic(true);
  auto* line = scene_->addLine(QLineF(a, b), pen);
  line->setZValue(29);
  measurement_ << line << label(scene_, QString("%1 m").arg(d, 0, 'f', 2), (a + b) / 2, QColor(0, 220, 255));
  return d;
}

void GridMapView::clearMeasurement() {
  qDeleteAll(measurement_);
  measurement_.clear();
}

QGraphicsView* GridMapView::view() const { return view_; }

QPointF GridMapView::worldAt(const QPoint& viewPos) const { return view_->mapToScene(viewPos); }
QPoint GridMapView::viewPosOf(const QPointF& world) const { return view_->mapFromScene(world); }

bool GridMapView::cellAt(const QPointF& world, int& cx, int& cy) const {
  if (!map_) return false;
  cx = static_cast<int>(std::floor((world.x() - map_->origin.x) / map_->resolution));
  cy = static_cast<int>(std::floor((world.y() - map_->origin.y) / map_->resolution));
  return map_->inside(cx, cy);
}

QImage GridMapView::renderImage() const { return view_->viewport()->grab().toImage(); }

void GridMapView::showPose(const QPointF& from, const QPointF& to) {
  qDeleteAll(pose_);
  pose_.clear();
  QPen pen(QColor(255, 0, 200), 3);
  pen.setCosmetic(true);
  auto* dot = scene_->addEllipse(-6, -6, 12, 12, QPen(Qt::white), QBrush(QColor(255, 0, 200)));
  dot->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  dot->setPos(from);
  dot->setZValue(40);
  pose_ << dot;
  if (to != from) {
    auto* line = scene_->addLine(QLineF(from, to), pen);
    line->setZValue(40);
    pose_ << line;
  }
}

}  // namespace adit::widgets
