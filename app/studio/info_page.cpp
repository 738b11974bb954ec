#include "app/studio/info_page.hpp"

#include <QDateTime>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QVector3D>
#include <cmath>

#include "app/studio/documents.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
QTreeWidgetItem* row(QTreeWidget* t, const QString& k, const QString& v) {
  auto* i = new QTreeWidgetItem(t, {k, v});
  i->setToolTip(1, v);
  return i;
}
}  // namespace

InfoPage::InfoPage(QWidget* parent)
    : QWidget(parent), title_(new QLabel), tree_(new QTreeWidget), rerun_(new QPushButton(tr("Run again..."))) {
  title_->setObjectName("stepTitle");
  title_->setWordWrap(true);
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Property"), tr("Value")});
  tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  tree_->setObjectName("infoTree");
  rerun_->setToolTip(tr("Show this run's step with its parameters, ready to run again"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(title_);
  layout->addWidget(tree_, 1);
  layout->addWidget(rerun_, 0, Qt::AlignRight);
  connect(rerun_, &QPushButton::clicked, this, [this] { emit rerunRequested(run_id_); });
}

void InfoPage::begin(const QString& title) {
  title_->setText(title);
  tree_->clear();
  rerun_->hide();
}

void InfoPage::showLog(const LogContents& log) {
  begin(QFileInfo(log.path).fileName());
  const QLocale l;
  row(tree_, tr("file"), log.path);
  row(tree_, tr("size"), l.formattedDataSize(static_cast<qint64>(log.bytes)));
  row(tree_, tr("duration"), tr("%1 s").arg(log.duration_s, 0, 'f', 1));
  row(tree_, tr("messages"), l.toString(static_cast<qulonglong>(log.messages)));
  row(tree_, tr("compression"), log.compression);
  auto* topics = row(tree_, tr("topics"), QString::number(log.topics.size()));
  for (const io::TopicInfo& t : log.topics) {
    auto* item = new QTreeWidgetItem(topics, {q(t.name), q(t.type)});
    new QTreeWidgetItem(item, {tr("messages"), l.toString(static_cast<qulonglong>(t.count))});
    new QTreeWidgetItem(item, {tr("rate"), tr("%1 Hz").arg(t.rate_hz, 0, 'f', 1)});
    if (!t.frame_id.empty()) new QTreeWidgetItem(item, {tr("frame"), q(t.frame_id)});
    if (!t.details.empty()) new QTreeWidgetItem(item, {tr("recognised"), q(t.details)});
  }
  topics->setExpanded(true);
}

void InfoPage::showRun(const project::RunRecord& run, const QString& outputFolder, int warnings, int failures) {
  begin(tr("Run %1: %2").arg(q(run.id), q(run.step)));
  // A run that succeeded can still carry warnings (a delocalization): said beside its status.
  QString status = q(project::toString(run.status));
  if (warnings > 0) status += tr(" with %n warning(s) (see Results)", "", warnings);
  auto* statusRow = row(tree_, tr("status"), status);
  if (failures > 0)
    statusRow->setForeground(1, QBrush(QColor(198, 40, 40)));
  else if (warnings > 0)
    statusRow->setForeground(1, QBrush(QColor(160, 100, 0)));
  if (!run.error.empty()) row(tree_, tr("error"), q(run.error))->setForeground(1, QBrush(QColor(198, 40, 40)));
  row(tree_, tr("started"), q(run.started));
  row(tree_, tr("finished"), q(run.finished));
  row(tree_, tr("duration"), tr("%1 s").arg(run.duration_s, 0, 'f', 1));
  row(tree_, tr("tool"), q(run.tool));
  row(tree_, tr("output"), outputFolder);
  auto* inputs = row(tree_, tr("inputs"), QString::number(run.inputs.size()));
  for (const auto& in : run.inputs) {
    auto* item = new QTreeWidgetItem(inputs, {q(in.name), q(in.value)});
    if (!in.sha256.empty()) item->setToolTip(1, tr("SHA-256 %1").arg(q(in.sha256)));
  }
  if (!run.summary.empty()) {
    auto* summary = row(tree_, tr("summary"), QString());
    for (const QString& line : q(run.summary).split('\n', Qt::SkipEmptyParts))
      new QTreeWidgetItem(summary, {QString(), line});
    summary->setExpanded(true);
  }
  auto* params = row(tree_, tr("parameters"), tr("(YAML)"));
  for (const QString& line : q(run.params).split('\n', Qt::SkipEmptyParts))
    new QTreeWidgetItem(params, {QString(), line});
  run_id_ = q(run.id);
  rerun_->show();
}

void InfoPage::showPoint(const QVector3D& p, const QString& layer, double intensity) {
  begin(tr("Picked point"));
  row(tree_, tr("x"), tr("%1 m").arg(p.x(), 0, 'f', 3));
  row(tree_, tr("y"), tr("%1 m").arg(p.y(), 0, 'f', 3));
  row(tree_, tr("z"), tr("%1 m").arg(p.z(), 0, 'f', 3));
  if (!layer.isEmpty()) row(tree_, tr("layer"), layer);
  if (!std::isnan(intensity)) row(tree_, tr("intensity"), QString::number(intensity, 'g', 4));
}

void InfoPage::showFile(const QString& path, const QString& kind) {
  const QFileInfo f(path);
  begin(f.fileName());
  row(tree_, tr("file"), f.absoluteFilePath());
  row(tree_, tr("kind"), QString(kind).replace('_', ' '));
  if (f.isFile()) row(tree_, tr("size"), QLocale().formattedDataSize(f.size()));
  row(tree_, tr("modified"), f.lastModified().toString(Qt::ISODate));
  if (!f.exists()) row(tree_, tr("state"), tr("missing"));
}

}  // namespace adit::studio
