// CloudView (OpenGL, under Xvfb): a known cloud renders like its baseline; the overview is
// drawn while the camera moves; picking and measuring report points of the cloud.
#include "widgets/cloud_view.hpp"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkInteractorStyle.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <QComboBox>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QSurfaceFormat>
#include <QtTest>
#include <cmath>

#include "tests/widgets/gui_test_support.hpp"
#include "widgets/cloud_refiner.hpp"

using adit::widgets::CloudView;

namespace {

// A 20 m x 10 m ramp (z = x / 5) sampled every 0.1 m, intensity rising with y, plus a
// 2 m high post at (15, 5).
adit::core::PointCloud knownCloud() {
  adit::core::PointCloud c;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 100; ++j) {
      c.points.emplace_back(0.1f * i, 0.1f * j, 0.02f * i);
      c.intensity.push_back(static_cast<float>(j));
    }
  for (int k = 0; k < 200; ++k) {
    c.points.emplace_back(15.0f, 5.0f, 3.0f + 0.01f * k);
    c.intensity.push_back(100);
  }
  return c;
}

adit::core::Trajectory line() {
  adit::core::Trajectory t;
  for (int k = 0; k <= 20; ++k)
    t.push_back({adit::core::Stamp::fromSeconds(k), adit::core::makePose3(k, 5, 0.2 * k + 1, 0, 0, 0)});
  return t;
}

struct Shown {
  CloudView view;
  Shown(std::size_t lodThreshold = 3'000'000, std::size_t partPoints = 250'000) {
    view.resize(640, 420);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) qWarning("window not exposed");
    adit::core::Progress p;
    view.setCloud("ramp", adit::widgets::makeCloudData(knownCloud(), "ramp.pcd", p, {lodThreshold, 5'000, partPoints}));
    view.addTrajectory("gt", "ground truth", line(), CloudView::TrajectoryKind::GroundTruth);
    view.setMarkers({{QVector3D(0, 0, 0), "M0"}});
    view.setCamera(CloudView::Camera::Free);
  }
};

}  // namespace

class CloudViewTest : public QObject {
  Q_OBJECT
 private slots:
  void aKnownCloudRendersLikeTheBaseline() {
    Shown s;
    const QImage img = s.view.grabImage();
    QVERIFY(adit::test::contentShare(img) > 0.1);
    QString report;
    const double error = adit::test::compareWithBaseline(img, "cloud_view_known_cloud", &report);
    QVERIFY2(error >= 0, qPrintable(report));
    QVERIFY2(error < 10, qPrintable(report));
  }

  void theTopPresetLooksStraightDownOrthographically() {
    Shown s;
    s.view.setCamera(CloudView::Camera::Top);
    vtkCamera* cam = s.view.renderer()->GetActiveCamera();
    double dir[3];
    cam->GetDirectionOfProjection(dir);
    QVERIFY(std::abs(dir[2] + 1) < 1e-9);
    QVERIFY(cam->GetParallelProjection());
    s.view.setCamera(CloudView::Camera::Side);
    cam->GetDirectionOfProjection(dir);
    QVERIFY(std::abs(dir[1] - 1) < 1e-9);
    s.view.setCamera(CloudView::Camera::Free);
    QVERIFY(!cam->GetParallelProjection());
  }

  void theOverviewIsDrawnWhileTheCameraMovesAndTheFullCloudPartByPartWhenStill() {
    Shown s(10'000, 4'000);  // the 20k-point ramp gets an overview and six parts
    s.view.setStillDelay(50);
    QVERIFY(s.view.showingOverview());  // a large cloud appears as its overview first
    QTRY_VERIFY(!s.view.showingOverview());
    QCOMPARE(s.view.refinedShare(), 1.0);
    QVERIFY(s.view.refiner().steps() >= 3);  // the overview frame, parts, the labels on top
    const QImage refined = s.view.vtkWidget()->grabFramebuffer();
    QCOMPARE(s.view.refinedShare(), 1.0);  // looking did not redraw it
    QSignalSpy lod(&s.view, &CloudView::lodChanged);
    auto* style = s.view.vtkWidget()->interactor()->GetInteractorStyle();
    style->InvokeEvent(vtkCommand::StartInteractionEvent);
    QVERIFY(s.view.showingOverview());
    s.view.render();  // a frame while moving: the overview
    QVERIFY(s.view.refinedShare() < 1.0);
    const QImage moving = s.view.vtkWidget()->grabFramebuffer();
    style->InvokeEvent(vtkCommand::EndInteractionEvent);
    QVERIFY(s.view.showingOverview());  // still for a moment first
    QTRY_VERIFY(!s.view.showingOverview());
    QCOMPARE(lod.count(), 2);
    // Drawn part by part over the overview, the image is the full cloud's drawn at once.
    s.view.setLod(CloudView::Lod::AlwaysFull);
    const QImage full = s.view.grabImage();
    const double error = adit::test::imageDifference(refined, full);
    const double overviewError = adit::test::imageDifference(moving, full);
    QVERIFY2(error < 10 && overviewError > 4 * error,
             qPrintable(QString("thresholded error %1 (the overview's %2)").arg(error).arg(overviewError)));
    qInfo("part by part against at once: %.2f; the overview: %.2f", error, overviewError);
    QVERIFY(adit::test::contentShare(full) > 0.1);
    style->InvokeEvent(vtkCommand::StartInteractionEvent);
    QVERIFY(!s.view.showingOverview());
  }

  void aClickInThePickToolReportsTheCloudPointUnderTheCursor() {
    Shown s;
    s.view.setCamera(CloudView::Camera::Top);
    // The top of the post, projected to the screen.
    vtkRenderer* r = s.view.renderer();
    r->SetWorldPoint(15.0, 5.0, 4.99, 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    const double dpr = s.view.vtkWidget()->devicePixelRatioF();
    const int h = s.view.renderWindow()->GetSize()[1];
    QVector3D p;
    QVERIFY(s.view.pickAt(QPoint(static_cast<int>(d[0] / dpr), static_cast<int>((h - 1 - d[1]) / dpr)), p));
    QVERIFY2(std::abs(p.x() - 15.0f) < 0.15f && std::abs(p.y() - 5.0f) < 0.15f,
             qPrintable(QString("%1 %2 %3").arg(p.x()).arg(p.y()).arg(p.z())));
    QVERIFY(!s.view.pickAt(QPoint(2, 2), p));  // the sky
  }

  void aPickOnAMovedLayerReportsThePointWhereItIsDrawn() {
    Shown s;
    // The ramp moved 100 m along x (as a layer in another, linked frame is): the post's top
    // is drawn, and reported, at (115, 5).
    adit::core::Pose3 moved = adit::core::Pose3::Identity();
    moved.translation() = Eigen::Vector3d(100, 0, 0);
    s.view.setLayerTransform("ramp", moved);
    s.view.setLayerVisible("gt", false);  // the camera frames the moved cloud alone
    s.view.setLayerVisible("markers", false);
    s.view.setCamera(CloudView::Camera::Top);
    vtkRenderer* r = s.view.renderer();
    r->SetWorldPoint(115.0, 5.0, 4.99, 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    const double dpr = s.view.vtkWidget()->devicePixelRatioF();
    const int h = s.view.renderWindow()->GetSize()[1];
    QVector3D p;
    QVERIFY(s.view.pickAt(QPoint(static_cast<int>(d[0] / dpr), static_cast<int>((h - 1 - d[1]) / dpr)), p));
    QVERIFY2(std::abs(p.x() - 115.0f) < 0.15f && std::abs(p.y() - 5.0f) < 0.15f,
             qPrintable(QString("%1 %2 %3").arg(p.x()).arg(p.y()).arg(p.z())));
  }

  void aMouseClickWithThePickAndMeasureToolsMarksAndReportsThePoints() {
    Shown s;
    s.view.setCamera(CloudView::Camera::Top);
    const auto screenOf = [&](double x, double y, double z) {
      vtkRenderer* r = s.view.renderer();
      r->SetWorldPoint(x, y, z, 1.0);
      r->WorldToDisplay();
      double d[3];
      r->GetDisplayPoint(d);
      const double dpr = s.view.vtkWidget()->devicePixelRatioF();
      const int h = s.view.renderWindow()->GetSize()[1];
      return QPoint(static_cast<int>(d[0] / dpr), static_cast<int>((h - 1 - d[1]) / dpr));
    };
    QSignalSpy picked(&s.view, &CloudView::pointPicked);
    QSignalSpy measured(&s.view, &CloudView::distanceMeasured);
    s.view.setTool(CloudView::Tool::Pick);
    QTest::mouseClick(s.view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, screenOf(15.0, 5.0, 4.99));
    QCOMPARE(picked.count(), 1);
    const QVector3D p = picked[0][0].value<QVector3D>();
    QVERIFY(std::abs(p.x() - 15.0f) < 0.15f && std::abs(p.y() - 5.0f) < 0.15f);
    QCOMPARE(s.view.lastPick().layer, QString("ramp.pcd"));
    // On the ramp at (5, 2): intensity j = 20 there.
    QTest::mouseClick(s.view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, screenOf(5.0, 2.0, 1.0));
    QCOMPARE(picked.count(), 2);
    QCOMPARE(s.view.lastPick().intensity, 20.0);
    // Measure: two clicks on the ramp (z = x / 5), the distance of the two points.
    s.view.setTool(CloudView::Tool::Measure);
    QTest::mouseClick(s.view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, screenOf(2.0, 2.0, 0.4));
    QTest::mouseClick(s.view.vtkWidget(), Qt::LeftButton, Qt::NoModifier, screenOf(8.0, 2.0, 1.6));
    QCOMPARE(measured.count(), 1);
    const double d = measured[0][0].toDouble();
    QVERIFY2(std::abs(d - std::hypot(6.0, 1.2)) < 0.3, qPrintable(QString::number(d)));
  }

  void measuringTwoPointsGivesTheirDistance() {
    Shown s;
    QCOMPARE(s.view.measure(QVector3D(0, 0, 0), QVector3D(3, 4, 12)), 13.0);
  }

  void layersCanBeHiddenAndTheColourModeChanged() {
    Shown s;
    QCOMPARE(s.view.layerIds(), (QStringList{"ramp", "gt", "markers"}));
    QCOMPARE(s.view.visiblePoints(), std::size_t(201 * 101 + 200));
    s.view.setLayerVisible("ramp", false);
    QCOMPARE(s.view.visiblePoints(), std::size_t(0));
    s.view.setLayerVisible("ramp", true);
    s.view.setColorMode(CloudView::ColorMode::Intensity);
    QCOMPARE(s.view.colorMode(), CloudView::ColorMode::Intensity);
    const QImage img = s.view.grabImage();
    QVERIFY(adit::test::contentShare(img) > 0.1);
    auto* box = s.view.findChild<QComboBox*>("colorMode");
    QCOMPARE(box->currentText(), QString("Intensity"));
    // A cloud without intensity: the box says what is drawn (height) and offers no intensity.
    adit::core::PointCloud plain = knownCloud();
    plain.intensity.clear();
    adit::core::Progress p;
    s.view.setCloud("ramp", adit::widgets::makeCloudData(plain, "plain.pcd", p, {3'000'000, 5'000}));
    QVERIFY(!s.view.hasIntensity());
    QCOMPARE(box->currentText(), QString("Height"));
    QVERIFY(!qobject_cast<QStandardItemModel*>(box->model())->item(1)->isEnabled());
    s.view.clear();
    QVERIFY(s.view.isEmpty());
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  CloudViewTest t;
  return QTest::qExec(&t, argc, argv);
}
#include "cloud_view_test.moc"
