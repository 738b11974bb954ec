// The Replay tab on the kidnapped localization (rp_kidnap on its true map: one
// delocalization): scrubbing shows the state recorded at that time, playing advances at the
// chosen speed, the events sit on the timeline at their times, and the replay map's pose tool
// starts a new localize run on the same map.
#include "app/studio/replay_page.hpp"

#include <QVTKOpenGLNativeWidget.h>
#include <QGraphicsView>
#include <QLabel>
#include <QtTest>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/studio/main_window.hpp"
#include "app/studio/step_page.hpp"
#include "engine/amcl/replay_record.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/report/localization_replay.hpp"
#include "engine/report/run_series.hpp"
#include "tests/studio/project_runs.hpp"
#include "tests/support/temp_dir.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/timeline_bar.hpp"

using adit::project::Project;
using adit::studio::ReplayPage;

class ReplayPageTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  std::unique_ptr<Project> project_;
  adit::project::RunRecord run_;
  std::string folder_;

 private slots:
  void initTestCase() {
    dir_ = std::make_unique<adit::test::TempDir>();
    project_ = std::make_unique<Project>(Project::create(dir_->file("p"), "kidnap"));
    run_ = adit::test::runKidnappedLocalization(*project_);
    QCOMPARE(QString(adit::project::toString(run_.status)), QString("succeeded"));
    folder_ = project_->outputFolder(run_);
  }

  void scrubbingShowsTheStateRecordedAtThatTime() {
    ReplayPage page;
    page.resize(1000, 700);
    QVERIFY(page.showRun(run_, *project_));
    const auto c = adit::report::readCsvColumns(folder_ + "/covariance.csv", {"time", "x", "y"});
    const auto frames = adit::amcl::readReplay(folder_ + "/replay.bin");
    QVERIFY(frames.size() > 10);
    QVERIFY(std::abs(page.duration() - (c[0].back() - c[0].front())) < 1e-3);
    for (const double f : {0.1, 0.37, 0.5, 0.83, 1.0}) {
      const double t = f * page.duration();
      page.setTime(t);
      // The row at or before t, as the file has it.
      std::size_t i = 0;
      while (i + 1 < c[0].size() && c[0][i + 1] - c[0][0] <= t + 1e-9) ++i;
      const QPointF at = page.estimateShownAt();
      QVERIFY2(
          std::abs(at.x() - c[1][i]) < 1e-3 && std::abs(at.y() - c[2][i]) < 1e-3,
          qPrintable(
              QString("t %1: shown (%2, %3), file (%4, %5)").arg(t).arg(at.x()).arg(at.y()).arg(c[1][i]).arg(c[2][i])));
      // The frame at or before t: its particles and its scan.
      std::size_t k = 0;
      while (k + 1 < frames.size() && (frames[k + 1].stamp.seconds() - c[0][0]) <= t + 1e-6) ++k;
      QCOMPARE(page.particlesShown(), frames[k].particles.size());
      QCOMPARE(page.scanPointsShown(), frames[k].scan.size());
      QVERIFY(page.truthShown());
      QVERIFY2(page.statusText().contains(QString::number(c[1][i], 'f', 2)), qPrintable(page.statusText()));
    }
  }

  void playingAdvancesTheTimeAtTheChosenSpeed() {
    ReplayPage page;
    QVERIFY(page.showRun(run_, *project_));
    page.setSpeed(10);
    page.play();
    QVERIFY(page.playing());
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(600);
    page.pause();
    const double expected = clock.elapsed() * 1e-3 * 10;
    QVERIFY2(page.time() > 0.6 * expected && page.time() < 1.2 * expected,
             qPrintable(QString("%1 s after %2 s at 10x").arg(page.time()).arg(clock.elapsed() * 1e-3)));
    const double stopped = page.time();
    QTest::qWait(200);
    QCOMPARE(page.time(), stopped);
    // Played to the end, it stops there.
    page.setTime(page.duration() - 0.2);
    page.play();
    QTRY_VERIFY_WITH_TIMEOUT(!page.playing(), 3000);
    QCOMPARE(page.time(), page.duration());
  }

  void theEventsAreMarkedOnTheTimelineAtTheirTimes() {
    ReplayPage page;
    page.resize(1000, 700);
    page.show();
    QVERIFY(page.showRun(run_, *project_));
    const auto events = nlohmann::json::parse(adit::core::readFile(folder_ + "/events.json"))["events"];
    const double firstScan = adit::report::readCsvColumns(folder_ + "/covariance.csv", {"time"})[0].front();
    const auto& marks = page.timeline()->marks();
    QCOMPARE(marks.size(), events.size());
    double delocalized = -1;
    for (std::size_t i = 0; i < marks.size(); ++i) {
      // The timeline's times are since the first scan.
      const double t = std::stod(events[i]["time"].get<std::string>()) - firstScan;
      QVERIFY2(std::abs(marks[i].t - t) < 1e-3, qPrintable(QString("%1 vs %2").arg(marks[i].t).arg(t)));
      if (events[i]["kind"] == "delocalized") delocalized = marks[i].t;
    }
    QVERIFY(delocalized > 0);
    // A click on the mark lands on the event's time; the status then names it, and not before.
    page.setTime(delocalized - 0.5);
    QVERIFY(!page.statusText().contains("delocalized"));
    widgets_click(page.timeline(), page.timeline()->xOf(delocalized) + 2);
    QVERIFY(std::abs(page.time() - delocalized) < 1e-9);
    QVERIFY2(page.statusText().contains("<b>delocalized</b>"), qPrintable(page.statusText()));
  }

  void aRunOfAnotherStepSaysItHasNoReplay() {
    ReplayPage page;
    adit::project::RunRecord other = run_;
    other.step = "grid";
    QVERIFY(!page.showRun(other, *project_));
    QVERIFY(!page.hasRun());
    QVERIFY(page.statusText().isEmpty());
    QVERIFY(page.findChild<QLabel*>("replayStatus")->text().contains("only localize runs"));
  }

  void thePoseToolOnTheReplayMapFillsANewLocalizeFormOnTheSameMap() {
    project_.reset();  // the window opens it (and locks it)
    adit::studio::MainWindow w(adit::studio::MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(QString::fromStdString(dir_->file("p"))));
    QVERIFY(w.showRunResults(QString::fromStdString(run_.id)));
    QVERIFY(w.replayPage()->hasRun());
    adit::widgets::GridMapView* map = w.replayPage()->mapView();
    w.showView(adit::studio::MainWindow::View::Replay);
    map->setTool(adit::widgets::GridMapView::Tool::Pose);
    // Press at a free cell and drag towards +y: a heading of 90 degrees.
    const auto& start = w.replayPage()->replay()->rows().front().pose;  // a free cell
    const QPointF from(start.x, start.y);
    const QPoint a = map->viewPosOf(from), b = map->viewPosOf(from + QPointF(0, 2));
    QTest::mousePress(map->view()->viewport(), Qt::LeftButton, {}, a);
    QTest::mouseMove(map->view()->viewport(), b);
    QTest::mouseRelease(map->view()->viewport(), Qt::LeftButton, {}, b);
    QVERIFY(w.stepPage()->step());
    QCOMPARE(QString::fromStdString(w.stepPage()->step()->name), QString("localize"));
    const auto inputs = w.stepPage()->stepInputs();
    const std::string pose = inputs.get("initial-pose");
    QVERIFY2(QString::fromStdString(pose).endsWith(",90.0"), pose.c_str());
    QCOMPARE(QString::fromStdString(inputs.get("map")), QString::fromStdString(w.replayPage()->replay()->mapPath()));
  }

 private:
  static void widgets_click(QWidget* w, int x) { QTest::mouseClick(w, Qt::LeftButton, {}, QPoint(x, w->height() / 2)); }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  ReplayPageTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "replay_page_test.moc"
