// The Bundle tab, driven as an engineer does: a keepout zone drawn on the Zones tab ends up in
// the exported bundle's keepout mask; the bundle exported from the GUI passes `adit bundle
// verify`; an unsigned version is refused unless forced with a reason (recorded); verify lists
// each check, and a damaged bundle fails its check.
#include <QFileInfo>
#include <QProcess>
#include <QtTest>
#include <fstream>
#include <memory>

#include "app/studio/bundle_page.hpp"
#include "app/studio/main_window.hpp"
#include "app/studio/zone_editor.hpp"
#include "app/studio/zones_page.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/progress.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/project/map_workflow.hpp"
#include "tests/studio/workflow_project.hpp"
#include "widgets/grid_map_view.hpp"

using adit::studio::MainWindow;

class BundlePageTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  QString project_;

  QString bundleFile(const QString& name) const { return QString::fromStdString(dir_->file(name.toStdString())); }

 private slots:
  void init() {
    dir_ = std::make_unique<adit::test::TempDir>();
    qputenv("ADIT_CONFIG_DIR", QByteArray::fromStdString(dir_->file("config")));
    // v0001 reviewed and fixed by edits into v0002, whose review is signed.
    auto p = adit::test::makeWorkflowProject(*dir_);
    adit::core::Progress progress;
    adit::project::reviewVersion(p, "room", "v0001", progress);
    adit::core::writeFileAtomic(dir_->file("edits.json"), R"({"edits": [
        {"op": "fill_unknown", "polygon": [[4.9, 1.9], [7.1, 1.9], [7.1, 3.6], [4.9, 3.6]], "value": "free"},
        {"op": "erase", "polygon": [[1.9, 5.9], [2.2, 5.9], [2.2, 6.2], [1.9, 6.2]]}]})");
    QCOMPARE(QString::fromStdString(adit::project::editVersion(p, "room", "v0001", dir_->file("edits.json"), progress)),
             QString("v0002"));
    auto& r = const_cast<adit::review::Review&>(adit::project::reviewVersion(p, "room", "v0002", progress));
    adit::review::sign(r, {"A. Engineer", "mine surveyor", "", "fit for haulage", ""},
                       p.map("room")->version("v0002")->sha256);
    p.save();
    project_ = QString::fromStdString(p.folder());
  }

  void aKeepoutDrawnInTheStudioIsInTheExportedBundleThatAditVerifies() {
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(project_));
    QString error;
    QVERIFY2(w.showWorkflowPage("zones", "room@v0002", &error), qPrintable(error));
    auto* editor = w.zonesPage()->editor();
    editor->setTool(adit::studio::ZoneEditor::Tool::Keepout);
    QCOMPARE(editor->addZone({QPointF(1, 1), QPointF(2, 1), QPointF(2, 2), QPointF(1, 2)}), QString("K1"));
    QCOMPARE(w.zonesPage()->save(), QString("z0001"));

    QVERIFY(w.showWorkflowPage("bundle", "room@v0002", &error));
    adit::studio::BundlePage* page = w.bundlePage();
    QVERIFY2(page->contents().filter("review: signed by A. Engineer").size() == 1,
             qPrintable(page->contents().join("\n")));
    QVERIFY2(page->contents().filter("zone set z0001: 1 keepout").size() == 1, qPrintable(page->contents().join("\n")));
    QVERIFY(page->createKey("site"));
    page->setOutput(bundleFile("room-v2.aditbundle"));
    QCOMPARE(page->exportBundle(), bundleFile("room-v2.aditbundle"));
    QCOMPARE(w.project()->bundles().size(), std::size_t(1));

    // The command line accepts it, with the key made in the studio.
    QProcess adit;
    adit.setProcessEnvironment(QProcessEnvironment::systemEnvironment());
    adit.start(ADIT_CLI, {"bundle", "verify", bundleFile("room-v2.aditbundle"), "--key", "site"});
    QVERIFY(adit.waitForFinished(60000));
    QVERIFY2(adit.exitCode() == 0, adit.readAllStandardError().constData());

    // The keepout drawn is in the vehicle's keepout mask.
    const auto key = adit::bundle::loadPublicKey("site");
    adit::bundle::extractBundle(bundleFile("room-v2.aditbundle").toStdString(), key, dir_->file("extracted"));
    const auto mask = adit::io::readGridMap(dir_->file("extracted/keepout_mask.yaml")).map;
    QCOMPARE(int(mask.at(50, 50)), 100);  // (1.5, 1.5) m: inside the zone
    QCOMPARE(int(mask.at(100, 100)), 0);  // (4, 4) m: outside

    // Verify in the studio: every check passed, and the map shown.
    QVERIFY(page->verify(bundleFile("room-v2.aditbundle"), "site"));
    QCOMPARE(page->checks().size(), 9);
    QCOMPARE(page->checks().filter(": passed").size(), 9);
    QVERIFY(page->bundleMap()->hasMap());
  }

  void anUnsignedVersionIsRefusedUnlessForcedWithAReasonThatIsRecorded() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    QString error;
    QVERIFY(w.showWorkflowPage("bundle", "room@v0001", &error));
    adit::studio::BundlePage* page = w.bundlePage();
    QVERIFY(page->contents().filter("NOT signed").size() == 1);
    QVERIFY(page->createKey("site"));
    page->setOutput(bundleFile("v1.aditbundle"));
    int errors = w.errorCount();
    QVERIFY(page->exportBundle().isEmpty());
    QCOMPARE(w.errorCount(), ++errors);
    QVERIFY(!QFileInfo::exists(bundleFile("v1.aditbundle")));
    page->setForce(true, "");  // forced, but without saying why
    QVERIFY(page->exportBundle().isEmpty());
    QCOMPARE(w.errorCount(), ++errors);
    page->setForce(true, "bench test of the loader, not for haulage");
    QCOMPARE(page->exportBundle(), bundleFile("v1.aditbundle"));
    QCOMPARE(QString::fromStdString(w.project()->bundles().back().force_reason),
             QString("bench test of the loader, not for haulage"));
    const auto s = adit::bundle::readBundleSummary(bundleFile("v1.aditbundle").toStdString());
    QVERIFY(s.forced);
    QCOMPARE(QString::fromStdString(s.force_reason), QString("bench test of the loader, not for haulage"));
  }

  void aDamagedBundleFailsItsCheckAndTheRestIsNotChecked() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    QString error;
    QVERIFY(w.showWorkflowPage("bundle", "room@v0002", &error));
    adit::studio::BundlePage* page = w.bundlePage();
    QVERIFY(page->createKey("site"));
    page->setOutput(bundleFile("b.aditbundle"));
    QVERIFY(!page->exportBundle().isEmpty());
    // Another key: the signature check fails.
    QVERIFY(page->createKey("other"));
    const int errors = w.errorCount();
    QVERIFY(!page->verify(bundleFile("b.aditbundle"), "other"));
    QCOMPARE(w.errorCount(), errors);  // a failed check is shown on the page, not as an error box
    const QStringList c = page->checks();
    QCOMPARE(c.value(2), QString("signed with the trusted key: failed"));
    QCOMPARE(c.filter(": not checked").size(), 6);
    QVERIFY(!page->bundleMap()->hasMap());
  }

  void aDriveIsReplayedAgainstAVerifiedBundle() {
    // The main job's project: its bundle of zone@v0002 and the drive after the blast.
    const QString copy = QString::fromStdString(adit::test::copyProject(ADIT_MAIN_JOB_PROJECT, *dir_));
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(copy));
    const auto* earlier = w.project()->run("0011");  // the CLI's replay against the bundle
    QVERIFY(earlier && earlier->input("log") && earlier->input("initial-pose-from"));
    const QString log = QString::fromStdString(w.project()->absolutePath(earlier->input("log")->value));
    const QString from = QString::fromStdString(w.project()->absolutePath(earlier->input("initial-pose-from")->value));
    adit::studio::BundlePage* page = w.bundlePage();
    QVERIFY(page->verify(copy + "/bundles/zone-v0002.aditbundle", copy + "/keys/demo.pub"));
    const std::size_t runs = w.project()->runs().size();
    QVERIFY(page->replayAgainstBundle(log, from));
    QVERIFY(w.waitForJobs(300000));
    QCOMPARE(w.project()->runs().size(), runs + 1);
    const auto& replay = w.project()->runs().back();
    QVERIFY2(replay.status == adit::project::RunStatus::Succeeded, replay.error.c_str());
    QCOMPARE(QString::fromStdString(replay.step), QString("localize"));
    QVERIFY(replay.input("bundle"));
    // Shown as selecting it would: the replay of the drive on the bundle's map.
    QCOMPARE(w.currentView(), MainWindow::View::Replay);
    QVERIFY(w.closeProject());
  }
};

QTEST_MAIN(BundlePageTest)
#include "bundle_page_test.moc"
