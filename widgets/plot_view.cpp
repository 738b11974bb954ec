#include "widgets/plot_view.hpp"

#include <qcustomplot.h>

#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QTextStream>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/icons.hpp"

namespace adit::widgets {
namespace {

const QColor kColours[] = {QColor(31, 119, 180), QColor(214, 39, 40),   QColor(44, 160, 44),
                           QColor(255, 127, 14), QColor(148, 103, 189), QColor(23, 190, 207)};

QColor colour(std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }

}  // namespace

PlotView::PlotView(QWidget* parent)
    : QWidget(parent), choice_(new QComboBox), note_(new QLabel), plot_(new QCustomPlot) {
  setObjectName("plotView");
  choice_->setObjectName("plotChoice");
  plot_->setObjectName("plot");
  note_->setWordWrap(true);
  note_->setObjectName("plotNote");
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom | QCP::iSelectLegend);
  plot_->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  plot_->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  auto* bar = new QHBoxLayout;
  bar->addWidget(choice_, 1);
  const auto button = [&](const QString& iconName, const QString& text, const QString& tip, const QString& name,
                          auto slot) {
    auto* b = new QToolButton;
    b->setIcon(icon(iconName));
    b->setText(text);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setToolTip(tip);
    b->setObjectName(name);
    b->setAutoRaise(true);
    connect(b, &QToolButton::clicked, this, slot);
    bar->addWidget(b);
  };
  button("zoom-fit", tr("Fit"), tr("Show the whole plot again (wheel zooms, dragging pans)"), "plotFit",
         [this] { fit(); });
  button("image", tr("PNG..."), tr("Save the plot as drawn"), "plotPng", [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save plot"), QString(), tr("PNG image (*.png)"));
    if (!f.isEmpty()) exportPng(f);
  });
  button("save", tr("CSV..."), tr("Save the plot's data"), "plotCsv", [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save plot data"), QString(), tr("CSV (*.csv)"));
    if (!f.isEmpty()) exportCsv(f);
  });
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(bar);
  layout->addWidget(note_);
  layout->addWidget(plot_, 1);
  connect(choice_, qOverload<int>(&QComboBox::currentIndexChanged), this, &PlotView::showPlot);
  clear();
}

void PlotView::setPlots(std::vector<Plot> plots, const QString& note) {
  plots_ = std::move(plots);
  {
    const QSignalBlocker block(choice_);
    choice_->clear();
    for (const Plot& p : plots_) choice_->addItem(p.title);
  }
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
  choice_->setEnabled(!plots_.empty());
  showPlot(0);
}

void PlotView::clear() { setPlots({}, tr("Select a run in the project tree to see its plots here.")); }

QStringList PlotView::plotTitles() const {
  QStringList out;
  for (const Plot& p : plots_) out << p.title;
  return out;
}

int PlotView::currentPlot() const { return plots_.empty() ? -1 : choice_->currentIndex(); }

void PlotView::showPlot(int i) {
  plot_->clearPlottables();
  plot_->clearItems();
  plot_->yAxis2->setVisible(false);
  plot_->legend->setVisible(false);
  if (i < 0 || i >= static_cast<int>(plots_.size())) {
    plot_->replot();
    return;
  }
  {
    const QSignalBlocker block(choice_);
    choice_->setCurrentIndex(i);
  }
  draw(plots_[static_cast<std::size_t>(i)]);
}

void PlotView::draw(const Plot& p) {
  plot_->xAxis->setLabel(p.x_label);
  plot_->yAxis->setLabel(p.y_label);
  if (!p.y2_label.isEmpty()) {
    plot_->yAxis2->setVisible(true);
    plot_->yAxis2->setLabel(p.y2_label);
  }
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const PlotSeries& s = p.series[i];
    QCPAxis* y = s.right_axis ? plot_->yAxis2 : plot_->yAxis;
    const QVector<double> xs(s.x.begin(), s.x.end()), ys(s.y.begin(), s.y.end());
    if (s.bars) {
      auto* bars = new QCPBars(plot_->xAxis, y);
      bars->setData(xs, ys, true);
      bars->setWidth(s.bar_width);
      bars->setBrush(colour(i));
      bars->setPen(QPen(colour(i).darker(130)));
      bars->setName(s.name);
      continue;
    }
    QCPGraph* g = plot_->addGraph(plot_->xAxis, y);
    g->setData(xs, ys, true);
    g->setName(s.name);
    g->setPen(QPen(colour(i), 1.5));
    if (s.points) {
      g->setLineStyle(QCPGraph::lsNone);
      g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour(i), 6));
    }
  }
  // Every mark gets its line; labels only where they do not run into the previous one.
  double lo = 0, hi = 1;
  for (const PlotSeries& s : p.series)
    if (!s.x.empty()) lo = std::min(lo, s.x.front()), hi = std::max(hi, s.x.back());
  double lastLabel = -1e300;
  for (const PlotMark& m : p.marks) {
    auto* line = new QCPItemStraightLine(plot_);
    line->point1->setCoords(m.x, 0);
    line->point2->setCoords(m.x, 1);
    line->setPen(QPen(m.bad ? QColor(200, 0, 0) : QColor(230, 140, 0), 1.2, Qt::DashLine));
    if (m.x - lastLabel < 0.06 * (hi - lo)) continue;
    lastLabel = m.x;
    auto* label = new QCPItemText(plot_);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(m.x, 0.03);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    label->setText(m.label.left(40));
    label->setFont(QFont(font().family(), 8));
    label->setColor(m.bad ? QColor(200, 0, 0) : QColor(160, 90, 0));
  }
  plot_->legend->setVisible(!p.series.empty());
  fit();
}

void PlotView::fit() {
  plot_->rescaleAxes();
  if (plot_->yAxis->range().lower > 0) plot_->yAxis->setRangeLower(0);
  if (plot_->yAxis2->visible() && plot_->yAxis2->range().lower > 0) plot_->yAxis2->setRangeLower(0);
  plot_->replot();
}

bool PlotView::exportPng(const QString& path, int width, int height) {
  if (plots_.empty()) return false;
  return plot_->savePng(path, width, height);
}

bool PlotView::exportCsv(const QString& path) const {
  const int i = currentPlot();
  if (i < 0) return false;
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) return false;
  QTextStream out(&f);
  const Plot& p = plots_[static_cast<std::size_t>(i)];
  // Long format: one row per point, so that series of different lengths share a file.
  out << "series," << (p.x_label.isEmpty() ? QString("x") : p.x_label) << ",value\n";
  for (const PlotSeries& s : p.series)
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      out << '"' << s.name << "\"," << QString::number(s.x[k], 'g', 12) << ',' << QString::number(s.y[k], 'g', 12)
          << '\n';
  for (const PlotMark& m : p.marks) out << "\"event: " << QString(m.label).replace('"', '\'') << "\"," << m.x << ",\n";
  return f.error() == QFile::NoError;
}

}  // namespace adit::widgets
