// The Review tab, driven as an engineer does: find a map version's findings, choose one (the
// map zooms to it), fix the blocking hole with the fill brush (undo / redo), note the speckle,
// apply the edits (a new version), review the new version and sign it off. Everything persists
// in the project; sign-off is refused while a blocking finding is open.
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QUndoStack>
#include <QtTest>
#include <memory>

#include "app/studio/main_window.hpp"
#include "app/studio/merge_page.hpp"
#include "app/studio/project_tree.hpp"
#include "app/studio/review_page.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/studio/workflow_project.hpp"
#include "widgets/grid_map_view.hpp"

using adit::studio::MainWindow;
using adit::studio::MapEditTools;

namespace {

const adit::review::Finding* findingOfKind(const adit::review::Review* r, const std::string& kind) {
  if (!r) return nullptr;
  for (const auto& f : r->findings)
    if (f.kind == kind) return &f;
  return nullptr;
}

}  // namespace

class ReviewPageTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  QString project_;

 private slots:
  void init() {
    dir_ = std::make_unique<adit::test::TempDir>();
    adit::test::makeWorkflowProject(*dir_);  // closed again: the window opens it
    project_ = QString::fromStdString(dir_->file("workflow.adit"));
  }

  void aReviewIsFoundFixedByEditsIntoANewVersionSignedAndKeptInTheProject() {
    {
      MainWindow w(MainWindow::Options{false, false});
      w.resize(1280, 800);
      w.show();
      QVERIFY(w.openProject(project_));
      QVERIFY(w.reviewMapVersion("room"));
      adit::studio::ReviewPage* page = w.reviewPage();
      QCOMPARE(page->version(), QString("v0001"));
      QVERIFY(page->findFindings());
      QVERIFY(w.waitForJobs(60000));
      const auto* hole = findingOfKind(page->shownReview(), "unknown_hole");
      const auto* speckle = findingOfKind(page->shownReview(), "speckle");
      QVERIFY2(hole && speckle, qPrintable(page->stateText()));
      QCOMPARE(QString::fromStdString(hole->severity), QString("blocking"));
      const QString holeId = QString::fromStdString(hole->id), speckleId = QString::fromStdString(speckle->id);
      QVERIFY2(page->stateText().contains("blocked by " + holeId), qPrintable(page->stateText()));

      // Sign-off is refused while the hole is open.
      const int errors = w.errorCount();
      QVERIFY(!page->signOff("A. Engineer", "mine surveyor", "fit for haulage"));
      QCOMPARE(w.errorCount(), errors + 1);

      // The hole filled as free with a 0.6 m brush, zig-zagging over it; undo and redo it.
      QVERIFY(page->selectFinding(holeId));
      MapEditTools* tools = page->editTools();
      tools->setTool(MapEditTools::Tool::FillFree);
      tools->setBrush(0.6);
      std::vector<QPointF> zigzag;
      bool rightwards = true;
      for (double y = 2.1; y <= 3.45; y += 0.4, rightwards = !rightwards) {
        zigzag.emplace_back(rightwards ? 4.9 : 7.1, y);
        zigzag.emplace_back(rightwards ? 7.1 : 4.9, y);
      }
      QVERIFY(tools->addStroke(zigzag));
      QCOMPARE(tools->edits().size(), std::size_t(1));
      QCOMPARE(tools->edits()[0].fixes, std::vector<std::string>{hole->id});
      tools->undoStack()->undo();
      QVERIFY(tools->edits().empty());
      tools->undoStack()->redo();
      QCOMPARE(tools->edits().size(), std::size_t(1));
      // The preview shows the fill; the reviewed version is untouched until applied.
      int cx = 0, cy = 0;
      QVERIFY(page->mapView()->cellAt(QPointF(adit::test::kHoleX, adit::test::kHoleY), cx, cy));
      QCOMPARE(int(page->mapView()->map()->at(cx, cy)), 0);

      // The speckle is noted, which needs a note.
      QVERIFY(!page->markFinding(speckleId, "noted", ""));
      QVERIFY(page->markFinding(speckleId, "noted", "a roof bolt plate, seen on the drive"));

      const QString v2 = page->applyEdits();
      QCOMPARE(v2, QString("v0002"));
      QCOMPARE(page->version(), v2);  // the page moves on to the new version
      const auto* before = w.project()->reviewOf("room", "v0001");
      QVERIFY(before);
      QCOMPARE(QString::fromStdString(before->finding(hole->id)->status), QString("fixed"));

      // The new version's own review has nothing blocking: it is signed off.
      QVERIFY(page->findFindings());
      QVERIFY(w.waitForJobs(60000));
      QVERIFY(page->shownReview());
      QVERIFY2(page->shownReview()->openBlocking().empty(), qPrintable(page->stateText()));
      QVERIFY(page->signOff("A. Engineer", "mine surveyor", "fit for haulage"));
      QVERIFY(page->stateText().contains("Signed"));
      QVERIFY(w.closeProject());
    }
    // Everything is in the project on disk.
    const auto p = adit::project::Project::open(project_.toStdString(), adit::project::Project::Access::ReadOnly);
    const auto* signedReview = p.reviewOf("room", "v0002");
    QVERIFY(signedReview && signedReview->signoff);
    QCOMPARE(QString::fromStdString(signedReview->signoff->name), QString("A. Engineer"));
    QCOMPARE(QString::fromStdString(p.map("room")->current().operation), QString("edit"));
    const auto* first = p.reviewOf("room", "v0001");
    QVERIFY(first);
    QCOMPARE(QString::fromStdString(findingOfKind(first, "speckle")->status), QString("noted"));
    const auto edited = adit::io::readGridMap(p.absolutePath(p.map("room")->current().path)).map;
    QCOMPARE(int(edited.at(140, 75)), 0);  // the hole's centre
  }

  void aFindingChosenIsZoomedToWithItsEvidence() {
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(project_));
    QVERIFY(w.reviewMapVersion("room"));
    adit::studio::ReviewPage* page = w.reviewPage();
    QVERIFY(page->findFindings());
    QVERIFY(w.waitForJobs(60000));
    const auto* hole = findingOfKind(page->shownReview(), "unknown_hole");
    QVERIFY(hole);
    QVERIFY(page->selectFinding(QString::fromStdString(hole->id)));
    QCOMPARE(page->selectedFinding(), QString::fromStdString(hole->id));
    QApplication::processEvents();
    QGraphicsView* v = page->mapView()->view();
    const QRectF shown = v->mapToScene(v->viewport()->rect()).boundingRect();
    QVERIFY2(shown.contains(QRectF(QPointF(5.0, 2.0), QPointF(7.0, 3.5))), "the hole is in view");
    QVERIFY2(shown.width() < 9.0, "zoomed in from the whole 13 m map");
    QVERIFY2(page->evidenceText().contains("area_m2"), qPrintable(page->evidenceText()));
    // No SLAM run is behind an imported map: no wall band, and the page says so.
    QCOMPARE(page->wallBandPointsShown(), std::size_t(0));
  }

  void eachWorkflowTabOpensOnTheMapVersionTheTreeOffers() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    for (const auto& [page, view] : {std::pair{"zones", MainWindow::View::Zones},
                                     {"merge", MainWindow::View::Merge},
                                     {"bundle", MainWindow::View::Bundle},
                                     {"review", MainWindow::View::Review}}) {
      QVERIFY2(w.openWorkflow(page, "room", "v0001"), page);
      QCOMPARE(w.currentView(), view);
    }
    QCOMPARE(w.reviewPage()->version(), QString("v0001"));
    QVERIFY(!w.openWorkflow("zones", "room", "v0042"));
    // The map version items carry what the context menu opens.
    auto* maps = w.projectTree()->section("maps");
    QVERIFY(maps && maps->childCount() == 1);
    QCOMPARE(maps->child(0)->child(0)->data(0, adit::studio::ProjectTree::MapVersionRole).toString(),
             QString("room@v0001"));
  }

  void aTabInTheBackgroundLoadsItsMapOnlyWhenShown() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    QApplication::processEvents();
    QVERIFY(w.reviewPage()->mapId().isEmpty());  // opening the project loaded nothing for the hidden tab
    w.showView(MainWindow::View::Review);
    QApplication::processEvents();
    QCOMPARE(w.reviewPage()->mapId(), QString("room"));
    QVERIFY(w.reviewPage()->mapView()->hasMap());
    // Closing the project leaves nothing of it in the workflow tabs.
    QVERIFY(w.reviewPage()->findFindings());
    QVERIFY(w.waitForJobs(60000));
    QVERIFY(w.closeProject());
    QVERIFY(!w.reviewPage()->mapView()->hasMap());
    QVERIFY(w.reviewPage()->mapId().isEmpty());
    QVERIFY(w.reviewPage()->mapView()->view()->scene()->items().isEmpty());
    QVERIFY(!w.mergePage()->findChild<adit::widgets::GridMapView*>("mergeOverlay")->hasMap());
  }

  void theThreeDWallBandIsShownBesideTheGridOfAMapMadeFromASlamRun() {
    // A copy of the main job's project: its map "loop" is a grid made from a SLAM run's trajectory.
    const QString copy = QString::fromStdString(adit::test::copyProject(ADIT_MAIN_JOB_PROJECT, *dir_));
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(copy));
    QVERIFY(w.reviewMapVersion("loop"));
    adit::studio::ReviewPage* page = w.reviewPage();
    // The band: the SLAM map's points within 0.15 m of the 2D LiDARs' height, drawn on the grid.
    QVERIFY2(page->wallBandPointsShown() > 1000, qPrintable(QString::number(page->wallBandPointsShown())));
    QVERIFY(page->wallBandView()->hasMap());
    QCOMPARE(page->wallBandView()->map()->width, page->mapView()->map()->width);
    // A map made from the simulator's truth trajectory (the update drive's) has no 3D map behind it.
    QVERIFY(w.reviewMapVersion("zone-update"));
    QCOMPARE(w.reviewPage()->wallBandPointsShown(), std::size_t(0));
    QVERIFY(w.closeProject());
  }
};

QTEST_MAIN(ReviewPageTest)
#include "review_page_test.moc"
