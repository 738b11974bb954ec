#include "app/studio/map_edit_tools.hpp"

#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QMouseEvent>
#include <QUndoStack>
#include <cmath>

#include "widgets/grid_map_view.hpp"

namespace adit::studio {

class AddMapEditCommand : public QUndoCommand {
 public:
  AddMapEditCommand(MapEditTools* tools, review::MapEdit e, const QString& text)
      : QUndoCommand(text), tools_(tools), edit_(std::move(e)) {}
  void redo() override { tools_->push(edit_); }
  void undo() override { tools_->pop(); }

 private:
  MapEditTools* tools_;
  review::MapEdit edit_;
};

MapEditTools::MapEditTools(widgets::GridMapView* view, QObject* parent)
    : QObject(parent), view_(view), stack_(new QUndoStack(this)) {
  view_->view()->viewport()->installEventFilter(this);
}

MapEditTools::~MapEditTools() = default;

void MapEditTools::setTool(Tool t) {
  tool_ = t;
  view_->view()->setDragMode(t == Tool::None ? QGraphicsView::ScrollHandDrag : QGraphicsView::NoDrag);
  view_->view()->viewport()->setCursor(t == Tool::None ? Qt::OpenHandCursor : Qt::CrossCursor);
}

bool MapEditTools::addStroke(const std::vector<QPointF>& points) {
  if (tool_ == Tool::None || points.empty()) return false;
  review::MapEdit e;
  e.width = brush_;
  if (tool_ == Tool::Wall) {
    if (points.size() < 2 ||
        std::hypot(points.back().x() - points.front().x(), points.back().y() - points.front().y()) < 1e-3)
      return false;
    e.op = "wall";
    e.points = {{points.front().x(), points.front().y()}, {points.back().x(), points.back().y()}};
  } else {
    e.op = tool_ == Tool::Erase ? "erase" : "fill_unknown";
    e.stroke = true;
    if (tool_ == Tool::FillFree) e.value = "free";
    if (tool_ == Tool::FillOccupied) e.value = "occupied";
    for (const QPointF& p : points) e.points.emplace_back(p.x(), p.y());
  }
  if (fixesOf_) e.fixes = fixesOf_(e);
  const QString what = e.op == "wall"    ? tr("draw a wall")
                       : e.op == "erase" ? tr("erase")
                                         : tr("fill unknown as %1").arg(QString::fromStdString(e.value));
  stack_->push(new AddMapEditCommand(this, std::move(e), what));
  return true;
}

void MapEditTools::push(review::MapEdit e) {
  edits_.push_back(std::move(e));
  emit editsChanged();
}

void MapEditTools::pop() {
  if (!edits_.empty()) edits_.pop_back();
  emit editsChanged();
}

void MapEditTools::clear() {
  stack_->clear();
  edits_.clear();
  emit editsChanged();
}

void MapEditTools::drawStroke() {
  if (!strokeItem_) {
    QPen pen(QColor(0, 200, 255, 160));
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    strokeItem_ = view_->view()->scene()->addPath(QPainterPath(), pen);
    strokeItem_->setZValue(20);
  }
  QPen pen = strokeItem_->pen();
  pen.setWidthF(tool_ == Tool::Wall ? std::max(brush_, 0.05) : brush_);  // world metres: the brush as it paints
  strokeItem_->setPen(pen);
  QPainterPath path;
  if (!stroke_.empty()) {
    path.moveTo(stroke_.front());
    if (tool_ == Tool::Wall)
      path.lineTo(stroke_.back());
    else
      for (const QPointF& p : stroke_) path.lineTo(p);
    if (stroke_.size() == 1) path.lineTo(stroke_.front() + QPointF(1e-4, 0));
  }
  strokeItem_->setPath(path);
}

bool MapEditTools::eventFilter(QObject* watched, QEvent* e) {
  if (tool_ == Tool::None) return QObject::eventFilter(watched, e);
  const auto* m = dynamic_cast<QMouseEvent*>(e);
  if (!m) return QObject::eventFilter(watched, e);
  const QPointF w = view_->view()->mapToScene(m->pos());
  switch (e->type()) {
    case QEvent::MouseButtonPress:
      if (m->button() != Qt::LeftButton) return false;
      stroke_ = {w};
      drawStroke();
      return true;
    case QEvent::MouseMove:
      if (stroke_.empty()) return false;  // the view still reports the cursor
      // Points a quarter of the brush apart are enough for the stroke's outline.
      if (std::hypot(w.x() - stroke_.back().x(), w.y() - stroke_.back().y()) >= brush_ / 4 || tool_ == Tool::Wall)
        stroke_.push_back(w);
      drawStroke();
      return false;
    case QEvent::MouseButtonRelease: {
      if (m->button() != Qt::LeftButton || stroke_.empty()) return false;
      if (tool_ == Tool::Wall) stroke_.push_back(w);
      const std::vector<QPointF> done = std::move(stroke_);
      stroke_.clear();
      drawStroke();
      addStroke(done);
      return true;
    }
    default: return QObject::eventFilter(watched, e);
  }
}

}  // namespace adit::studio
