// ProjectTree: the tree shows a project folder's logs, runs and maps as project.json has them.
#include "app/studio/project_tree.hpp"

#include <QSignalSpy>
#include <QtTest>
#include <filesystem>

#include "engine/pipeline/pipeline_run.hpp"
#include "engine/pipeline/recipe.hpp"
#include "engine/project/project.hpp"
#include "tests/engine/pipeline/room_recipe.hpp"
#include "tests/support/temp_dir.hpp"

using adit::project::Project;
using adit::project::RunStatus;
using adit::studio::ProjectTree;

namespace {

QStringList childTexts(QTreeWidgetItem* item) {
  QStringList out;
  for (int i = 0; i < item->childCount(); ++i) out << item->child(i)->text(0);
  return out;
}

// A project with one outside log, one succeeded run with outputs, one failed run and a grid
// run whose map is the first version of map "zone".
Project makeProject(const adit::test::TempDir& dir) {
  Project p = Project::create(dir.file("proj"), "Level 3");
  adit::test::writeText(dir.file("drive.bag"), "x");
  p.addLog(dir.file("drive.bag"));
  const auto ok = p.beginRun("simulate", "name: a\n", {}, {});
  const std::string out = p.outputFolder(ok);
  std::filesystem::create_directories(out);
  for (const char* f : {"log.bag", "truth_front_body.tum", "world_truth.pcd", "truth_map.pgm"})
    adit::test::writeText(out + "/" + f, "x");
  adit::test::writeText(out + "/truth_map.yaml", "image: truth_map.pgm\n");
  p.finishRun(ok.id, {});
  const auto bad = p.beginRun("simulate", "name: b\n", {}, {});
  p.finishRun(bad.id, {RunStatus::Failed, "b.yaml: line 3: key 'seed': expected an integer", "", 0, ""});
  const auto grid = p.beginRun("grid", "{}\n", {{"log", out + "/log.bag"}}, {"log"});
  std::filesystem::create_directories(p.outputFolder(grid));
  adit::test::writeText(p.outputFolder(grid) + "/map.pgm", "x");
  adit::test::writeText(p.outputFolder(grid) + "/map.yaml", "image: map.pgm\n");
  p.finishRun(grid.id, {}, "zone");
  p.save();
  return p;
}

}  // namespace

class ProjectTreeTest : public QObject {
  Q_OBJECT
 private slots:
  void showsTheLogsRunsAndMapsOfAProjectFolder() {
    adit::test::TempDir dir;
    const Project p = makeProject(dir);
    ProjectTree tree;
    tree.setProject(&p);
    QCOMPARE(tree.topLevelItemCount(), 3);
    QCOMPARE(tree.section("logs")->text(0), QString("Logs (2)"));
    QCOMPARE(childTexts(tree.section("logs")), (QStringList{"drive.bag", "log.bag"}));
    QCOMPARE(tree.section("runs")->text(0), QString("Runs (3)"));
    // Newest run first, with its status; a succeeded run lists what it wrote.
    QCOMPARE(childTexts(tree.section("runs")),
             (QStringList{"0003 grid — succeeded", "0002 simulate — failed", "0001 simulate — succeeded"}));
    QTreeWidgetItem* ok = tree.section("runs")->child(2);
    QCOMPARE(childTexts(ok), (QStringList{"log.bag", "truth_front_body.tum", "truth_map.yaml", "world_truth.pcd"}));
    QCOMPARE(ok->child(2)->data(0, ProjectTree::KindRole).toString(), QString("grid_map"));
    QVERIFY(tree.section("runs")->child(1)->toolTip(0).contains("key 'seed': expected an integer"));
    // The map versions, newest first, each with the operation and the run that made it.
    QCOMPARE(childTexts(tree.section("maps")), (QStringList{"zone"}));
    QCOMPARE(childTexts(tree.section("maps")->child(0)), (QStringList{"v0001 mapping (run 0003) — current"}));
  }

  void aMissingLogIsMarked() {
    adit::test::TempDir dir;
    const Project p = makeProject(dir);
    std::filesystem::remove(dir.file("drive.bag"));
    ProjectTree tree;
    tree.setProject(&p);
    QCOMPARE(tree.section("logs")->child(0)->text(0), QString("drive.bag (missing)"));
  }

  void activatingAnItemAsksToOpenItsFile() {
    adit::test::TempDir dir;
    const Project p = makeProject(dir);
    ProjectTree tree;
    tree.setProject(&p);
    QSignalSpy open(&tree, &ProjectTree::openRequested);
    QTreeWidgetItem* map = tree.section("maps")->child(0)->child(0);
    emit tree.itemActivated(map, 0);
    QCOMPARE(open.count(), 1);
    QCOMPARE(open[0][0].toString(), QString::fromStdString(p.folder()) + "/runs/0003-grid/map.yaml");
    QCOMPARE(open[0][1].toString(), QString("grid_map"));
    emit tree.itemActivated(tree.section("logs"), 0);  // sections open nothing
    QCOMPARE(open.count(), 1);
  }

  void aPipelineReportIsListedAndOpensAsAReport() {
    adit::test::TempDir dir;
    const Project p = makeProject(dir);
    ProjectTree tree;
    tree.setProject(&p);
    QVERIFY(!tree.section("reports"));  // none before a pipeline ran
    std::filesystem::create_directories(p.folder() + "/report");
    adit::test::writeText(p.folder() + "/report/index.html", "<html></html>");
    tree.refresh();
    QVERIFY(tree.section("reports"));
    QTreeWidgetItem* report = tree.section("reports")->child(0);
    QVERIFY(report->text(0).startsWith("Pipeline report ("));
    QSignalSpy open(&tree, &ProjectTree::openRequested);
    emit tree.itemActivated(report, 0);
    QCOMPARE(open.count(), 1);
    QCOMPARE(open[0][0].toString(), QString::fromStdString(p.folder()) + "/report/index.html");
    QCOMPARE(open[0][1].toString(), QString("report"));
  }

  void aMapVersionSaysWhereItsReviewStandsAndWhetherItWasExported() {
    adit::test::TempDir dir;
    Project p = Project::create(dir.file("room.adit"), "room");
    const auto run = adit::pipeline::runPipeline(p, adit::pipeline::loadRecipe(adit::test::writeRoomRecipe(dir)), {});
    QVERIFY(run.ok());
    ProjectTree tree;
    tree.setProject(&p);
    QStringList versions;
    for (int i = 0; i < tree.section("maps")->childCount(); ++i) versions << childTexts(tree.section("maps")->child(i));
    // The edited version was reviewed, signed and bundled (the recipe's last tasks).
    const QString edited = versions.filter(" edit ").value(0);
    QVERIFY2(edited.contains("— review signed") && edited.contains("— exported"), qPrintable(versions.join(" | ")));
    // The imported room it was edited from: neither reviewed nor exported.
    const QString imported = versions.filter(" import").value(0);
    QVERIFY2(!imported.isEmpty() && !imported.contains("review") && !imported.contains("exported"),
             qPrintable(versions.join(" | ")));
  }

  void refreshingAfterAChangeShowsIt() {
    adit::test::TempDir dir;
    Project p = makeProject(dir);
    ProjectTree tree;
    tree.setProject(&p);
    tree.section("runs")->setExpanded(false);
    p.beginRun("simulate", "", {}, {});
    tree.refresh();
    QCOMPARE(tree.section("runs")->text(0), QString("Runs (4)"));
    QCOMPARE(tree.section("runs")->child(0)->text(0), QString("0004 simulate — running"));
    QVERIFY(!tree.section("runs")->isExpanded());  // the user's folding is kept
    tree.setProject(nullptr);
    QCOMPARE(tree.topLevelItemCount(), 0);
  }
};

QTEST_MAIN(ProjectTreeTest)
#include "project_tree_test.moc"
