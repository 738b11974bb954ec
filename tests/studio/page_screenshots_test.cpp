// `adit-studio PROJECT --screenshot OUT --page NAME` renders each page of a project's run as
// a user sees it, compared with the baselines in tests/data/screenshots with a tolerance (the
// run's clock times and folder differ from run to run; the rest must not). The run is the
// kidnapped localization (rp_kidnap on its true map), whose pages have a delocalization to show.
#include <QImage>
#include <QProcess>
#include <QtTest>
#include <memory>

#include "engine/core/progress.hpp"
#include "engine/project/map_workflow.hpp"
#include "tests/studio/project_runs.hpp"
#include "tests/studio/workflow_project.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/widgets/gui_test_support.hpp"

class PageScreenshotsTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  QString project_, workflow_;

  void compare(const QStringList& pageArgs, const QString& name, const QString& project = QString()) {
    const QString out = QString::fromStdString(dir_->file(name.toStdString() + ".png"));
    QProcess p;
    // No signing keys of this machine's user on the bundle page: a key folder of the test's own.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("ADIT_CONFIG_DIR", QString::fromStdString(dir_->file("config")));
    p.setProcessEnvironment(env);
    p.start(ADIT_STUDIO, QStringList{project.isEmpty() ? project_ : project, "--screenshot", out} + pageArgs);
    QVERIFY(p.waitForFinished(120000));
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
             qPrintable(name + ": " + QString::fromUtf8(p.readAllStandardError())));
    const QImage img(out);
    QCOMPARE(img.size(), QSize(1280, 800));
    QString report;
    const double error = adit::test::compareWithBaseline(img, name, &report);
    qInfo("%s", qPrintable(report));
    QVERIFY2(error >= 0, qPrintable(report));
    QVERIFY2(error < 10, qPrintable(report));
  }

 private slots:
  void initTestCase() {
    dir_ = std::make_unique<adit::test::TempDir>();
    auto p = adit::project::Project::create(dir_->file("kidnap.adit"), "kidnap");
    const auto r = adit::test::runKidnappedLocalization(p);
    QCOMPARE(QString(adit::project::toString(r.status)), QString("succeeded"));
    project_ = QString::fromStdString(dir_->file("kidnap.adit"));
    // The workflow pages: the defective room, reviewed.
    auto w = adit::test::makeWorkflowProject(*dir_);
    adit::core::Progress progress;
    adit::project::reviewVersion(w, "room", "v0001", progress);
    w.addZoneSet("room", R"({"zones": [{"id": "K1", "type": "keepout", "name": "pillar",
        "polygon": [[1, 1], [2, 1], [2, 2], [1, 2]]}, {"id": "S1", "type": "speed", "percent": 40,
        "polygon": [[2, 2], [5, 2], [6, 5], [2, 4]]}],
        "targets": [{"name": "dump 1", "kind": "dump", "x": 7, "y": 6, "yaw_deg": 90}]})");
    w.save();
    // A map update after the blast, merged from a guess 0.14 m off.
    adit::test::writeRoomUpdate(dir_->file("update.yaml"), 30, 20);
    const auto merged = adit::test::runInProject(w, "merge",
                                                 {{"base", w.absolutePath(w.map("room")->current().path)},
                                                  {"update", dir_->file("update.yaml")},
                                                  {"initial", "29.9,20.1,0"}});
    QCOMPARE(QString(adit::project::toString(merged.status)), QString("succeeded"));
    workflow_ = QString::fromStdString(w.folder());
  }
  void theResultsPageLooksLikeItsBaseline() { compare({"--page", "results"}, "page_results_kidnap"); }
  void thePlotsPageLooksLikeItsBaseline() { compare({"--page", "plots"}, "page_plots_kidnap"); }
  void theReplayPageLooksLikeItsBaseline() { compare({"--page", "replay", "--time", "40"}, "page_replay_kidnap"); }
  void theReviewPageLooksLikeItsBaseline() {
    compare({"--page", "review", "--map", "room@v0001"}, "page_review_room", workflow_);
  }
  void theZonesPageLooksLikeItsBaseline() { compare({"--page", "zones"}, "page_zones_room", workflow_); }
  void theMergePageLooksLikeItsBaseline() { compare({"--page", "merge"}, "page_merge_room", workflow_); }
  void theBundlePageLooksLikeItsBaseline() { compare({"--page", "bundle"}, "page_bundle_room", workflow_); }
};

QTEST_MAIN(PageScreenshotsTest)
#include "page_screenshots_test.moc"
