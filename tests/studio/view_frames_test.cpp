// Frames in the studio's views: a trajectory in a frame the project links to the view's (an
// eval run's alignment) is drawn aligned; without a link it is drawn apart, in the layer list's
// "Other frames" group with a warning, hidden over a map; a map from elsewhere separates the
// project's trajectories; closing the project leaves nothing.
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>
#include <cmath>

#include "app/studio/main_window.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/project/project.hpp"
#include "tests/support/temp_dir.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/layer_list.hpp"

using adit::studio::MainWindow;

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// A 20 m x 10 m rectangle driven in 40 s, in a frame turned by `yaw` and moved by (dx, dy).
void writeLoop(const std::string& path, double yaw, double dx, double dy) {
  std::string tum;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int i = 0; i <= 60; ++i) {
    const double u = i / 60.0 * 60;  // metres along the loop
    const double x = u < 20   ? u
                     : u < 30 ? 20
                     : u < 50 ? 50 - u
                              : 0,
                 y = u < 20   ? 0
                     : u < 30 ? u - 20
                     : u < 50 ? 10
                              : 60 - u;
    tum += std::to_string(100 + i) + " " + std::to_string(c * x - s * y + dx) + " " +
           std::to_string(s * x + c * y + dy) + " 0 0 0 0 1\n";
  }
  adit::test::writeText(path, tum);
}

struct FramesProject {
  adit::test::TempDir dir;
  std::string sim, slam;
  FramesProject(bool withEval) {
    auto p = adit::project::Project::create(dir.file("p.adit"), "frames");
    sim = dir.file("sim");
    adit::core::createFolder(sim);
    adit::test::writeText(sim + "/manifest.json", R"({"format": "adit-simulation-manifest/1"})");
    adit::test::writeText(sim + "/log.bag", "not read");
    // The truth in the world; the SLAM run's estimate starts at its origin: world = turned by
    // 90 deg and moved by (30, 5) from the SLAM map.
    writeLoop(sim + "/truth_front_body.tum", M_PI / 2, 30, 5);
    const auto slamRun = p.beginRun("slam", "", {{"log", sim + "/log.bag"}}, {"log"});
    slam = p.outputFolder(slamRun);
    adit::core::createFolder(slam);
    writeLoop(slam + "/optimised.tum", 0, 0, 0);
    p.finishRun(slamRun.id, {});
    if (withEval) {
      const auto e = p.beginRun("eval", "", {{"ref", sim}, {"est", slam + "/optimised.tum"}}, {"ref", "est"});
      adit::core::createFolder(p.outputFolder(e));
      adit::test::writeText(p.outputFolder(e) + "/eval.json", R"({"alignment": {"mode": "se3", "scale": 1.0,
          "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "translation": [30, 5, 0]}})");
      p.finishRun(e.id, {});
    }
    p.save();
  }
  std::string project() const { return dir.file("p.adit"); }
};

QString lastTrajectory(const adit::widgets::GridMapView* g) {
  QString last;
  for (const QString& id : g->layers())
    if (id.startsWith("trajectory:")) last = id;
  return last;
}

bool near(const QRectF& a, const QRectF& b) {
  return std::abs(a.left() - b.left()) < 1e-3 && std::abs(a.top() - b.top()) < 1e-3 &&
         std::abs(a.width() - b.width()) < 1e-3 && std::abs(a.height() - b.height()) < 1e-3;
}

}  // namespace

class ViewFramesTest : public QObject {
  Q_OBJECT
 private slots:
  void aTrajectoryInALinkedFrameIsDrawnAligned() {
    FramesProject f(true);
    MainWindow w(MainWindow::Options{false, false});
    QVERIFY(w.openProject(q(f.project())));
    QVERIFY(w.openPath(q(f.slam + "/optimised.tum")));
    const QString slam = lastTrajectory(w.gridView());
    QVERIFY(w.openPath(q(f.sim + "/truth_front_body.tum")));
    const QString truth = lastTrajectory(w.gridView());
    QVERIFY(truth != slam);
    // Drawn in the SLAM map's frame: on top of the estimate, not 30 m away and turned.
    QVERIFY2(near(w.gridView()->layerBounds(truth), w.gridView()->layerBounds(slam)),
             qPrintable(QString("truth at %1,%2 %3x%4")
                            .arg(w.gridView()->layerBounds(truth).left())
                            .arg(w.gridView()->layerBounds(truth).top())
                            .arg(w.gridView()->layerBounds(truth).width())
                            .arg(w.gridView()->layerBounds(truth).height())));
    QVERIFY(w.gridView()->layerList()->layerWarning(truth).isEmpty());
    QVERIFY(w.gridView()->isLayerVisible(truth));
    QVERIFY(w.cloudView()->layerList()->layerWarning(q(f.sim + "/truth_front_body.tum")).isEmpty());
  }

  void withoutALinkALayerIsDrawnApartWithAWarning() {
    FramesProject f(false);
    MainWindow w(MainWindow::Options{false, false});
    QVERIFY(w.openProject(q(f.project())));
    QVERIFY(w.openPath(q(f.slam + "/optimised.tum")));
    QVERIFY(w.openPath(q(f.sim + "/truth_front_body.tum")));
    const QString truth = lastTrajectory(w.gridView());
    const QString warning = w.gridView()->layerList()->layerWarning(truth);
    QVERIFY2(warning.contains("simulator's world") && warning.contains("SLAM map of run 0001"), qPrintable(warning));
    // Its own coordinates: 30 m off.
    QVERIFY(w.gridView()->layerBounds(truth).left() > 15);
    QVERIFY(w.gridView()->isLayerVisible(truth));  // no map to mislead against: shown, apart
  }

  void aMapFromElsewhereSeparatesTheProjectsTrajectoriesAndCloseLeavesNothing() {
    FramesProject f(true);
    adit::core::GridMap m(100, 100, 0.1, adit::core::Pose2(0, 0, 0), 0);
    adit::core::createFolder(f.dir.file("elsewhere"));
    adit::io::writeGridMap(f.dir.file("elsewhere/map.yaml"), m);
    MainWindow w(MainWindow::Options{false, false});
    QVERIFY(w.openProject(q(f.project())));
    QVERIFY(w.openPath(q(f.slam + "/optimised.tum")));
    const QString slam = lastTrajectory(w.gridView());
    QVERIFY(w.openPath(q(f.dir.file("elsewhere/map.yaml"))));
    QVERIFY(!w.gridView()->layerList()->layerWarning(slam).isEmpty());
    QVERIFY(!w.gridView()->isLayerVisible(slam));  // hidden over the unrelated map
    // The same in 3D: a cloud from elsewhere is what the view now shows; the SLAM trajectory
    // goes apart.
    adit::core::PointCloud c;
    for (int i = 0; i < 500; ++i) c.points.emplace_back(0.01f * i, 0.0f, 0.0f);
    adit::io::writePointCloud(f.dir.file("elsewhere/cloud.pcd"), c);
    QVERIFY(w.openPath(q(f.dir.file("elsewhere/cloud.pcd"))));
    QVERIFY(w.waitForJobs(60000));
    const QString slam3d = q(f.slam + "/optimised.tum");
    QVERIFY(!w.cloudView()->layerList()->layerWarning(slam3d).isEmpty());
    QVERIFY(!w.cloudView()->isLayerVisible(slam3d));
    QVERIFY(w.cloudView()->layerList()->layerWarning(q(f.dir.file("elsewhere/cloud.pcd"))).isEmpty());
    // Then the SLAM run's own map: unrelated to the cloud from elsewhere, it is now what the
    // view shows; its trajectory is back with it, the other cloud apart.
    adit::io::writePointCloud(f.slam + "/map.pcd", c);
    QVERIFY(w.openPath(q(f.slam + "/map.pcd")));
    QVERIFY(w.waitForJobs(60000));
    QVERIFY(w.cloudView()->layerList()->layerWarning(slam3d).isEmpty());
    QVERIFY(w.cloudView()->isLayerVisible(slam3d));  // shown again, now that it is aligned
    QVERIFY(!w.cloudView()->layerList()->layerWarning(q(f.dir.file("elsewhere/cloud.pcd"))).isEmpty());
    QVERIFY(!w.cloudView()->isLayerVisible(q(f.dir.file("elsewhere/cloud.pcd"))));
    QVERIFY(w.closeProject());
    QVERIFY(w.gridView()->layers().isEmpty());
    QVERIFY(w.cloudView()->layerIds().isEmpty());
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ViewFramesTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "view_frames_test.moc"
