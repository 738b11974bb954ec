#include "widgets/layer_list.hpp"

#include <QHeaderView>
#include <QSlider>

namespace adit::widgets {

LayerList::LayerList(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(2);
  setHeaderLabels({tr("Layer"), tr("Opacity")});
  setRootIsDecorated(false);
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  header()->setSectionResizeMode(1, QHeaderView::Fixed);
  header()->resizeSection(1, 90);
  header()->setStretchLastSection(false);
  setObjectName("layerList");
  connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int column) {
    if (column == 0) emit visibilityChanged(it->data(0, Qt::UserRole).toString(), it->checkState(0) == Qt::Checked);
  });
}

QTreeWidgetItem* LayerList::item(const QString& id) const {
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (topLevelItem(i)->data(0, Qt::UserRole).toString() == id) return topLevelItem(i);
  return nullptr;
}

void LayerList::setLayer(const QString& id, const QString& name, bool visible, double opacity, bool hasOpacity) {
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
  it->setText(0, name);
  it->setToolTip(0, name);
  showState(id, visible, opacity);
}

void LayerList::removeLayer(const QString& id) { delete item(id); }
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
  for (int i = 0; i < topLevelItemCount(); ++i) ids << topLevelItem(i)->data(0, Qt::UserRole).toString();
  return ids;
}

}  // namespace adit::widgets
