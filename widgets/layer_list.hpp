#pragma once
// LayerList: the layers of a view, each with a visibility check box and an opacity
// slider (0..100 %). Views own one and react to its signals.

#include <QTreeWidget>

namespace adit::widgets {

class LayerList : public QTreeWidget {
  Q_OBJECT
 public:
  explicit LayerList(QWidget* parent = nullptr);

  /// Adds or updates a layer row (keeps its place).
  void setLayer(const QString& id, const QString& name, bool visible, double opacity, bool hasOpacity = true);
  void removeLayer(const QString& id);
  bool hasLayer(const QString& id) const;
  bool isLayerVisible(const QString& id) const;
  double layerOpacity(const QString& id) const;
  /// Sets the controls without emitting signals.
  void showState(const QString& id, bool visible, double opacity);
  QStringList layerIds() const;
  /// Views whose layers have no opacity hide that column.
  void setOpacityColumnVisible(bool on) { setColumnHidden(1, !on); }

 signals:
  void visibilityChanged(const QString& id, bool visible);
  void opacityChanged(const QString& id, double opacity);

 private:
  QTreeWidgetItem* item(const QString& id) const;
};

}  // namespace adit::widgets
