#include "app/report/plot_figures.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/grid_map_reduce.hpp"

namespace adit::report {
namespace {

const QColor kPalette[] = {QColor(31, 119, 180), QColor(214, 39, 40),   QColor(44, 160, 44),
                           QColor(255, 127, 14), QColor(148, 103, 189), QColor(23, 190, 207)};

QColor colour(std::size_t i) { return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]; }

void addTitle(QCustomPlot& plot, const std::string& title) {
  plot.plotLayout()->insertRow(0);
  plot.plotLayout()->addElement(
      0, 0, new QCPTextElement(&plot, QString::fromStdString(title), QFont("sans", 11, QFont::Bold)));
}

void save(QCustomPlot& plot, const std::string& png, int w, int h) {
  if (!plot.savePng(QString::fromStdString(png), w, h, 1.0))
    throw core::Error(png, "", "could not be written (QCustomPlot::savePng failed)");
}

void legendSquare(QCustomPlot& plot, const QString& name, const QColor& fill) {
  QCPGraph* g = plot.addGraph();
  g->setName(name);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(Qt::darkGray), QBrush(fill), 9));
}

}  // namespace

void plotGridMap(const std::string& png, const core::GridMap& map, const std::vector<Polyline>& lines,
                 const std::string& title) {
  if (map.width <= 0 || map.height <= 0) throw core::Error(png, "", "the map is empty");
  QCustomPlot plot;
  const int maxSide = 1100;
  // Figure size follows the map's aspect; a map larger than the figure is reduced so that a
  // one-cell wall still covers a pixel.
  const double aspect = static_cast<double>(map.height) / map.width;
  const int plotW = aspect > 1 ? std::max(420, static_cast<int>(maxSide / aspect)) : maxSide;
  const int plotH = aspect > 1 ? maxSide : std::max(420, static_cast<int>(maxSide * aspect));
  const int k = std::max(1, static_cast<int>(std::ceil(std::max(static_cast<double>(map.width) / plotW,
                                                                static_cast<double>(map.height) / plotH))));
  const core::GridMap shown = core::reducedForDisplay(map, k);
  const int w = shown.width, h = shown.height;
  auto* cm = new QCPColorMap(plot.xAxis, plot.yAxis);
  cm->setInterpolate(false);
  cm->data()->setSize(w, h);
  const double step = map.resolution * k;
  const double x0 = map.origin.x + step / 2, y0 = map.origin.y + step / 2;
  cm->data()->setRange(QCPRange(x0, x0 + step * (w - 1)), QCPRange(y0, y0 + step * (h - 1)));
  // 0 free, 0.5 unknown, 1 occupied.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::int8_t c = shown.at(x, y);
      cm->data()->setCell(x, y, c >= 65 ? 1.0 : c >= 0 && c <= 25 ? 0.0 : 0.5);
    }
  QCPColorGradient g;
  g.clearColorStops();
  g.setColorStopAt(0, Qt::white);
  g.setColorStopAt(0.5, QColor(190, 190, 190));
  g.setColorStopAt(1, Qt::black);
  g.setLevelCount(3);
  cm->setGradient(g);
  cm->setDataRange(QCPRange(0, 1));
  cm->removeFromLegend();
  legendSquare(plot, "occupied", Qt::black);
  legendSquare(plot, "free", Qt::white);
  legendSquare(plot, "unknown", QColor(190, 190, 190));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Polyline& l = lines[i];
    auto* c = new QCPCurve(plot.xAxis, plot.yAxis);
    QVector<double> xs, ys;
    for (const auto& [x, y] : l.points) xs << x, ys << y;
    if (l.closed && !l.points.empty()) xs << l.points.front().first, ys << l.points.front().second;
    c->setData(xs, ys);
    QPen pen(colour(i), l.dashed ? 2.0 : 2.5);
    if (l.dashed) pen.setStyle(Qt::DashLine);
    c->setPen(pen);
    if (l.name.empty())
      c->removeFromLegend();
    else
      c->setName(QString::fromStdString(l.name));
  }
  plot.xAxis->setLabel("x [m]");
  plot.yAxis->setLabel("y [m]");
  plot.xAxis->setRange(map.origin.x, map.origin.x + map.width * map.resolution);
  plot.yAxis->setRange(map.origin.y, map.origin.y + map.height * map.resolution);
  // The legend below the map, in a row of its own: inside it would hide a part of the map.
  plot.legend->setVisible(true);
  plot.axisRect()->insetLayout()->take(plot.legend);
  plot.plotLayout()->addElement(1, 0, plot.legend);
  plot.legend->setFillOrder(QCPLegend::foColumnsFirst);
  plot.legend->setWrap(3);
  plot.plotLayout()->setRowStretchFactor(1, 0.001);
  addTitle(plot, title);
  const int W = plotW + 90, H = plotH + 150;
  // A hidden widget gets no resize events: lay it out at the image's size before the 1:1 scale.
  plot.setViewport(QRect(0, 0, W, H));
  plot.replot();
  // One metre is as long across as up: widen the range of whichever axis has room.
  plot.yAxis->setScaleRatio(plot.xAxis, 1.0);
  plot.replot();
  save(plot, png, W, H);
}

void plotTimeSeries(const std::string& png, const std::vector<Series>& series, const std::vector<Mark>& marks,
                    const std::string& xLabel, const std::string& yLabel, const std::string& y2Label,
                    const std::string& title) {
  QCustomPlot plot;
  double lo = 0, hi = 0;
  bool any = false;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    QCPGraph* g = plot.addGraph(plot.xAxis, s.right_axis ? plot.yAxis2 : plot.yAxis);
    g->setData(QVector<double>(s.x.begin(), s.x.end()), QVector<double>(s.y.begin(), s.y.end()), true);
    g->setPen(QPen(colour(i), 1.6));
    g->setName(QString::fromStdString(s.name));
    if (!s.x.empty()) {
      lo = any ? std::min(lo, s.x.front()) : s.x.front(), hi = any ? std::max(hi, s.x.back()) : s.x.back();
      any = true;
    }
  }
  plot.xAxis->setLabel(QString::fromStdString(xLabel));
  plot.yAxis->setLabel(QString::fromStdString(yLabel));
  if (!y2Label.empty()) {
    plot.yAxis2->setVisible(true);
    plot.yAxis2->setLabel(QString::fromStdString(y2Label));
  }
  plot.rescaleAxes();
  plot.yAxis->setRangeLower(0);
  if (!y2Label.empty()) plot.yAxis2->setRangeLower(0);
  int shown = 0;
  for (const Mark& m : marks) {
    auto* line = new QCPItemStraightLine(&plot);
    line->point1->setCoords(m.x, 0);
    line->point2->setCoords(m.x, 1);
    line->setPen(QPen(m.bad ? QColor(200, 0, 0) : QColor(230, 140, 0), 1.2, Qt::DashLine));
    if (shown++ < 12) {  // labels for the first few; every event keeps its line
      auto* t = new QCPItemText(&plot);
      t->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
      t->position->setCoords(m.x, 0.04 + 0.05 * (shown % 3));
      t->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
      t->setText(QString::fromStdString(m.label));
      t->setFont(QFont("sans", 8));
      t->setColor(m.bad ? QColor(200, 0, 0) : QColor(160, 90, 0));
    }
  }
  if (!marks.empty()) {
    // A legend entry for the event lines.
    QCPGraph* g = plot.addGraph();
    g->setName("events (dashed)");
    g->setPen(QPen(QColor(230, 140, 0), 1.2, Qt::DashLine));
  }
  if (any) plot.xAxis->setRange(lo, hi);
  plot.legend->setVisible(true);
  plot.legend->setBrush(QColor(255, 255, 255, 220));
  addTitle(plot, title);
  save(plot, png, 1000, 420);
}

void plotHistograms(const std::string& png, const std::vector<Histogram>& histograms, const std::string& title) {
  if (histograms.empty()) throw core::Error(png, "", "no histograms");
  QCustomPlot plot;
  plot.plotLayout()->clear();
  const int cols = 2;
  for (std::size_t i = 0; i < histograms.size(); ++i) {
    const Histogram& hist = histograms[i];
    auto* rect = new QCPAxisRect(&plot);
    plot.plotLayout()->addElement(static_cast<int>(i) / cols, static_cast<int>(i) % cols, rect);
    auto* bars = new QCPBars(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    QVector<double> keys, values;
    for (std::size_t b = 0; b < hist.seconds.size(); ++b)
      keys << hist.bin_start + hist.bin_width * (static_cast<double>(b) + 0.5), values << hist.seconds[b];
    bars->setData(keys, values, true);
    bars->setWidth(hist.bin_width);
    bars->setPen(QPen(colour(i).darker(130)));
    bars->setBrush(colour(i));
    rect->axis(QCPAxis::atBottom)->setLabel(QString::fromStdString(hist.quantity + " [" + hist.unit + "]"));
    rect->axis(QCPAxis::atLeft)->setLabel("time [s]");
    rect->axis(QCPAxis::atBottom)->setRange(hist.bin_start, hist.bin_start + hist.bin_width * hist.seconds.size());
    bars->rescaleValueAxis();
    rect->axis(QCPAxis::atLeft)->setRangeLower(0);
  }
  addTitle(plot, title);
  const int rows = static_cast<int>((histograms.size() + cols - 1) / cols);
  save(plot, png, 1000, 60 + 300 * rows);
}

void plotGroupedBars(const std::string& png, const std::vector<std::string>& labels,
                     const std::vector<std::pair<std::string, std::vector<double>>>& series, const std::string& yLabel,
                     const std::string& title, double lineAt, const std::string& lineLabel) {
  QCustomPlot plot;
  auto* group = new QCPBarsGroup(&plot);
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  for (std::size_t i = 0; i < labels.size(); ++i)
    ticker->addTick(static_cast<double>(i + 1), QString::fromStdString(labels[i]));
  plot.xAxis->setTicker(ticker);
  double top = lineAt;
  for (std::size_t s = 0; s < series.size(); ++s) {
    auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
    QVector<double> keys, values;
    for (std::size_t i = 0; i < series[s].second.size(); ++i) {
      keys << static_cast<double>(i + 1), values << series[s].second[i];
      top = std::max(top, series[s].second[i]);
    }
    bars->setData(keys, values, true);
    bars->setWidth(0.8 / static_cast<double>(std::max<std::size_t>(1, series.size())));
    bars->setBrush(colour(s));
    bars->setPen(QPen(colour(s).darker(130)));
    bars->setName(QString::fromStdString(series[s].first));
    bars->setBarsGroup(group);
  }
  if (lineAt > 0) {
    auto* line = new QCPItemStraightLine(&plot);
    line->point1->setCoords(0, lineAt);
    line->point2->setCoords(1, lineAt);
    line->setPen(QPen(Qt::red, 1.2, Qt::DashLine));
    QCPGraph* g = plot.addGraph();
    g->setName(QString::fromStdString(lineLabel));
    g->setPen(QPen(Qt::red, 1.2, Qt::DashLine));
  }
  plot.xAxis->setRange(0.4, static_cast<double>(labels.size()) + 0.6);
  plot.yAxis->setRange(0, top * 1.15 + 1e-6);
  plot.yAxis->setLabel(QString::fromStdString(yLabel));
  plot.legend->setVisible(true);
  plot.legend->setBrush(QColor(255, 255, 255, 220));
  addTitle(plot, title);
  save(plot, png, 1000, 420);
}

}  // namespace adit::report
