// adit-studio and the CLI run the same steps (OpenGL, under Xvfb): every registered step is
// run from the studio's Run menu (the step page's inputs filled as a user would) into one
// project, and through `adit run STEP --input ... --project` into another, on the sample
// logs; each pair of run folders holds the same files with the same content (JSON equal
// except the run's own times: tests/support/compare_outputs.py).
#include <QVTKOpenGLNativeWidget.h>
#include <QFile>
#include <QProcess>
#include <QSurfaceFormat>
#include <QtTest>
#include <map>

#include "app/studio/main_window.hpp"
#include "app/studio/step_page.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

using adit::project::RunStatus;
using adit::studio::MainWindow;

namespace {

constexpr int kStepTimeoutMs = 600000;

struct Case {
  QString step;
  std::map<QString, QString> inputs;  ///< name -> path or value; the others stay empty
  QString params;                     ///< a parameter file (simulate's scenario), or ""
};

QString q(const std::string& s) { return QString::fromStdString(s); }

// The main job's merge guess: the simulator frame turned 3 degrees about (49.5, 60), shifted.
QString mergeGuess() {
  const double sx = 49.5, sy = 60, t = 3 * M_PI / 180, c = std::cos(t), s = std::sin(t);
  return QString("%1,%2,3").arg(sx - (c * sx - s * sy) + 0.6, 0, 'f', 6).arg(sy - (s * sx + c * sy) - 0.4, 0, 'f', 6);
}

}  // namespace

class StudioStepsTest : public QObject {
  Q_OBJECT
  adit::test::TempDir dir_;

  // Runs one case in the studio; returns the run folder ("" on failure, with the reason).
  QString runInStudio(MainWindow& w, const Case& c) {
    w.showStep(c.step);
    const adit::project::Step* step = w.stepPage()->step();
    if (!step) return {};
    if (!c.params.isEmpty()) {
      QString error;
      if (!w.stepPage()->loadParamsFile(c.params, &error)) qWarning() << error;
    }
    for (const auto& in : step->inputs) {
      const auto it = c.inputs.find(q(in.name));
      w.stepPage()->setInput(q(in.name), it == c.inputs.end() ? QString() : it->second);
    }
    if (!w.runShownStep() || !w.waitForJobs(kStepTimeoutMs)) return {};
    const auto& run = w.project()->runs().back();
    if (run.status != RunStatus::Succeeded) qWarning() << c.step << q(run.error);
    return run.status == RunStatus::Succeeded ? q(w.project()->outputFolder(run)) : QString();
  }

  // The same through the CLI into `project`; returns its run folder.
  QString runInCli(const QString& project, const Case& c, int runNumber) {
    QStringList args{"run", c.step, "--project", project};
    if (!c.params.isEmpty()) args << "--params" << c.params;
    for (const auto& [name, value] : c.inputs) args << "--input" << name + "=" + value;
    QProcess p;
    p.start(ADIT_CLI, args);
    if (!p.waitForFinished(kStepTimeoutMs) || p.exitCode() != 0) {
      qWarning() << args << p.readAllStandardError();
      return {};
    }
    return QString("%1/runs/%2-%3").arg(project).arg(runNumber, 4, 10, QChar('0')).arg(c.step);
  }

  static bool sameOutputs(const QString& a, const QString& b, QString* diff) {
    QProcess p;
    // scans.csv holds each scan's processing time, localize.md the replay's: the run's own
    // times, as the ignored JSON keys are.
    p.start("python3", {QString(ADIT_SOURCE_DIR) + "/tests/support/compare_outputs.py", a, b, "--ignore-file",
                        "scans.csv", "--ignore-file", "localize.md"});
    p.waitForFinished(120000);
    *diff = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  }

 private slots:
  void everyStepRunFromTheRunMenuWritesWhatTheCliWrites() {
    const QString loop = q(adit::test::sampleLog("rp_loop_60s"));
    const QString roadway = q(adit::test::sampleLog("roadway_200m"));
    const QString before = q(adit::test::sampleLog("rp_blast_before"));
    const QString after = q(adit::test::sampleLog("rp_blast_after"));
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.newProject(q(dir_.file("studio")), "studio"));
    const QString cliProject = q(dir_.file("cli.adit"));
    QProcess create;
    create.start(ADIT_CLI, {"project", "create", cliProject, "--name", "cli"});
    QVERIFY(create.waitForFinished(60000) && create.exitCode() == 0);

    // Each case's later inputs may name an earlier run's outputs: they are the studio's, and
    // the CLI project's run of the same number holds the same files.
    const QString studioRuns = q(w.project()->folder()) + "/runs";
    const QString editsFile = q(dir_.file("edits.json"));
    QFile edits(editsFile);
    QVERIFY(edits.open(QIODevice::WriteOnly));
    edits.write(R"({"edits": [{"op": "wall", "polyline": [[48, 58], [51, 58]], "width": 0.2, "note": "a door"}]})");
    edits.close();
    const std::vector<Case> cases = {
        {"simulate", {}, QString(ADIT_TEST_DATA_DIR) + "/scenarios/tiny_lhd.yaml"},
        {"slam", {{"log", loop + "/log.bag"}}, ""},
        {"grid",
         {{"log", loop + "/log.bag"}, {"trajectory", studioRuns + "/0002-slam/optimised.tum"}, {"align-to", loop}},
         ""},
        {"mapcheck", {{"map", studioRuns + "/0003-grid/map.yaml"}, {"truth", loop + "/truth_map.yaml"}}, ""},
        {"localize",
         {{"log", loop + "/log.bag"},
          {"map", studioRuns + "/0003-grid/map.yaml"},
          {"initial-pose-from", loop},
          {"truth", loop}},
         ""},
        {"eval", {{"ref", loop}, {"est", studioRuns + "/0002-slam/optimised.tum"}}, ""},
        {"correct", {{"log", roadway + "/log.bag"}, {"map", roadway + "/world_survey.pcd"}, {"truth", roadway}}, ""},
        {"merge",
         {{"base", before + "/truth_map.yaml"}, {"update", after + "/truth_map.yaml"}, {"initial", mergeGuess()}},
         ""},
        {"review", {{"map", studioRuns + "/0008-merge/map.yaml"}, {"previous", before + "/truth_map.yaml"}}, ""},
        {"edit", {{"map", studioRuns + "/0008-merge/map.yaml"}, {"edits", editsFile}}, ""}};
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      const QString studio = runInStudio(w, c);
      QVERIFY2(!studio.isEmpty(), qPrintable(c.step + " failed in the studio"));
      const QString cli = runInCli(cliProject, c, static_cast<int>(i) + 1);
      QVERIFY2(!cli.isEmpty(), qPrintable(c.step + " failed in the CLI"));
      QString diff;
      QVERIFY2(sameOutputs(studio, cli, &diff), qPrintable(c.step + ":\n" + diff));
    }
    // Every registered step was run, and the comparison does tell runs apart.
    QCOMPARE(cases.size(), adit::project::steps().size());
    QString diff;
    QVERIFY(!sameOutputs(studioRuns + "/0005-localize", cliProject + "/runs/0003-grid", &diff));
    QVERIFY(!diff.isEmpty());
    QCOMPARE(w.errorCount(), 0);
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("AditTests");
  StudioStepsTest t;
  return QTest::qExec(&t, argc, argv);
}
#include "studio_steps_test.moc"
