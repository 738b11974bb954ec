#pragma once
// TimelineBar: the time axis of a replay. A track coloured by state over time (bands), marks
// at event times (a tick and a tooltip each), the current time as a cursor. Pressing or
// dragging on it scrubs; a press within a few pixels of a mark lands on the mark's time.

#include <QColor>
#include <QString>
#include <QWidget>
#include <vector>

namespace adit::widgets {

class TimelineBar : public QWidget {
  Q_OBJECT
 public:
  struct Mark {
    double t = 0;  ///< [s]
    QString label;
    QColor colour;
  };
  struct Band {
    double t0 = 0, t1 = 0;  ///< [s]
    QColor colour;
  };

  explicit TimelineBar(QWidget* parent = nullptr);

  void setDuration(double seconds);
  double duration() const { return duration_; }
  void setMarks(std::vector<Mark> marks);
  const std::vector<Mark>& marks() const { return marks_; }
  void setBands(std::vector<Band> bands);
  /// Moves the cursor (no signal).
  void setTime(double t);
  double time() const { return time_; }

  /// Widget x of a time and back (the track's left and right ends are 0 and duration).
  int xOf(double t) const;
  double timeAt(int x) const;

  QSize sizeHint() const override { return {400, 34}; }
  QSize minimumSizeHint() const override { return {120, 34}; }

 signals:
  /// The user moved the cursor to t [s].
  void scrubbed(double t);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  void scrubTo(int x, bool snapToMark);
  QRect track() const;
  double duration_ = 0, time_ = 0;
  std::vector<Mark> marks_;
  std::vector<Band> bands_;
};

}  // namespace adit::widgets
