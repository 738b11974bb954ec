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
  header()->setSectionResizeMode(0, QHeaderView::Stretch);
  header()->setSectionResizeMode(1, QHeaderView::Fixed);
  header()->resizeSection(1, 90);
  header()->setStretchLastSection(false);
  setObjectName("layerList");
  connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int column) {
    if (column == 0) emit visibilityChanged(it->data(0, Qt::UserRole).toString(), it->checkState(0) == Qt::Checked);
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

QTreeWidgetItem* LayerList::item(const QString& id) const {
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (topLevelItem(i)->data(0, Qt::UserRole).toString() == id) return topLevelItem(i);
  return nullptr;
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
  it->setToolTip(0, id.contains('/') ? id : name);
  makeNamesUnique();
  showState(id, visible, opacity);
}

void LayerList::makeNamesUnique() {
  const QSignalBlocker block(this);
  QHash<QString, int> count;
  for (int i = 0; i < topLevelItemCount(); ++i) ++count[topLevelItem(i)->data(0, kNameRole).toString()];
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* it = topLevelItem(i);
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
  for (int i = 0; i < topLevelItemCount(); ++i) ids << topLevelItem(i)->data(0, Qt::UserRole).toString();
  return ids;
}

}  // namespace adit::widgets
