#include "app/studio/replay_items.hpp"

#include <QPainter>
#include <cmath>

namespace adit::studio {

PointsItem::PointsItem(const QColor& colour, double sizePx, double tick_m)
    : colour_(colour), size_px_(sizePx), tick_m_(tick_m) {}

void PointsItem::setPoints(std::vector<QPointF> points, std::vector<double> headings) {
  prepareGeometryChange();
  points_ = std::move(points);
  ticks_.clear();
  if (tick_m_ > 0 && headings.size() == points_.size())
    for (std::size_t i = 0; i < points_.size(); ++i)
      ticks_.emplace_back(points_[i], points_[i] + tick_m_ * QPointF(std::cos(headings[i]), std::sin(headings[i])));
  QRectF b;
  for (const QPointF& p : points_) b |= QRectF(p, QSizeF(1e-6, 1e-6));
  bounds_ = b.adjusted(-tick_m_ - 1, -tick_m_ - 1, tick_m_ + 1, tick_m_ + 1);  // a metre for the dots' size
  update();
}

void PointsItem::paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) {
  if (!ticks_.empty()) {
    QPen tick(colour_, 1);
    tick.setCosmetic(true);
    p->setPen(tick);
    p->drawLines(ticks_.data(), static_cast<int>(ticks_.size()));
  }
  QPen dot(colour_, size_px_);
  dot.setCosmetic(true);
  dot.setCapStyle(Qt::RoundCap);
  p->setPen(dot);
  p->drawPoints(points_.data(), static_cast<int>(points_.size()));
}

QPainterPath arrowPath(double length_m) {
  QPainterPath a;
  const double head = 0.35 * length_m;
  a.moveTo(0, 0);
  a.lineTo(length_m, 0);
  a.moveTo(length_m - head, 0.5 * head);
  a.lineTo(length_m, 0);
  a.lineTo(length_m - head, -0.5 * head);
  return a;
}

}  // namespace adit::studio
