#pragma once
// MapVersionBox: a combo box of a project's map versions ("zone@v0002 — merge — review
// ready"), newest first per map, the current version marked. The workflow pages choose the
// version they work on with it. A choice made while the box is hidden (a project opened with
// the tab in the background) is announced when it is shown, so that a tab loads its map and
// 3D map only when the engineer goes there.

#include <QComboBox>

namespace adit::project {
class Project;
}

namespace adit::studio {

class MapVersionBox : public QComboBox {
  Q_OBJECT
 public:
  explicit MapVersionBox(QWidget* parent = nullptr);
  /// Lists `p`'s grid maps (or every map with `gridOnly` false), keeping the chosen version
  /// when it is still there; nullptr empties the box.
  void setProject(const project::Project* p, bool gridOnly = true);
  /// "" when nothing is chosen.
  QString mapId() const;
  QString version() const;
  /// False when the project has no such version.
  bool choose(const QString& mapId, const QString& version);

 signals:
  void versionChosen(const QString& mapId, const QString& version);

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  void announce();
  bool pending_ = false;
};

}  // namespace adit::studio
