#include "app/studio/zone_editor.hpp"

#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QUndoStack>
#include <cmath>

#include "app/studio/replay_items.hpp"
#include "engine/bundle/masks.hpp"
#include "engine/core/error.hpp"
#include "widgets/grid_map_images.hpp"
#include "widgets/grid_map_view.hpp"

namespace adit::studio {
namespace {

constexpr double kSnapPixels = 8;

QPointF pt(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
double dist(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

QPolygonF polygonOf(const bundle::Zone& z) {
  QPolygonF p;
  for (const Eigen::Vector2d& v : z.polygon) p << pt(v);
  return p;
}

QGraphicsSimpleTextItem* addLabel(QGraphicsScene* s, const QString& text, const QPointF& at, const QColor& c) {
  auto* t = s->addSimpleText(text);
  t->setBrush(c);
  t->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  t->setPos(at);
  t->setZValue(12);
  return t;
}

}  // namespace

class ZoneSetCommand : public QUndoCommand {
 public:
  ZoneSetCommand(ZoneEditor* e, bundle::ZoneSet before, bundle::ZoneSet after, const QString& text)
      : QUndoCommand(text), editor_(e), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { editor_->set(after_); }
  void undo() override { editor_->set(before_); }

 private:
  ZoneEditor* editor_;
  bundle::ZoneSet before_, after_;
};

ZoneEditor::ZoneEditor(widgets::GridMapView* view, QObject* parent)
    : QObject(parent), view_(view), stack_(new QUndoStack(this)) {
  view_->view()->viewport()->installEventFilter(this);
  view_->view()->installEventFilter(this);  // keys
}

ZoneEditor::~ZoneEditor() = default;

void ZoneEditor::load(const bundle::ZoneSet& z) {
  stack_->clear();
  draft_.clear();
  selection_.clear();
  set(z);
}

void ZoneEditor::change(const bundle::ZoneSet& after, const QString& what) {
  stack_->push(new ZoneSetCommand(this, zones_, after, what));
}

void ZoneEditor::set(const bundle::ZoneSet& z) {
  zones_ = z;
  if (masks_) showMasks(true);
  redraw();
  emit zonesChanged();
}

void ZoneEditor::setTool(Tool t) {
  tool_ = t;
  draft_.clear();
  drawDraft({});
  view_->view()->setDragMode(t == Tool::Select ? QGraphicsView::ScrollHandDrag : QGraphicsView::NoDrag);
  view_->view()->viewport()->setCursor(t == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
}

void ZoneEditor::select(const QString& key) {
  if (key == selection_) return;
  selection_ = key;
  redraw();
  emit selectionChanged(key);
}

double ZoneEditor::pixelsToWorld(double px) const {
  const double scale = std::abs(view_->view()->transform().m11());
  return scale > 0 ? px / scale : px;
}

QString ZoneEditor::nextId(const std::string& prefix) const {
  for (int n = 1;; ++n) {
    const std::string id = prefix + std::to_string(n);
    bool used = false;
    for (const bundle::Zone& z : zones_.zones) used = used || z.id == id;
    if (!used) return QString::fromStdString(id);
  }
}

QPointF ZoneEditor::snapped(const QPointF& w, const QString& exceptZone) const {
  const double reach = pixelsToWorld(kSnapPixels);
  QPointF best = w;
  double bestD = reach;
  for (const bundle::Zone& z : zones_.zones) {
    if (QString::fromStdString(z.id) == exceptZone) continue;
    for (const Eigen::Vector2d& v : z.polygon)
      if (const double d = dist(pt(v), w); d <= bestD) bestD = d, best = pt(v);
  }
  return best;
}

QString ZoneEditor::addZone(const std::vector<QPointF>& points) {
  if (points.size() < 3 || (tool_ != Tool::Keepout && tool_ != Tool::Speed)) return QString();
  bundle::ZoneSet after = zones_;
  bundle::Zone z;
  const bool keepout = tool_ == Tool::Keepout;
  z.type = keepout ? "keepout" : "speed";
  z.id = nextId(keepout ? "K" : "S").toStdString();
  if (!keepout) {
    // A new speed zone takes the kind of limit the set has, so that one speed mask holds it.
    double mps = 0;
    for (const bundle::Zone& o : zones_.zones)
      if (o.type == "speed" && o.speed_mps > 0) mps = o.speed_mps;
    if (mps > 0)
      z.speed_mps = mps;
    else
      z.percent = newSpeedPercent_;
  }
  const QString id = QString::fromStdString(z.id);
  for (const QPointF& p : points) {
    const QPointF s = snapped(p, id);
    z.polygon.emplace_back(s.x(), s.y());
  }
  after.zones.push_back(z);
  change(after, keepout ? tr("add keepout zone %1").arg(id) : tr("add speed zone %1").arg(id));
  select("zone:" + id);
  return id;
}

int ZoneEditor::addTarget(const QPointF& at, const QPointF& towards) {
  bundle::ZoneSet after = zones_;
  bundle::TargetPose t;
  t.name = tr("target %1").arg(after.targets.size() + 1).toStdString();
  t.kind = "other";
  t.x = at.x(), t.y = at.y();
  const QPointF d = towards - at;
  t.yaw = std::hypot(d.x(), d.y()) > 1e-6 ? std::atan2(d.y(), d.x()) : 0.0;
  after.targets.push_back(t);
  change(after, tr("add target pose %1").arg(QString::fromStdString(t.name)));
  const int k = static_cast<int>(zones_.targets.size()) - 1;
  select(QString("target:%1").arg(k));
  return k;
}

bool ZoneEditor::moveVertex(const QString& zoneId, int k, const QPointF& to) {
  bundle::ZoneSet after = zones_;
  for (bundle::Zone& z : after.zones)
    if (QString::fromStdString(z.id) == zoneId && k >= 0 && k < static_cast<int>(z.polygon.size())) {
      const QPointF s = snapped(to, zoneId);
      z.polygon[k] = {s.x(), s.y()};
      change(after, tr("move a vertex of %1").arg(zoneId));
      return true;
    }
  return false;
}

QString ZoneEditor::hit(const QPointF& w, int* vertex) const {
  const double reach = pixelsToWorld(kSnapPixels);
  *vertex = -1;
  for (std::size_t i = 0; i < zones_.targets.size(); ++i)
    if (dist(QPointF(zones_.targets[i].x, zones_.targets[i].y), w) <= reach) return QString("target:%1").arg(i);
  for (const bundle::Zone& z : zones_.zones)
    for (std::size_t k = 0; k < z.polygon.size(); ++k)
      if (dist(pt(z.polygon[k]), w) <= reach) {
        *vertex = static_cast<int>(k);
        return "zone:" + QString::fromStdString(z.id);
      }
  for (auto z = zones_.zones.rbegin(); z != zones_.zones.rend(); ++z)
    if (polygonOf(*z).containsPoint(w, Qt::OddEvenFill)) return "zone:" + QString::fromStdString(z->id);
  return QString();
}

void ZoneEditor::redraw() {
  qDeleteAll(items_);
  items_.clear();
  QGraphicsScene* s = view_->view()->scene();
  for (const bundle::Zone& z : zones_.zones) {
    const bool keepout = z.type == "keepout";
    const QString key = "zone:" + QString::fromStdString(z.id);
    const bool chosen = key == selection_;
    const QColor c = keepout ? QColor(220, 30, 30) : QColor(255, 150, 0);
    QPen pen(c, chosen ? 3 : 2);
    pen.setCosmetic(true);
    QColor fill = c;
    fill.setAlpha(masks_ ? 0 : 90);
    auto* item = s->addPolygon(polygonOf(z), pen, QBrush(fill));
    item->setZValue(9);
    items_ << item;
    const QString text = keepout           ? tr("%1 keepout").arg(QString::fromStdString(z.id))
                         : z.speed_mps > 0 ? tr("%1 %2 m/s").arg(QString::fromStdString(z.id)).arg(z.speed_mps)
                                           : tr("%1 %2 %").arg(QString::fromStdString(z.id)).arg(z.percent);
    items_ << addLabel(s, z.name.empty() ? text : text + " " + QString::fromStdString(z.name),
                       polygonOf(z).boundingRect().center(), Qt::black);
    if (!chosen) continue;
    const double h = pixelsToWorld(4);
    for (const Eigen::Vector2d& v : z.polygon) {
      QPen hp(Qt::black, 1);
      hp.setCosmetic(true);
      auto* handle = s->addRect(QRectF(pt(v) - QPointF(h, h), pt(v) + QPointF(h, h)), hp, QBrush(Qt::white));
      handle->setZValue(11);
      items_ << handle;
    }
  }
  for (std::size_t i = 0; i < zones_.targets.size(); ++i) {
    const bundle::TargetPose& t = zones_.targets[i];
    const bool chosen = QString("target:%1").arg(i) == selection_;
    QPen pen(QColor(20, 120, 220), chosen ? 3 : 2);
    pen.setCosmetic(true);
    // 18 screen pixels long at any zoom: drawn in device pixels, where y points down.
    auto* arrow = s->addPath(arrowPath(18), pen, QBrush(QColor(20, 120, 220)));
    arrow->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    arrow->setPos(t.x, t.y);
    arrow->setRotation(-t.yaw * 180.0 / M_PI);
    arrow->setZValue(11);
    items_ << arrow;
    items_ << addLabel(s, QString::fromStdString(t.name + " (" + t.kind + ")"), QPointF(t.x, t.y), QColor(20, 90, 180));
  }
}

void ZoneEditor::drawDraft(const QPointF& cursor) {
  if (!draftItem_) {
    QPen pen(QColor(0, 160, 255), 2, Qt::DashLine);
    pen.setCosmetic(true);
    draftItem_ = view_->view()->scene()->addPath(QPainterPath(), pen);
    draftItem_->setZValue(13);
  }
  QPainterPath path;
  if (!draft_.empty()) {
    path.moveTo(draft_.front());
    for (const QPointF& p : draft_) path.lineTo(p);
    path.lineTo(cursor);
  }
  draftItem_->setPath(path);
}

bool ZoneEditor::showMasks(bool on, QString* error) {
  delete masks_;
  masks_ = nullptr;
  keepoutCells_ = speedCells_ = 0;
  const core::GridMap* map = view_->map();
  if (on && map) {
    bundle::Masks m;
    try {
      m = bundle::rasterise(zones_, *map);
    } catch (const core::Error& e) {
      if (error) *error = QString::fromStdString(e.what());
      redraw();
      return false;
    }
    QImage img(map->width, map->height, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    // As the vehicle reads them: keepout (100) in red; a speed limit in orange, darker the slower.
    for (int y = 0; y < map->height; ++y)
      for (int x = 0; x < map->width; ++x) {
        const int row = map->height - 1 - y;
        if (m.has_speed && m.speed.at(x, y) > 0) {
          ++speedCells_;
          const double limit = bundle::speedLimitOf(m.speed.at(x, y), m.speed_info);
          const int shade = m.speed_info.type == 1 ? static_cast<int>(155 * limit / 100.0) : 80;
          img.setPixelColor(x, row, QColor(255, 100 + shade / 2, 0, 150));
        }
        if (m.has_keepout && m.keepout.at(x, y) >= 100) {
          ++keepoutCells_;
          img.setPixelColor(x, row, QColor(200, 0, 0, 170));
        }
      }
    masks_ = view_->view()->scene()->addPixmap(QPixmap::fromImage(img));
    masks_->setTransform(widgets::imageToWorld(*map));
    masks_->setZValue(8);
  }
  redraw();
  return true;
}

bool ZoneEditor::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(e)->key() == Qt::Key_Escape && !draft_.empty()) {
    draft_.clear();
    drawDraft({});
    return true;
  }
  const auto* m = dynamic_cast<QMouseEvent*>(e);
  if (!m || watched != view_->view()->viewport()) return QObject::eventFilter(watched, e);
  const QPointF w = view_->view()->mapToScene(m->pos());
  const bool polygonTool = tool_ == Tool::Keepout || tool_ == Tool::Speed;
  switch (e->type()) {
    case QEvent::MouseButtonPress: {
      if (m->button() == Qt::RightButton && !draft_.empty()) {
        draft_.clear();
        drawDraft({});
        return true;
      }
      if (m->button() != Qt::LeftButton) return false;
      if (polygonTool) {
        const QPointF s = snapped(w, QString());
        // A click on the first vertex closes the polygon.
        if (draft_.size() >= 3 && dist(s, draft_.front()) <= pixelsToWorld(kSnapPixels)) {
          const std::vector<QPointF> done = std::move(draft_);
          draft_.clear();
          drawDraft({});
          addZone(done);
          return true;
        }
        draft_.push_back(s);
        drawDraft(s);
        return true;
      }
      if (tool_ == Tool::Target) {
        dragging_ = true, dragFrom_ = w, dragKey_.clear();
        return true;
      }
      int vertex = -1;
      const QString key = hit(w, &vertex);
      if (key.isEmpty()) {
        select(QString());
        return false;  // the view pans
      }
      select(key);
      dragging_ = true, dragKey_ = key, dragVertex_ = vertex, dragFrom_ = w, dragStart_ = zones_;
      return true;
    }
    case QEvent::MouseButtonDblClick:
      if (polygonTool && draft_.size() >= 3) {
        const std::vector<QPointF> done = std::move(draft_);
        draft_.clear();
        drawDraft({});
        addZone(done);
        return true;
      }
      return polygonTool;
    case QEvent::MouseMove: {
      if (polygonTool && !draft_.empty()) drawDraft(snapped(w, QString()));
      if (!dragging_ || tool_ != Tool::Select) return false;
      // Live: the shape follows the mouse; the undo step is made on release.
      bundle::ZoneSet moved = dragStart_;
      const QPointF d = w - dragFrom_;
      if (dragKey_.startsWith("target:")) {
        auto& t = moved.targets[dragKey_.section(':', 1).toUInt()];
        t.x += d.x(), t.y += d.y();
      } else {
        for (bundle::Zone& z : moved.zones)
          if ("zone:" + QString::fromStdString(z.id) == dragKey_) {
            if (dragVertex_ >= 0)
              z.polygon[dragVertex_] = {w.x(), w.y()};
            else
              for (Eigen::Vector2d& v : z.polygon) v += Eigen::Vector2d(d.x(), d.y());
          }
      }
      zones_ = moved;
      redraw();
      return true;
    }
    case QEvent::MouseButtonRelease: {
      if (!dragging_ || m->button() != Qt::LeftButton) return false;
      dragging_ = false;
      if (tool_ == Tool::Target) {
        addTarget(dragFrom_, w);
        return true;
      }
      const bundle::ZoneSet after = zones_;
      zones_ = dragStart_;
      if (dist(w, dragFrom_) < pixelsToWorld(1)) {
        redraw();
        return true;  // a click: chosen, not moved
      }
      if (dragVertex_ >= 0)
        moveVertex(dragKey_.section(':', 1), dragVertex_, w);  // snapped where it is let go
      else
        change(after, tr("move %1").arg(dragKey_.section(':', 1)));
      return true;
    }
    default: return QObject::eventFilter(watched, e);
  }
}

}  // namespace adit::studio
