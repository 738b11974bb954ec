#pragma once
// The Zones tab: the vehicle layers of a map (keepout and speed zones, named target poses)
// drawn and edited over one of its versions with ZoneEditor, listed beside the map with the
// chosen one's properties (name, speed limit, target kind and heading), previewed as the
// nav2 masks the bundle will carry, and saved as the map's next zone-set version in the project.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace adit::widgets {
class GridMapView;
}

namespace adit::studio {

class MapVersionBox;
class PageHost;
class ZoneEditor;

class ZonesPage : public QWidget {
  Q_OBJECT
 public:
  explicit ZonesPage(PageHost* host, QWidget* parent = nullptr);

  void refresh();
  /// The zones of map `mapId` over its version `version`. False for an unknown version.
  bool showVersion(const QString& mapId, const QString& version);
  QString mapId() const { return map_id_; }
  ZoneEditor* editor() const { return editor_; }
  widgets::GridMapView* mapView() const { return map_; }
  /// Saves the zones as the map's next zone-set version (the current one when unchanged).
  /// Returns its id ("" when refused, reported).
  QString save();
  bool unsaved() const;
  /// Deletes the chosen zone or target (undoable).
  bool deleteSelected();
  QString stateText() const;

 private:
  void listZones();
  void showSelected();
  void applyProperties();

  PageHost* host_;
  MapVersionBox* versions_;
  widgets::GridMapView* map_;
  ZoneEditor* editor_;
  QTreeWidget* list_;
  QLineEdit* name_;
  QComboBox *type_, *kind_;
  QDoubleSpinBox *limit_, *yaw_;
  QCheckBox* masks_;
  QPushButton *save_, *delete_;
  QLabel *state_, *maskNote_;
  QString map_id_;
  std::string saved_json_;  // the stored version's set, to tell unsaved changes
  bool showing_ = false;    // filling the property editors, not the user
};

}  // namespace adit::studio
