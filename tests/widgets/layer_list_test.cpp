// LayerList: two layers of one name are told apart by their folder; a removable layer offers
// removal, the others do not; a swatch is the layer's legend.
#include "widgets/layer_list.hpp"

#include <QMenu>
#include <QSignalSpy>
#include <QtTest>

using adit::widgets::LayerList;

class LayerListTest : public QObject {
  Q_OBJECT
 private slots:
  void layersOfTheSameNameAreToldApartByTheirFolder() {
    LayerList list;
    list.setLayer("/p/runs/0001-slam/map.pcd", "map.pcd", true, 1.0);
    QCOMPARE(list.layerName("/p/runs/0001-slam/map.pcd"), QString("map.pcd"));
    list.setLayer("/p/runs/0004-slam/map.pcd", "map.pcd", true, 1.0);
    QCOMPARE(list.layerName("/p/runs/0001-slam/map.pcd"), QString("map.pcd (0001-slam)"));
    QCOMPARE(list.layerName("/p/runs/0004-slam/map.pcd"), QString("map.pcd (0004-slam)"));
    list.removeLayer("/p/runs/0004-slam/map.pcd");
    QCOMPARE(list.layerName("/p/runs/0001-slam/map.pcd"), QString("map.pcd"));
  }

  void aSwatchIsTheLayersLegend() {
    LayerList list;
    list.setLayer("gt", "ground truth", true, 1.0, false, QColor(0, 160, 0));
    list.setLayer("map", "map", true, 1.0);
    QVERIFY(!list.topLevelItem(0)->icon(0).isNull());
    QVERIFY(list.topLevelItem(1)->icon(0).isNull());
  }

  void removalIsAskedOnlyForRemovableLayers() {
    LayerList list;
    list.resize(300, 200);
    list.show();
    QVERIFY(QTest::qWaitForWindowExposed(&list));
    list.setLayer("gt", "ground truth", true, 1.0, false, QColor(), true);
    list.setLayer("occupancy", "Occupancy", true, 1.0, true, QColor(), false);
    QSignalSpy remove(&list, &LayerList::removeRequested);
    // The context menu of the removable layer has the action; choosing it asks the view.
    QTimer::singleShot(200, [&] {
      auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
      QVERIFY(menu);
      QCOMPARE(menu->actions().size(), 1);
      menu->actions().first()->trigger();
      menu->close();
    });
    emit list.customContextMenuRequested(list.visualItemRect(list.topLevelItem(0)).center());
    QCOMPARE(remove.count(), 1);
    QCOMPARE(remove[0][0].toString(), QString("gt"));
    // The map's own layer offers nothing: no menu opens.
    emit list.customContextMenuRequested(list.visualItemRect(list.topLevelItem(1)).center());
    QVERIFY(!QApplication::activePopupWidget());
  }

  void aLayerDrawnApartIsListedUnderOtherFramesWithItsWarning() {
    LayerList list;
    list.setLayer("/a/map.pcd", "map.pcd", true, 1.0);
    list.setLayer("/a/truth.tum", "truth.tum", true, 1.0, false, Qt::white, true);
    QSignalSpy visibility(&list, &LayerList::visibilityChanged);
    list.setLayerWarning("/a/truth.tum", "in the simulator's world: drawn apart");
    QCOMPARE(list.topLevelItemCount(), 2);  // the map, and the group holding the truth
    QTreeWidgetItem* group = list.topLevelItem(1);
    QCOMPARE(group->childCount(), 1);
    QVERIFY(group->text(0).contains("Other frames"));
    QCOMPARE(group->child(0)->toolTip(0), QString("in the simulator's world: drawn apart"));
    QCOMPARE(list.layerIds(), (QStringList{"/a/map.pcd", "/a/truth.tum"}));
    QVERIFY(list.isLayerVisible("/a/truth.tum"));
    group->child(0)->setCheckState(0, Qt::Unchecked);  // its switch still works
    QCOMPARE(visibility.count(), 1);
    list.setLayerWarning("/a/truth.tum", "");
    QCOMPARE(list.topLevelItemCount(), 2);  // back with the others; the empty group is gone
    QVERIFY(list.layerWarning("/a/truth.tum").isEmpty());
    QCOMPARE(list.topLevelItem(1)->data(0, Qt::UserRole).toString(), QString("/a/truth.tum"));
  }
};

QTEST_MAIN(LayerListTest)
#include "layer_list_test.moc"
