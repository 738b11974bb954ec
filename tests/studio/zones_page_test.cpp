// The Zones tab, driven as an engineer does: a keepout zone clicked vertex by vertex on the
// map, a speed zone whose corner snaps onto the keepout's, a vertex dragged, a target pose
// pressed and dragged towards its heading, undo / redo, the masks previewed, and the set saved
// as the map's zone-set version in the project.
#include <QGraphicsView>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <memory>

#include "app/studio/main_window.hpp"
#include "app/studio/zone_editor.hpp"
#include "app/studio/zones_page.hpp"
#include "tests/studio/workflow_project.hpp"
#include "widgets/grid_map_view.hpp"

using adit::studio::MainWindow;
using adit::studio::ZoneEditor;

class ZonesPageTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  QString project_;

  static void click(adit::widgets::GridMapView* map, const QPointF& world) {
    QTest::mouseClick(map->view()->viewport(), Qt::LeftButton, {}, map->viewPosOf(world));
  }

 private slots:
  void init() {
    dir_ = std::make_unique<adit::test::TempDir>();
    adit::test::makeWorkflowProject(*dir_);
    project_ = QString::fromStdString(dir_->file("workflow.adit"));
  }

  void zonesAndTargetsDrawnOnTheMapAreSavedAsTheMapsZoneSet() {
    {
      MainWindow w(MainWindow::Options{false, false});
      w.resize(1280, 800);
      w.show();
      QVERIFY(w.openProject(project_));
      QString error;
      QVERIFY2(w.showWorkflowPage("zones", "room", &error), qPrintable(error));
      adit::studio::ZonesPage* page = w.zonesPage();
      adit::widgets::GridMapView* map = page->mapView();
      ZoneEditor* editor = page->editor();
      QApplication::processEvents();

      // A keepout zone around the pillar at (1..2, 1..2) m, closed by clicking its first vertex.
      editor->setTool(ZoneEditor::Tool::Keepout);
      for (const QPointF& p : {QPointF(1, 1), QPointF(2, 1), QPointF(2, 2), QPointF(1, 2), QPointF(1, 1)})
        click(map, p);
      QCOMPARE(editor->zones().zones.size(), std::size_t(1));
      const adit::bundle::Zone k = editor->zones().zones[0];  // a copy: the set is replaced by each change
      QCOMPARE(QString::fromStdString(k.type), QString("keepout"));
      QCOMPARE(k.polygon.size(), std::size_t(4));
      const double cell = 1.0 / std::abs(map->view()->transform().m11());  // one screen pixel [m]
      QVERIFY(std::abs(k.polygon[2].x() - 2) < 2 * cell && std::abs(k.polygon[2].y() - 2) < 2 * cell);

      // A speed zone whose first corner is placed 3 pixels off the keepout's corner: it snaps onto it.
      editor->setTool(ZoneEditor::Tool::Speed);
      const QString s = editor->addZone({QPointF(2 + 3 * cell, 2), QPointF(5, 2), QPointF(5, 4), QPointF(2, 4)});
      QCOMPARE(s, QString("S1"));
      const adit::bundle::Zone speed = editor->zones().zones[1];
      QCOMPARE(speed.polygon[0].x(), k.polygon[2].x());
      QCOMPARE(speed.polygon[0].y(), k.polygon[2].y());
      QCOMPARE(speed.percent, 50.0);

      // Its far corner dragged with the select tool from (5, 4) to (6, 5).
      editor->setTool(ZoneEditor::Tool::Select);
      QTest::mousePress(map->view()->viewport(), Qt::LeftButton, {}, map->viewPosOf(QPointF(5, 4)));
      QTest::mouseMove(map->view()->viewport(), map->viewPosOf(QPointF(5.5, 4.5)));
      QTest::mouseMove(map->view()->viewport(), map->viewPosOf(QPointF(6, 5)));
      QTest::mouseRelease(map->view()->viewport(), Qt::LeftButton, {}, map->viewPosOf(QPointF(6, 5)));
      QVERIFY(std::abs(editor->zones().zones[1].polygon[2].x() - 6) < 2 * cell);
      QVERIFY(std::abs(editor->zones().zones[1].polygon[2].y() - 5) < 2 * cell);

      // A target: pressed at (7, 6), dragged towards +y: heading 90 degrees.
      editor->setTool(ZoneEditor::Tool::Target);
      QTest::mousePress(map->view()->viewport(), Qt::LeftButton, {}, map->viewPosOf(QPointF(7, 6)));
      QTest::mouseMove(map->view()->viewport(), map->viewPosOf(QPointF(7, 7)));
      QTest::mouseRelease(map->view()->viewport(), Qt::LeftButton, {}, map->viewPosOf(QPointF(7, 7)));
      QCOMPARE(editor->zones().targets.size(), std::size_t(1));
      QVERIFY(std::abs(editor->zones().targets[0].yaw - M_PI / 2) < 0.05);

      // Undo takes the target back, redo brings it again.
      editor->undoStack()->undo();
      QVERIFY(editor->zones().targets.empty());
      editor->undoStack()->redo();
      QCOMPARE(editor->zones().targets.size(), std::size_t(1));

      // The masks the vehicle gets: the keepout's and the speed zone's cells.
      QVERIFY(editor->showMasks(true));
      QVERIFY2(editor->keepoutCells() >= 19 * 19 && editor->keepoutCells() <= 21 * 21,
               qPrintable(QString::number(editor->keepoutCells())));
      QVERIFY(editor->speedCells() > 60 * 40);

      QVERIFY(page->unsaved());
      QCOMPARE(page->save(), QString("z0001"));
      QVERIFY(!page->unsaved());
      QVERIFY(page->stateText().contains("z0001"));
      QVERIFY(w.closeProject());
    }
    const auto p = adit::project::Project::open(project_.toStdString(), adit::project::Project::Access::ReadOnly);
    const auto* sets = p.zoneSets("room");
    QVERIFY(sets && sets->versions.size() == 1);
    const auto z = adit::bundle::readZoneSet(sets->versions.back().json, "zones");
    QCOMPARE(z.zones.size(), std::size_t(2));
    QCOMPARE(z.targets.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(z.zones[0].type), QString("keepout"));
  }

  void mixingPercentAndAbsoluteSpeedZonesIsRefusedWhenSaved() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    QString error;
    QVERIFY(w.showWorkflowPage("zones", "room", &error));
    ZoneEditor* editor = w.zonesPage()->editor();
    adit::bundle::ZoneSet z;
    adit::bundle::Zone a, b;
    a.id = "S1", a.type = "speed", a.percent = 40, a.polygon = {{1, 1}, {2, 1}, {2, 2}};
    b.id = "S2", b.type = "speed", b.speed_mps = 1.5, b.polygon = {{4, 4}, {5, 4}, {5, 5}};
    z.zones = {a, b};
    editor->change(z, "two kinds");
    const int errors = w.errorCount();
    QVERIFY(w.zonesPage()->save().isEmpty());
    QCOMPARE(w.errorCount(), errors + 1);
    QVERIFY(w.project()->zoneSets("room") == nullptr);
  }
};

QTEST_MAIN(ZonesPageTest)
#include "zones_page_test.moc"
