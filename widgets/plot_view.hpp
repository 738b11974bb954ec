#pragma once
// PlotView: interactive plots of a run (QCustomPlot): one chosen at a time from a list, with
// axes, units and a legend; wheel zooms, dragging pans, Fit shows everything again; the shown
// plot exports as PNG (as drawn) or CSV (its data). A plot is lines over x (optionally some on
// a second y axis), bars (histograms), and marks on x (events: dashed vertical lines).

#include <QWidget>
#include <vector>

class QComboBox;
class QCustomPlot;
class QLabel;

namespace adit::widgets {

struct PlotSeries {
  QString name;  ///< legend text, with its unit: "position std [m]"
  std::vector<double> x, y;
  bool right_axis = false;
  bool bars = false;     ///< a histogram: x are bin centres
  double bar_width = 0;  ///< [x units]
  bool points = false;   ///< markers only, no line (e.g. rejected corrections)
};

struct PlotMark {
  double x = 0;
  QString label;
  bool bad = false;  ///< red (a delocalization, a rejection), else orange
};

struct Plot {
  QString title;
  QString x_label, y_label, y2_label;
  std::vector<PlotSeries> series;
  std::vector<PlotMark> marks;
};

class PlotView : public QWidget {
  Q_OBJECT
 public:
  explicit PlotView(QWidget* parent = nullptr);

  /// Replaces the plots (the first is shown); `note` says what is missing, when something is.
  void setPlots(std::vector<Plot> plots, const QString& note = QString());
  void clear();
  int plotCount() const { return static_cast<int>(plots_.size()); }
  QStringList plotTitles() const;
  /// Shows plot i (0-based).
  void showPlot(int i);
  int currentPlot() const;
  /// Shows everything of the current plot again.
  void fit();
  QCustomPlot* plot() const { return plot_; }

  /// The shown plot as drawn (PNG) or its data (CSV: one x column per series, then y). False
  /// when nothing is shown or the file cannot be written.
  bool exportPng(const QString& path, int width = 1200, int height = 600);
  bool exportCsv(const QString& path) const;

 private:
  void draw(const Plot& p);
  QComboBox* choice_;
  QLabel* note_;
  QCustomPlot* plot_;
  std::vector<Plot> plots_;
};

}  // namespace adit::widgets
