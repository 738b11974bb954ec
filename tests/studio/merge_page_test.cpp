// The Merge tab, driven as an engineer does: a merge from no guess is refused (B lies 36 m away
// in its own frame); B dragged over A gives a guess the alignment takes, and the merged map C
// has the new corridor; accept keeps C current, reject restores A as a new version, and the
// history lists every merge and restore.
#include <QtTest>
#include <cmath>
#include <memory>

#include "app/studio/main_window.hpp"
#include "app/studio/merge_page.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/studio/workflow_project.hpp"

using adit::studio::MainWindow;

class MergePageTest : public QObject {
  Q_OBJECT
  std::unique_ptr<adit::test::TempDir> dir_;
  QString project_, update_;

  // A merge run to its end, shown on the page.
  static void merge(MainWindow& w, const QString& acceptReason = QString()) {
    QVERIFY(w.mergePage()->runMerge(acceptReason));
    QVERIFY(w.waitForJobs(120000));
  }

 private slots:
  void init() {
    dir_ = std::make_unique<adit::test::TempDir>();
    adit::test::makeWorkflowProject(*dir_);
    adit::test::writeRoomUpdate(dir_->file("update.yaml"), 30, 20);
    project_ = QString::fromStdString(dir_->file("workflow.adit"));
    update_ = QString::fromStdString(dir_->file("update.yaml"));
  }

  void aDraggedGuessMakesTheRefusedMergeRightAndAcceptKeepsC() {
    MainWindow w(MainWindow::Options{false, false});
    w.resize(1280, 800);
    w.show();
    QVERIFY(w.openProject(project_));
    adit::studio::MergePage* page = w.mergePage();
    QVERIFY(page->setBase("room", "v0001"));
    QVERIFY(page->setUpdate(update_));

    // From no guess B does not overlap A: not merged, with the reason, and no version made.
    page->setGuess(0, 0, 0);
    merge(w);
    QVERIFY(!page->shownRun().isEmpty());
    QVERIFY2(page->refused(), qPrintable(page->numbersText()));
    QVERIFY2(page->numbersText().contains("Not merged") && page->numbersText().contains("outside this map"),
             qPrintable(page->numbersText()));
    QCOMPARE(w.project()->map("room")->versions.size(), std::size_t(1));

    // B dragged to about where it belongs (0.3 m and 1 degree off), turned about its middle.
    page->dragUpdate(QPointF(0, 0), QPointF(29.7, 20.2), false);
    QCOMPARE(page->guessX(), 29.7);
    const double before = page->guessYawDeg();
    page->dragUpdate(QPointF(60, 30), QPointF(60, 30.6), true);  // turning, about 1 degree
    QVERIFY(std::abs(page->guessYawDeg() - before) > 0.3 && std::abs(page->guessYawDeg() - before) < 3);
    merge(w);
    QVERIFY2(!page->refused(), qPrintable(page->numbersText()));
    QVERIFY2(std::hypot(page->foundShift().x() - 30, page->foundShift().y() - 20) < 0.05,
             qPrintable(page->numbersText()));
    QVERIFY(std::abs(page->foundYawDeg()) < 0.2);
    QVERIFY(page->changedRegionsShown() >= 1);
    const auto& room = *w.project()->map("room");
    QCOMPARE(QString::fromStdString(room.current().operation), QString("merge"));
    // C has the corridor the blast opened (12 m, 4 m in A), unknown in A.
    const auto C = adit::io::readGridMap(w.project()->absolutePath(room.current().path)).map;
    const int cx = static_cast<int>(std::floor((12.0 - C.origin.x) / C.resolution));
    const int cy = static_cast<int>(std::floor((4.0 - C.origin.y) / C.resolution));
    QVERIFY(C.inside(cx, cy));
    QCOMPARE(int(C.at(cx, cy)), 0);
    QVERIFY(page->accept());
    QCOMPARE(QString::fromStdString(w.project()->map("room")->current().operation), QString("merge"));
    QVERIFY2(page->history().value(0).contains("merge of v0001") && page->history().value(0).contains("current"),
             qPrintable(page->history().join(" | ")));
  }

  void rejectRestoresAAsANewVersionAndTheHistoryRestoresAny() {
    MainWindow w(MainWindow::Options{false, false});
    w.show();
    QVERIFY(w.openProject(project_));
    adit::studio::MergePage* page = w.mergePage();
    QVERIFY(page->setBase("room", "v0001"));
    QVERIFY(page->setUpdate(update_));
    page->setGuess(29.9, 20.1, 0);
    merge(w);
    QVERIFY2(!page->refused(), qPrintable(page->numbersText()));
    const std::string a = w.project()->map("room")->version("v0001")->sha256;
    QCOMPARE(page->reject(), QString("v0003"));
    const auto& room = *w.project()->map("room");
    QCOMPARE(QString::fromStdString(room.current().operation), QString("restore"));
    QCOMPARE(room.current().sha256, a);
    QVERIFY(page->history().value(0).contains("restore of v0001"));
    // The merge is still in the history, and can be restored.
    QCOMPARE(page->restore("v0002"), QString("v0004"));
    QCOMPARE(w.project()->map("room")->current().sha256, w.project()->map("room")->version("v0002")->sha256);
    QCOMPARE(page->history().size(), 4);
  }
};

QTEST_MAIN(MergePageTest)
#include "merge_page_test.moc"
