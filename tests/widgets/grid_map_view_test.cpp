// GridMapView: a known map shows each cell at its world position, with layers, the cursor
// report, 1:1 zoom and measuring.
#include "widgets/grid_map_view.hpp"

#include <QGraphicsView>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QtTest>

#include "tests/widgets/gui_test_support.hpp"
#include "widgets/grid_map_images.hpp"
#include "widgets/layer_list.hpp"

using adit::core::GridMap;
using adit::widgets::GridMapView;

namespace {

// 40 x 30 cells of 0.1 m at origin (-1, 2): free, a wall along row 5, an unknown block at
// x 30..35, y 20..25, and one 50 % cell at (10, 10).
GridMap knownMap() {
  GridMap m(40, 30, 0.1, adit::core::Pose2(-1, 2, 0), 0);
  for (int x = 0; x < 40; ++x) m.at(x, 5) = 100;
  for (int y = 20; y < 26; ++y)
    for (int x = 30; x < 36; ++x) m.at(x, y) = GridMap::kUnknown;
  m.at(10, 10) = 50;
  return m;
}

QPointF centreOf(const GridMap& m, int cx, int cy) {
  return {m.origin.x + (cx + 0.5) * m.resolution, m.origin.y + (cy + 0.5) * m.resolution};
}

QRgb pixelAtCell(GridMapView& v, const GridMap& m, int cx, int cy) {
  const QImage img = v.renderImage();
  const QPoint p = v.viewPosOf(centreOf(m, cx, cy));
  return img.pixel(p);
}

struct Shown {
  GridMapView view;
  GridMap map = knownMap();
  Shown() {
    view.resize(800, 600);
    view.show();
    view.setMap(map, "known.yaml");
    if (!QTest::qWaitForWindowExposed(&view)) qWarning("window not exposed");
    view.fitToWindow();
  }
};

}  // namespace

class GridMapViewTest : public QObject {
  Q_OBJECT
 private slots:
  void showsAKnownMapCellByCellAtItsWorldPosition() {
    Shown s;
    QCOMPARE(pixelAtCell(s.view, s.map, 3, 5), qRgb(0, 0, 0));         // wall
    QCOMPARE(pixelAtCell(s.view, s.map, 3, 12), qRgb(255, 255, 255));  // free
    QCOMPARE(pixelAtCell(s.view, s.map, 32, 22), adit::widgets::kUnknownCell.rgb());
    QCOMPARE(qRed(pixelAtCell(s.view, s.map, 10, 10)), 127);  // 50 %: mid grey
    // y is up: the wall row sits below the middle of the map on screen.
    QVERIFY(s.view.viewPosOf(centreOf(s.map, 3, 5)).y() > s.view.viewPosOf(centreOf(s.map, 3, 20)).y());
    QVERIFY(adit::test::contentShare(s.view.renderImage()) > 0.02);
  }

  void oneCellWallsStayVisibleWhenTheMapIsSmallerThanThePixels() {
    // 2000 x 1600 cells of 0.05 m (a zone's map) with one-cell walls, fitted into 800 x 600:
    // about 0.35 pixels per cell. Ten walls each way, 7 cells apart: each falls on another
    // phase of the screen's pixel grid, so that sampling one cell per pixel would drop some.
    GridMap m(2000, 1600, 0.05, adit::core::Pose2(0, 0, 0), 0);
    for (int k = 0; k < 10; ++k) {
      for (int x = 0; x < 2000; ++x) m.at(x, 700 + 7 * k) = 100;
      for (int y = 0; y < 1600; ++y) m.at(1000 + 7 * k, y) = 100;
    }
    GridMapView view;
    view.resize(800, 600);
    view.show();
    view.setMap(m, "zone.yaml");
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.fitToWindow();
    QVERIFY(view.pixelsPerCell() < 0.5);
    const QImage img = view.renderImage();
    const auto darkNear = [&](QPoint p, QPoint step) {
      for (int d = -1; d <= 1; ++d)
        if (qGray(img.pixel(p + d * step)) < 80) return true;
      return false;
    };
    // Each wall, at a point away from the others' crossings, is dark on screen.
    int seen = 0;
    for (int k = 0; k < 10; ++k) {
      seen += darkNear(view.viewPosOf(QPointF(300.5 * 0.05, (700 + 7 * k + 0.5) * 0.05)), QPoint(0, 1));
      seen += darkNear(view.viewPosOf(QPointF((1000 + 7 * k + 0.5) * 0.05, 300.5 * 0.05)), QPoint(1, 0));
    }
    QCOMPARE(seen, 20);
    // Zoomed in, the map itself is shown again, cell for cell (4 pixels per cell).
    view.zoomOneToOne();
    view.zoomBy(4);
    const QImage full = view.renderImage();
    const QPoint wall = view.viewPosOf(QPointF(1007.5 * 0.05, 800.5 * 0.05));  // the view keeps its centre
    QCOMPARE(full.pixel(wall), qRgb(0, 0, 0));
    QCOMPARE(full.pixel(wall + QPoint(6, 0)), qRgb(255, 255, 255));
  }

  void thePoseToolGivesThePositionPressedAndTheHeadingDragged() {
    Shown s;
    QSignalSpy pose(&s.view, &GridMapView::poseSet);
    s.view.setTool(GridMapView::Tool::Pose);
    const QPoint a = s.view.viewPosOf(QPointF(0.5, 3.0)), b = s.view.viewPosOf(QPointF(0.5, 4.0));
    QWidget* vp = s.view.view()->viewport();
    QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, a);
    QMouseEvent move(QEvent::MouseMove, b, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(vp, &move);
    QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, b);
    QCOMPARE(pose.count(), 1);
    QVERIFY(std::abs(pose[0][0].toDouble() - 0.5) < 0.05);
    QVERIFY(std::abs(pose[0][1].toDouble() - 3.0) < 0.05);
    QVERIFY2(std::abs(pose[0][2].toDouble() - 90.0) < 3.0, qPrintable(QString::number(pose[0][2].toDouble())));
  }

  void oneToOneShowsOneCellPerScreenPixel() {
    Shown s;
    s.view.zoomOneToOne();
    QVERIFY(std::abs(s.view.pixelsPerCell() - 1.0) < 1e-9);
    const QPoint a = s.view.viewPosOf(centreOf(s.map, 10, 10));
    const QPoint b = s.view.viewPosOf(centreOf(s.map, 20, 10));
    QCOMPARE(b.x() - a.x(), 10);
    s.view.zoomBy(2);
    QVERIFY(std::abs(s.view.pixelsPerCell() - 2.0) < 1e-9);
  }

  void theCursorReportsWorldCoordinatesCellAndValue() {
    Shown s;
    QSignalSpy moved(&s.view, &GridMapView::cursorMoved);
    const QPoint at = s.view.viewPosOf(centreOf(s.map, 7, 5));
    QMouseEvent move(QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(s.view.view()->viewport(), &move);
    QCOMPARE(moved.count(), 1);
    const QPointF w = moved[0][0].toPointF();
    QVERIFY(std::abs(w.x() - centreOf(s.map, 7, 5).x()) < 0.05);
    QVERIFY(std::abs(w.y() - centreOf(s.map, 7, 5).y()) < 0.05);
    QCOMPARE(moved[0][1].toInt(), 7);
    QCOMPARE(moved[0][2].toInt(), 5);
    QCOMPARE(moved[0][3].toInt(), 100);
    QCOMPARE(moved[0][4].toBool(), true);
  }

  void theMeasureToolGivesTheDistanceOfADrag() {
    Shown s;
    s.view.setTool(GridMapView::Tool::Measure);
    QSignalSpy measured(&s.view, &GridMapView::measured);
    const QPoint a = s.view.viewPosOf(QPointF(0, 2.5));
    const QPoint b = s.view.viewPosOf(QPointF(2, 2.5));
    QWidget* vp = s.view.view()->viewport();
    QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, a);
    QMouseEvent move(QEvent::MouseMove, b, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(vp, &move);
    QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, b);
    QCOMPARE(measured.count(), 1);
    // Within a screen pixel of the true 2 m.
    const double metresPerPixel = s.map.resolution / s.view.pixelsPerCell();
    QVERIFY(std::abs(measured[0][0].toDouble() - 2.0) < 2 * metresPerPixel);
    QCOMPARE(s.view.measure(QPointF(0, 0), QPointF(3, 4)), 5.0);
  }

  void layersCanBeHiddenAndFaded() {
    Shown s;
    QCOMPARE(s.view.layers(), (QStringList{"occupancy", "probability"}));
    s.view.setLayerVisible("occupancy", false);
    QVERIFY(pixelAtCell(s.view, s.map, 3, 5) != qRgb(0, 0, 0));
    s.view.setLayerVisible("occupancy", true);
    s.view.setLayerOpacity("occupancy", 0.5);
    const QRgb faded = pixelAtCell(s.view, s.map, 3, 5);
    QVERIFY(qRed(faded) > 20 && qRed(faded) < 60);  // black over the dark background, half transparent
    s.view.setLayerOpacity("occupancy", 1.0);
    s.view.setLayerVisible("probability", true);
    const QRgb hot = pixelAtCell(s.view, s.map, 3, 5);
    QVERIFY(qRed(hot) > 100 && qBlue(hot) < 60);  // Turbo's red end for 100 %
  }

  void anotherVersionShowsItsOccupiedCellsOverTheMap() {
    Shown s;
    GridMap truth = s.map;
    for (int x = 0; x < 40; ++x) truth.at(x, 15) = 100;
    s.view.setOverlay(truth, "truth.yaml", QColor(255, 0, 0));
    QVERIFY(s.view.layers().contains("overlay"));
    s.view.setLayerOpacity("overlay", 1.0);
    QCOMPARE(pixelAtCell(s.view, s.map, 3, 15), qRgb(255, 0, 0));
    QCOMPARE(pixelAtCell(s.view, s.map, 3, 12), qRgb(255, 255, 255));
  }

  void zoneAndTrajectoryLayersAppearOnlyWhenPresent() {
    Shown s;
    QVERIFY(!s.view.layers().contains("zones"));
    GridMapView::Zone keepout;
    keepout.polygon = {{0, 3}, {1, 3}, {1, 4}, {0, 4}};
    keepout.name = "crusher";
    s.view.setZones({keepout});
    QVERIFY(s.view.layers().contains("zones"));
    const QRgb z = pixelAtCell(s.view, s.map, 15, 15);  // world (0.55, 3.55)
    QVERIFY(qRed(z) > qGreen(z) + 20);
    adit::core::Trajectory t;
    t.push_back({adit::core::Stamp::fromSeconds(0), adit::core::makePose3(-0.5, 2.5, 0, 0, 0, 0)});
    t.push_back({adit::core::Stamp::fromSeconds(1), adit::core::makePose3(2.5, 4.5, 0, 0, 0, 0)});
    s.view.addTrajectory(t, "odometry", QColor(0, 0, 255));
    s.view.addTrajectory(t, "ground truth", QColor(0, 160, 0));
    // One layer each, named after it, with its colour as the legend.
    QVERIFY(s.view.layers().contains("trajectory:1") && s.view.layers().contains("trajectory:2"));
    auto* list = s.view.findChild<adit::widgets::LayerList*>();
    QCOMPARE(list->layerName("trajectory:2"), QString("ground truth"));
    QVERIFY(!list->topLevelItem(list->layerIds().indexOf("trajectory:1"))->icon(0).isNull());
    // Its switch hides it alone: near the middle of both lines, green before, blue after.
    const QPoint mid = s.view.viewPosOf(QPointF(1.0, 3.5));
    const auto near = [&](const QImage& img, auto test) {
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx)
          if (test(img.pixel(mid + QPoint(dx, dy)))) return true;
      return false;
    };
    const auto green = [](QRgb c) { return qGreen(c) > 120 && qRed(c) < 80 && qBlue(c) < 80; };
    const auto blue = [](QRgb c) { return qBlue(c) > 200 && qRed(c) < 80 && qGreen(c) < 80; };
    QVERIFY(near(s.view.renderImage(), green));
    s.view.setLayerVisible("trajectory:2", false);
    const QImage hidden = s.view.renderImage();
    QVERIFY(!near(hidden, green));
    QVERIFY(near(hidden, blue));
    emit list->removeRequested("trajectory:1");
    QVERIFY(!s.view.layers().contains("trajectory:1"));
    s.view.clear();
    QVERIFY(s.view.layers().isEmpty());
    QVERIFY(!s.view.hasMap());
  }
};

QTEST_MAIN(GridMapViewTest)
#include "grid_map_view_test.moc"
