#include "widgets/layer_list.hpp"

#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenu>
#include <QPainter>
#include <QSlider>

namespace adit::widgets {
namespace {

constexpr int kNameRole = Qt::UserRole + 1;       // the name as the view gave it
constexpr int kRemovableRole = Qt::UserRole + 2;  // offered in the context menu
constexpr int kWarningRole = Qt::UserRole + 3;    // why it is drawn apart
const char* const kOtherGroup = "__other_frames";

QIcon swatchIcon(const QColor& c) {
  QPixmap px(14, 14);
  px.fill(Qt::transparent);
  QPainter p(&px);
  p.setPen(QPen(Qt::black, 1));
  p.setBrush(c);
  p.drawRect(1, 1, 11, 11);
  return QIcon(px);
}

/// What tells two layers of one name apart: the folder of a file layer, else its id.
QString qualifier(const QString& id) {
  const QFileInfo f(id);
  return id.contains('/') ? f.dir().dirName() : id;
}

}  // namespace

LayerList::LayerList(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(2);
  setHeaderLabels({tr("Layer"), tr("Opacity")});
  setRootIsDecorated(false);
  setIndentation(12);  // the rows of the "Other frames" group
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  header()->setSectionResizeMode(1, QHeaderView::Fixed);
  header()->resizeSection(1, 90);
  header()->setStretchLastSection(false);
  setObjectName("layerList");
  connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int column) {
    const QString id = it->data(0, Qt::UserRole).toString();
    if (column == 0 && id != kOtherGroup) emit visibilityChanged(id, it->checkState(0) == Qt::Checked);
  });
  setContextMenuPolicy(Qt::CustomContextMenu);
  connect(this, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QTreeWidgetItem* it = itemAt(pos);
    if (!it || !it->data(0, kRemovableRole).toBool()) return;
    const QString id = it->data(0, Qt::UserRole).toString();
    QMenu menu(this);
    menu.addAction(tr("Remove layer"), this, [this, id] { emit removeRequested(id); });
    menu.exec(viewport()->mapToGlobal(pos));
  });
}

QList<QTreeWidgetItem*> LayerList::rows() const {
  QList<QTreeWidgetItem*> out;
  QTreeWidgetItem* group = nullptr;
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* it = topLevelItem(i);
    if (it->data(0, Qt::UserRole).toString() == kOtherGroup)
      group = it;
    else
      out << it;
  }
  if (group)
    for (int i = 0; i < group->childCount(); ++i) out << group->child(i);
  return out;
}

QTreeWidgetItem* LayerList::item(const QString& id) const {
  for (QTreeWidgetItem* it : rows())
    if (it->data(0, Qt::UserRole).toString() == id) return it;
  return nullptr;
}

QTreeWidgetItem* LayerList::otherGroup(bool create) {
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (topLevelItem(i)->data(0, Qt::UserRole).toString() == kOtherGroup) return topLevelItem(i);
  if (!create) return nullptr;
  auto* g = new QTreeWidgetItem(this);
  g->setData(0, Qt::UserRole, QString(kOtherGroup));
  g->setText(0, tr("⚠ Other frames (not aligned)"));
  g->setToolTip(0, tr("Layers in a frame this view cannot align to the rest: drawn where their own coordinates "
                      "say, which is not where they are"));
  g->setForeground(0, QColor(200, 110, 0));
  g->setFlags(Qt::ItemIsEnabled);
  g->setFirstColumnSpanned(true);
  g->setExpanded(true);
  return g;
}

void LayerList::setLayerWarning(const QString& id, const QString& warning) {
  const QSignalBlocker block(this);
  QTreeWidgetItem* it = item(id);
  if (!it || it->data(0, kWarningRole).toString() == warning) return;
  QWidget* slider = itemWidget(it, 1);
  const int sliderValue = slider ? qobject_cast<QSlider*>(slider)->value() : 100;
  const bool hadSlider = slider != nullptr;
  QTreeWidgetItem* parent = it->parent();
  QTreeWidgetItem* taken =
      parent ? parent->takeChild(parent->indexOfChild(it)) : takeTopLevelItem(indexOfTopLevelItem(it));
  taken->setData(0, kWarningRole, warning);
  taken->setToolTip(0, warning.isEmpty() ? taken->data(0, kNameRole).toString() : warning);
  taken->setForeground(0, warning.isEmpty() ? palette().color(QPalette::Text) : QColor(200, 110, 0));
  if (warning.isEmpty()) {
    QTreeWidgetItem* g = otherGroup(false);
    insertTopLevelItem(g ? indexOfTopLevelItem(g) : topLevelItemCount(), taken);
  } else {
    QTreeWidgetItem* g = otherGroup(true);
    g->addChild(taken);
    g->setExpanded(true);
  }
  if (QTreeWidgetItem* g = otherGroup(false); g && g->childCount() == 0) delete g;
  if (hadSlider) {  // a moved row loses its widget: a new slider in its place
    const QString name = taken->data(0, kNameRole).toString();
    auto* s = new QSlider(Qt::Horizontal);
    s->setRange(0, 100);
    s->setValue(sliderValue);
    s->setObjectName("opacity:" + id);
    s->setToolTip(tr("opacity of %1").arg(name));
    setItemWidget(taken, 1, s);
    connect(s, &QSlider::valueChanged, this, [this, id](int v) { emit opacityChanged(id, v / 100.0); });
  }
}

QString LayerList::layerWarning(const QString& id) const {
  const QTreeWidgetItem* it = item(id);
  return it ? it->data(0, kWarningRole).toString() : QString();
}

void LayerList::setLayer(const QString& id, const QString& name, bool visible, double opacity, bool hasOpacity,
                         const QColor& swatch, bool removable) {
  const QSignalBlocker block(this);
  QTreeWidgetItem* it = item(id);
  if (!it) {
    it = new QTreeWidgetItem(this);
    it->setData(0, Qt::UserRole, id);
    it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
    if (hasOpacity) {
      auto* slider = new QSlider(Qt::Horizontal);
      slider->setRange(0, 100);
      slider->setObjectName("opacity:" + id);
      slider->setToolTip(tr("opacity of %1").arg(name));
      setItemWidget(it, 1, slider);
      connect(slider, &QSlider::valueChanged, this, [this, id](int v) { emit opacityChanged(id, v / 100.0); });
    }
  }
  it->setData(0, kNameRole, name);
  it->setData(0, kRemovableRole, removable);
  it->setIcon(0, swatch.isValid() ? swatchIcon(swatch) : QIcon());
  if (it->data(0, kWarningRole).toString().isEmpty()) it->setToolTip(0, id.contains('/') ? id : name);
  makeNamesUnique();
  showState(id, visible, opacity);
}

void LayerList::makeNamesUnique() {
  const QSignalBlocker block(this);
  QHash<QString, int> count;
  const QList<QTreeWidgetItem*> all = rows();
  for (QTreeWidgetItem* it : all) ++count[it->data(0, kNameRole).toString()];
  for (QTreeWidgetItem* it : all) {
    const QString name = it->data(0, kNameRole).toString();
    it->setText(0, count.value(name) > 1 ? QString("%1 (%2)").arg(name, qualifier(it->data(0, Qt::UserRole).toString()))
                                         : name);
  }
}

QString LayerList::layerName(const QString& id) const {
  const QTreeWidgetItem* it = item(id);
  return it ? it->text(0) : QString();
}

void LayerList::removeLayer(const QString& id) {
  delete item(id);
  if (QTreeWidgetItem* g = otherGroup(false); g && g->childCount() == 0) delete g;
  makeNamesUnique();
}
bool LayerList::hasLayer(const QString& id) const { return item(id) != nullptr; }

bool LayerList::isLayerVisible(const QString& id) const {
  const QTreeWidgetItem* it = item(id);
  return it && it->checkState(0) == Qt::Checked;
}

double LayerList::layerOpacity(const QString& id) const {
  QTreeWidgetItem* it = item(id);
  auto* slider = it ? qobject_cast<QSlider*>(itemWidget(it, 1)) : nullptr;
  return slider ? slider->value() / 100.0 : 1.0;
}

void LayerList::showState(const QString& id, bool visible, double opacity) {
  QTreeWidgetItem* it = item(id);
  if (!it) return;
  const QSignalBlocker block(this);
  it->setCheckState(0, visible ? Qt::Checked : Qt::Unchecked);
  if (auto* slider = qobject_cast<QSlider*>(itemWidget(it, 1))) {
    const QSignalBlocker blockSlider(slider);
    slider->setValue(static_cast<int>(opacity * 100 + 0.5));
  }
}

QStringList LayerList::layerIds() const {
  QStringList ids;
  for (QTreeWidgetItem* it : rows()) ids << it->data(0, Qt::UserRole).toString();
  return ids;
}

}  // namespace adit::widgets
