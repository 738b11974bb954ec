// adit-studio end to end (OpenGL, under Xvfb): a project is made, the tiny sample scenario
// is simulated through the window's own actions, its outputs appear in the project tree
// and the views, and the window's screenshot is not blank; failures and cancels report
// the engine's message; `adit-studio FILE... --screenshot` renders any view from the
// command line.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTextBrowser>
#include <QUndoStack>
#include <QtTest>
#include <filesystem>

#include "app/studio/main_window.hpp"
#include "app/studio/project_tree.hpp"
#include "app/studio/results_page.hpp"
#include "app/studio/step_page.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/widgets/gui_test_support.hpp"
#include "widgets/cloud_view.hpp"
#include "widgets/grid_map_view.hpp"
#include "widgets/job_panel.hpp"
#include "widgets/log_panel.hpp"
#include "widgets/parameter_panel.hpp"

using adit::project::RunStatus;
using adit::studio::MainWindow;
namespace fs = std::filesystem;

namespace {

const QString kTiny = QString(ADIT_TEST_DATA_DIR) + "/scenarios/tiny_lhd.yaml";
constexpr int kSimTimeoutMs = 300000;

QString out(const QString& name) { return QString(ADIT_TEST_OUTPUT_DIR) + "/" + name; }

}  // namespace

class StudioE2eTest : public QObject {
  Q_OBJECT
  adit::test::TempDir dir_;
  QString runFolder_;

 private slots:
  void simulatingThenSlamThenGridThroughTheGuiRecordsTheRunsAndShowsTheirOutputs() {
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.newProject(QString::fromStdString(dir_.file("mine")), "e2e"));
    w.action("step:simulate")->trigger();
    QVERIFY(w.stepPage()->step());
    QString error;
    QVERIFY2(w.stepPage()->loadParamsFile(kTiny, &error), qPrintable(error));
    QTest::mouseClick(w.stepPage()->runButton(), Qt::LeftButton);
    QCOMPARE(w.jobPanel()->jobs().size(), 1);
    QVERIFY(w.waitForJobs(kSimTimeoutMs));
    const auto& runs = w.project()->runs();
    QCOMPARE(runs.size(), std::size_t(1));
    QVERIFY2(runs[0].status == RunStatus::Succeeded, runs[0].error.c_str());
    runFolder_ = QString::fromStdString(w.project()->outputFolder(runs[0]));
    QVERIFY(fs::exists(runFolder_.toStdString() + "/log.bag"));
    // The tree shows the run and the log it wrote; the views show its outputs.
    QCOMPARE(w.projectTree()->section("runs")->child(0)->text(0), QString("0001 simulate — succeeded"));
    QCOMPARE(w.projectTree()->section("logs")->childCount(), 1);
    QVERIFY(w.cloudView()->visiblePoints() > 1000);
    QVERIFY(w.cloudView()->layerIds().contains("markers"));
    QVERIFY(w.gridView()->hasMap());
    QCOMPARE(w.currentView(), MainWindow::View::Cloud);
    QVERIFY(w.saveImage(out("e2e_3d_view.png")));
    QVERIFY(adit::test::contentShare(QImage(out("e2e_3d_view.png"))) > 0.2);
    w.showView(MainWindow::View::Grid);
    QVERIFY(w.saveImage(out("e2e_grid_view.png")));
    QVERIFY(adit::test::contentShare(QImage(out("e2e_grid_view.png"))) > 0.2);
    w.showView(MainWindow::View::Cloud);
    const QImage window = w.grab().toImage();
    window.save(out("e2e_window.png"));
    QVERIFY(adit::test::contentShare(window) > 0.05);
    QCOMPARE(w.errorCount(), 0);
    // SLAM on the log the simulation wrote, through the same Run mechanism.
    w.action("step:slam")->trigger();
    QVERIFY(w.stepPage()->step());
    QCOMPARE(w.stepPage()->inputs().size(), 1);
    QVERIFY2(w.stepPage()->inputs().at(0).endsWith("log.bag"), qPrintable(w.stepPage()->inputs().join(",")));
    QTest::mouseClick(w.stepPage()->runButton(), Qt::LeftButton);
    QVERIFY(w.waitForJobs(kSimTimeoutMs));
    QCOMPARE(w.project()->runs().size(), std::size_t(2));
    QVERIFY2(w.project()->runs()[1].status == RunStatus::Succeeded, w.project()->runs()[1].error.c_str());
    QVERIFY(fs::exists(w.project()->outputFolder(w.project()->runs()[1]) + "/optimised.tum"));
    QCOMPARE(w.projectTree()->section("runs")->child(0)->text(0), QString("0002 slam — succeeded"));  // newest first
    QCOMPARE(w.errorCount(), 0);
    // A grid map from the log and a trajectory of the project, shown in the grid view.
    w.action("step:grid")->trigger();
    QVERIFY(w.stepPage()->step());
    QCOMPARE(w.stepPage()->inputs().size(), 3);  // log, trajectory, align-to (optional, empty)
    // The SLAM run's loop-closed trajectory is offered first...
    QVERIFY2(w.stepPage()->inputs().at(1).endsWith("0002-slam/optimised.tum"),
             qPrintable(w.stepPage()->inputs().join(",")));
    QVERIFY(w.stepPage()->inputs().at(2).isEmpty());
    // ... but this 9 s log starts before the odometry does: map with the simulator's truth.
    QVERIFY(w.stepPage()->setInput("trajectory", runFolder_ + "/truth_front_body.tum"));
    QTest::mouseClick(w.stepPage()->runButton(), Qt::LeftButton);
    QVERIFY(w.waitForJobs(kSimTimeoutMs));
    QCOMPARE(w.project()->runs().size(), std::size_t(3));
    QVERIFY2(w.project()->runs()[2].status == RunStatus::Succeeded, w.project()->runs()[2].error.c_str());
    QVERIFY(fs::exists(w.project()->outputFolder(w.project()->runs()[2]) + "/map.yaml"));
    QVERIFY(w.gridView()->hasMap());
    QCOMPARE(w.errorCount(), 0);
    // Closing the project leaves nothing of it on screen; the project on disk has the runs.
    QVERIFY(w.closeProject());
    QVERIFY(w.cloudView()->isEmpty());
    QVERIFY(!w.gridView()->hasMap());
    QVERIFY(!w.stepPage()->step());
    QVERIFY(w.openProject(QString::fromStdString(dir_.file("mine"))));
    QVERIFY(w.project()->runs().at(0).status == RunStatus::Succeeded);
    QVERIFY(w.project()->runs().at(1).status == RunStatus::Succeeded);
  }

  void aFailingRunShowsTheEnginesMessageAndIsRecorded() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.newProject(QString::fromStdString(dir_.file("fails")), "fails"));
    w.showStep("simulate");
    QString yaml = QString::fromStdString(adit::core::readFile(kTiny.toStdString()));
    yaml.replace("[[38, 5.5]]", "[[30, 200]]");  // through the rock
    QString error;
    QVERIFY2(w.stepPage()->loadParamsYaml(yaml, "through_rock.yaml", &error), qPrintable(error));
    w.action("runStep")->trigger();
    QVERIFY(w.waitForJobs(kSimTimeoutMs));
    QVERIFY(w.project()->runs().at(0).status == RunStatus::Failed);
    QVERIFY(w.project()->runs().at(0).error.find("the route leaves free space") != std::string::npos);
    QCOMPARE(w.errorCount(), 1);
    QVERIFY(w.logPanel()->messages().last().contains("the route leaves free space"));
    QVERIFY(!fs::exists(w.project()->outputFolder(w.project()->runs().at(0))));
  }

  void cancellingARunStopsItCleanly() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.newProject(QString::fromStdString(dir_.file("cancels")), "cancels"));
    w.showStep("simulate");
    QString error;
    QVERIFY(w.stepPage()->loadParamsFile(kTiny, &error));
    w.action("runStep")->trigger();
    QTRY_VERIFY(w.action("cancelJobs")->isEnabled());
    w.action("cancelJobs")->trigger();
    QVERIFY(w.waitForJobs(kSimTimeoutMs));
    const auto& run = w.project()->runs().at(0);
    QVERIFY(run.status == RunStatus::Cancelled);
    QVERIFY(!fs::exists(w.project()->outputFolder(run)));
    QCOMPARE(w.errorCount(), 0);
    QVERIFY(w.project()->logs().empty());
  }

  void aBadFileGivesTheEnginesMessageNotACrash() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    const std::string bad = dir_.file("garbage.bag");
    adit::test::writeText(bad, "this is not a bag");
    QVERIFY(w.openPath(QString::fromStdString(bad)));  // a log opens in a job
    QVERIFY(w.waitForJobs(60000));
    QCOMPARE(w.errorCount(), 1);
    QVERIFY2(w.logPanel()->messages().last().contains("garbage.bag"), qPrintable(w.logPanel()->messages().last()));
    adit::test::writeText(dir_.file("broken.yaml"), "image: [unclosed\n");
    QVERIFY(!w.openPath(QString::fromStdString(dir_.file("broken.yaml"))));
    QVERIFY(w.logPanel()->messages().last().contains("broken.yaml"));
    QVERIFY(!w.openPath(QString::fromStdString(dir_.file("nowhere.pcd"))));
    QCOMPARE(w.errorCount(), 3);
  }

  void parameterEditsCanBeUndoneAndRedone() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    w.showStep("simulate");
    QString error;
    QVERIFY(w.stepPage()->loadParamsFile(kTiny, &error));
    auto* seed = qobject_cast<QSpinBox*>(w.stepPage()->panel()->editor("seed"));
    QVERIFY(seed);
    QCOMPARE(seed->value(), 5);
    seed->setValue(11);
    QCOMPARE(w.stepPage()->panel()->value("seed").toInt(), 11);
    w.action("undo")->trigger();
    QCOMPARE(w.stepPage()->panel()->value("seed").toInt(), 5);
    QCOMPARE(seed->value(), 5);
    w.action("redo")->trigger();
    QCOMPARE(w.stepPage()->panel()->value("seed").toInt(), 11);
    QVERIFY(w.stepPage()->params()->toYaml().find("seed: 11") != std::string::npos);
  }

  void stepFormsKeepTheWindowSizeAndTheRunButtonOnScreen() {
    // The first test's project: its runs' files (long paths) are what the forms offer.
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openProject(QString::fromStdString(dir_.file("mine"))));
    for (const auto& step : adit::project::steps()) {
      w.action(QString("step:%1").arg(QString::fromStdString(step.name)))->trigger();
      QCoreApplication::processEvents();
      QVERIFY2(w.width() <= 1280,
               qPrintable(QString("%1: %2 px").arg(QString::fromStdString(step.name)).arg(w.width())));
      const QRect run(w.stepPage()->runButton()->mapTo(&w, QPoint(0, 0)), w.stepPage()->runButton()->size());
      QVERIFY2(w.rect().contains(run), step.name.c_str());
    }
    // Of two loop-closed trajectories, the grid form offers the newest run's first.
    const QString runs = QString::fromStdString(w.project()->folder()) + "/runs";
    QDir().mkpath(runs + "/0007-slam");
    QFile::copy(runs + "/0002-slam/optimised.tum", runs + "/0007-slam/optimised.tum");
    w.stepPage()->setCandidates({runs + "/0002-slam/optimised.tum", runs + "/0007-slam/optimised.tum"});
    w.stepPage()->setStep(adit::project::findStep("grid"));
    QVERIFY2(w.stepPage()->inputs().at(1).endsWith("0007-slam/optimised.tum"),
             qPrintable(w.stepPage()->inputs().join(",")));
    // With two logs, the trajectory made from the chosen log comes first, and follows the log
    // until the user picks one himself.
    const QString logA = runFolder_ + "/log.bag", logB = runs + "/0007-slam/other.bag";
    QFile::copy(logA, logB);
    w.stepPage()->setCandidates({logA, logB, runs + "/0002-slam/optimised.tum", runs + "/0007-slam/optimised.tum"},
                                {{runs + "/0002-slam/optimised.tum", logA}, {runs + "/0007-slam/optimised.tum", logB}});
    w.stepPage()->setStep(adit::project::findStep("grid"));
    QVERIFY(w.stepPage()->setInput("log", logA));
    QVERIFY2(w.stepPage()->inputs().at(1).endsWith("0002-slam/optimised.tum"),
             qPrintable(w.stepPage()->inputs().join(",")));
    QVERIFY(w.stepPage()->setInput("log", logB));
    QVERIFY2(w.stepPage()->inputs().at(1).endsWith("0007-slam/optimised.tum"),
             qPrintable(w.stepPage()->inputs().join(",")));
    // A step's output folder opens with its results (adit slam --out DIR, here the SLAM run's).
    QVERIFY(w.openPath(runs + "/0002-slam"));
    QVERIFY(w.resultsPage()->browser()->toPlainText().contains("loop closures accepted / candidates"));
    // The grid's pose tool fills the localization form's start pose.
    w.action("step:localize")->trigger();
    emit w.gridView()->poseSet(12.5, -3.25, 90.0);
    const auto* localize = adit::project::findStep("localize");
    const int index = static_cast<int>(std::find_if(localize->inputs.begin(), localize->inputs.end(),
                                                    [](const auto& in) { return in.name == "initial-pose"; }) -
                                       localize->inputs.begin());
    QCOMPARE(w.stepPage()->inputs().at(index), QString("12.50,-3.25,90.0"));
    // The views keep most of the screen.
    QVERIFY2(w.cloudView()->width() >= 600, qPrintable(QString::number(w.cloudView()->width())));
  }

  void everyMenuEntryHasAnObjectNameAndTheStandardShortcutsAreThere() {
    MainWindow w(MainWindow::Options{false, false});
    QCOMPARE(w.action("open")->shortcut(), QKeySequence(QKeySequence::Open));
    QCOMPARE(w.action("saveProject")->shortcut(), QKeySequence(QKeySequence::Save));
    QCOMPARE(w.action("undo")->shortcut(), QKeySequence(QKeySequence::Undo));
    QVERIFY(w.action("redo")->shortcuts().contains(QKeySequence("Ctrl+Y")));
    QCOMPARE(w.action("fullScreen")->shortcut(), QKeySequence(Qt::Key_F11));
    QVERIFY(w.action("step:simulate"));
  }

  void theScreenshotOptionRendersAnyViewWithoutClicking() {
    QVERIFY2(!runFolder_.isEmpty(), "needs the first test's run");
    for (const auto& [files, view, name] : std::vector<std::tuple<QStringList, QString, QString>>{
             {{runFolder_}, "3d", "cli_run_3d.png"},
             {{runFolder_ + "/truth_map.yaml", runFolder_ + "/truth_front_body.tum"}, "grid", "cli_map_grid.png"},
             {{runFolder_ + "/log.bag"}, "3d", "cli_log_3d.png"}}) {
      QProcess p;
      QStringList args = files;
      args << "--screenshot" << out(name) << "--view" << view;
      p.start(ADIT_STUDIO, args);
      QVERIFY(p.waitForFinished(120000));
      QVERIFY2(p.exitCode() == 0, qPrintable(QString::fromUtf8(p.readAllStandardError())));
      const QImage img(out(name));
      QCOMPARE(img.size(), QSize(1280, 800));
      QVERIFY2(adit::test::contentShare(img) > 0.05, qPrintable(name));
    }
    // The results page of the project's newest run with results (the grid run), the results
    // and plots of a run named; a run the project lacks is said so.
    for (const auto& [run, page, name] :
         std::vector<std::tuple<QString, QString, QString>>{{"", "results", "cli_results.png"},
                                                            {"0002", "results", "cli_results_slam.png"},
                                                            {"0002", "plots", "cli_plots_slam.png"}}) {
      QProcess p;
      QStringList args{QString::fromStdString(dir_.file("mine.adit")), "--screenshot", out(name), "--page", page};
      if (!run.isEmpty()) args << "--run" << run;
      p.start(ADIT_STUDIO, args);
      QVERIFY(p.waitForFinished(120000));
      QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
               qPrintable(name + ": " + QString::fromUtf8(p.readAllStandardError())));
      QVERIFY2(adit::test::contentShare(QImage(out(name))) > 0.05, qPrintable(name));
    }
    QProcess noRun;
    noRun.start(ADIT_STUDIO, {QString::fromStdString(dir_.file("mine.adit")), "--screenshot", out("cli_no_run.png"),
                              "--page", "results", "--run", "0099"});
    QVERIFY(noRun.waitForFinished(60000));
    QCOMPARE(noRun.exitCode(), 1);
    QVERIFY(QString::fromUtf8(noRun.readAllStandardError()).contains("the project has no run 0099"));
    QProcess bad;
    bad.start(ADIT_STUDIO, {QString::fromStdString(dir_.file("nothing.bag")), "--screenshot", out("cli_bad.png")});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError()).contains("nothing.bag: no such file"));
    QProcess usage;
    usage.start(ADIT_STUDIO, {"--view", "side", "--screenshot", out("x.png")});
    QVERIFY(usage.waitForFinished(60000));
    QCOMPARE(usage.exitCode(), 2);
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("AditTests");
  StudioE2eTest t;
  return QTest::qExec(&t, argc, argv);
}
#include "studio_e2e_test.moc"
