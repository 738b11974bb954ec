#include "widgets/timeline_bar.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace adit::widgets {
namespace {
constexpr int kSnapPx = 4;  // a press this close to a mark lands on it
constexpr int kMargin = 8;
}  // namespace

TimelineBar::TimelineBar(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);  // mark tooltips
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setCursor(Qt::PointingHandCursor);
}

void TimelineBar::setDuration(double seconds) {
  duration_ = std::max(0.0, seconds);
  time_ = std::clamp(time_, 0.0, duration_);
  update();
}

void TimelineBar::setMarks(std::vector<Mark> marks) {
  marks_ = std::move(marks);
  update();
}

void TimelineBar::setBands(std::vector<Band> bands) {
  bands_ = std::move(bands);
  update();
}

void TimelineBar::setTime(double t) {
  time_ = std::clamp(t, 0.0, duration_);
  update();
}

QRect TimelineBar::track() const { return QRect(kMargin, 12, std::max(1, width() - 2 * kMargin), 12); }

int TimelineBar::xOf(double t) const {
  const QRect r = track();
  const double f = duration_ > 0 ? std::clamp(t / duration_, 0.0, 1.0) : 0.0;
  return r.left() + static_cast<int>(std::lround(f * (r.width() - 1)));
}

double TimelineBar::timeAt(int x) const {
  const QRect r = track();
  const double f = std::clamp(static_cast<double>(x - r.left()) / std::max(1, r.width() - 1), 0.0, 1.0);
  return f * duration_;
}

void TimelineBar::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRect r = track();
  p.fillRect(r, palette().color(QPalette::Mid));
  for (const Band& b : bands_) {
    const int x0 = xOf(b.t0), x1 = std::max(x0 + 1, xOf(b.t1));
    p.fillRect(QRect(x0, r.top(), x1 - x0, r.height()), b.colour);
  }
  for (const Mark& m : marks_) {
    const int x = xOf(m.t);
    p.setPen(QPen(m.colour, 2));
    p.drawLine(x, 2, x, r.bottom() + 6);
    p.setBrush(m.colour);
    p.drawPolygon(QPolygon({QPoint(x - 4, 2), QPoint(x + 4, 2), QPoint(x, 8)}));
  }
  const int x = xOf(time_);
  p.setPen(QPen(palette().color(QPalette::Highlight), 3));
  p.drawLine(x, 0, x, height());
}

void TimelineBar::scrubTo(int x, bool snapToMark) {
  double t = timeAt(x);
  if (snapToMark)
    for (const Mark& m : marks_)
      if (std::abs(xOf(m.t) - x) <= kSnapPx) t = m.t;
  setTime(t);
  emit scrubbed(time_);
}

void TimelineBar::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) scrubTo(e->pos().x(), true);
}

void TimelineBar::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) {
    scrubTo(e->pos().x(), false);
    return;
  }
  for (const Mark& m : marks_)
    if (std::abs(xOf(m.t) - e->pos().x()) <= kSnapPx) {
      QToolTip::showText(e->globalPos(), QString("%1 s: %2").arg(m.t, 0, 'f', 2).arg(m.label), this);
      return;
    }
  QToolTip::hideText();
}

}  // namespace adit::widgets
