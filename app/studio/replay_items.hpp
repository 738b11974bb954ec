#pragma once
// What the replay draws over the map, in world coordinates [m]: points of a fixed on-screen
// size (particles, with a short heading tick each; scan points), an arrow for a pose, and the
// covariance ellipse. Pens are cosmetic, so every item stays legible at any zoom.

#include <QColor>
#include <QGraphicsItem>
#include <QPainterPath>
#include <vector>

class QGraphicsScene;

namespace adit::studio {

class PointsItem : public QGraphicsItem {
 public:
  /// `sizePx`: the dot's width on screen; `tick_m` > 0 draws each point's heading (z) as a line.
  PointsItem(const QColor& colour, double sizePx, double tick_m = 0);
  /// x, y [m] and heading [rad] (ignored without ticks).
  void setPoints(std::vector<QPointF> points, std::vector<double> headings = {});
  std::size_t count() const { return points_.size(); }
  QRectF boundingRect() const override { return bounds_; }
  void paint(QPainter* p, const QStyleOptionGraphicsItem*, QWidget*) override;

 private:
  QColor colour_;
  double size_px_, tick_m_;
  std::vector<QPointF> points_;
  std::vector<QLineF> ticks_;
  QRectF bounds_;
};

/// An arrow from the origin along +x, `length_m` long, for a pose's position and heading.
QPainterPath arrowPath(double length_m);

}  // namespace adit::studio
