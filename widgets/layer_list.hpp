#pragma once
// LayerList: the layers of a view, each with a visibility check box, an opacity slider
// (0..100 %), a colour swatch for layers drawn in one colour (a trajectory's legend), and
// "Remove layer" in its context menu for layers that can go. Two layers of the same name
// (map.pcd of two runs) are told apart by the folder they come from. Views own one and react
// to its signals.

#include <QTreeWidget>

namespace adit::widgets {

class LayerList : public QTreeWidget {
  Q_OBJECT
 public:
  explicit LayerList(QWidget* parent = nullptr);

  /// Adds or updates a layer row (keeps its place). `swatch`: the colour it is drawn in (shown
  /// as its legend), invalid for none; `removable`: offered in the context menu.
  void setLayer(const QString& id, const QString& name, bool visible, double opacity, bool hasOpacity = true,
                const QColor& swatch = QColor(), bool removable = false);
  /// The name shown (made unique).
  QString layerName(const QString& id) const;
  void removeLayer(const QString& id);
  bool hasLayer(const QString& id) const;
  bool isLayerVisible(const QString& id) const;
  double layerOpacity(const QString& id) const;
  /// Sets the controls without emitting signals.
  void showState(const QString& id, bool visible, double opacity);
  QStringList layerIds() const;
  /// A layer drawn apart (e.g. in a frame the view cannot align to): listed under a group
  /// "Other frames" with the warning as its tooltip; "" puts it back with the others.
  void setLayerWarning(const QString& id, const QString& warning);
  QString layerWarning(const QString& id) const;
  /// Views whose layers have no opacity hide that column.
  void setOpacityColumnVisible(bool on) { setColumnHidden(1, !on); }

 signals:
  void visibilityChanged(const QString& id, bool visible);
  void opacityChanged(const QString& id, double opacity);
  /// "Remove layer" chosen for a removable layer (the view removes it).
  void removeRequested(const QString& id);

 private:
  QTreeWidgetItem* item(const QString& id) const;
  QList<QTreeWidgetItem*> rows() const;  ///< every layer's row, the grouped ones after the others
  QTreeWidgetItem* otherGroup(bool create);
  void makeNamesUnique();
};

}  // namespace adit::widgets
