// ResultsPage: a run's results page shows the numbers of its own result files, its warnings
// first (a delocalization after a kidnap), its figures; Markdown reports render.
#include "app/studio/results_page.hpp"

#include <QDialog>

#include "app/studio/user_guide.hpp"

#include <QTextBrowser>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/engine/pipeline/room_recipe.hpp"
#include "tests/studio/project_runs.hpp"
#include "tests/support/temp_dir.hpp"

using adit::project::Project;
using adit::studio::ResultsPage;
using nlohmann::json;

namespace {

json jsonOf(const std::string& path) { return json::parse(adit::core::readFile(path)); }

QString fixed(double v, int digits) { return QString::number(v, 'f', digits); }

}  // namespace

class ResultsPageTest : public QObject {
  Q_OBJECT
 private slots:
  void aMapcheckRunShowsTheNumbersOfItsOwnFile() {
    adit::test::TempDir dir;
    adit::test::writeRoomMap(dir.file("room.yaml"));
    adit::test::writeRoomMap(dir.file("shifted.yaml"), 2);
    Project p = Project::create(dir.file("p"), "room");
    const auto r =
        adit::test::runInProject(p, "mapcheck", {{"map", dir.file("shifted.yaml")}, {"truth", dir.file("room.yaml")}});
    QCOMPARE(QString(adit::project::toString(r.status)), QString("succeeded"));
    ResultsPage page;
    page.resize(900, 700);
    QVERIFY(page.showRun(r, p));
    const json own = jsonOf(p.outputFolder(r) + "/mapcheck.json");
    const QString text = page.browser()->toPlainText();
    QVERIFY2(text.contains(fixed(own["omega"]["value"].get<double>(), 4)), qPrintable(text));
    QVERIFY(text.contains(fixed(own["wall_distance"]["mean"].get<double>(), 4)));
    QVERIFY(text.contains("wall precision / recall"));
    QCOMPARE(page.warnings(), 0);
  }

  void aKidnappedLocalizationSaysItsDelocalizationFirstAndShowsItsFigures() {
    adit::test::TempDir dir;
    Project p = Project::create(dir.file("p"), "kidnap");
    const auto r = adit::test::runKidnappedLocalization(p);
    QCOMPARE(QString(adit::project::toString(r.status)), QString("succeeded"));
    ResultsPage page;
    page.resize(900, 700);
    QVERIFY(page.showRun(r, p));
    QVERIFY(page.failures() >= 1);  // the teleport delocalizes it
    const QString text = page.browser()->toPlainText();
    const int warning = text.indexOf("delocalized:"), table = text.indexOf("AMCL replay");
    QVERIFY2(warning >= 0 && table > warning, qPrintable(text.left(600)));
    const json own = jsonOf(p.outputFolder(r) + "/localize.json");
    QVERIFY(text.contains(fixed(own["accuracy"]["position_rmse_m"].get<double>(), 4)));
    const QString html = page.browser()->toHtml();
    QVERIFY(html.contains("-std.png"));
    QVERIFY(html.contains("-histograms.png"));
    page.grab().save(ADIT_TEST_OUTPUT_DIR "/results_page_kidnap.png");  // to look at
  }

  void aStepWithoutResultsSaysSo() {
    adit::test::TempDir dir;
    adit::test::writeRoomMap(dir.file("room.yaml"));
    adit::test::writeText(dir.file("edits.json"), R"({"edits": []})");
    Project p = Project::create(dir.file("p"), "room");
    const auto r =
        adit::test::runInProject(p, "edit", {{"map", dir.file("room.yaml")}, {"edits", dir.file("edits.json")}});
    ResultsPage page;
    QVERIFY(!page.showRun(r, p));
    QVERIFY(page.browser()->toPlainText().contains("writes no results page"));
  }

  void theUserGuideRendersWithItsPictures() {
    QDialog* guide = adit::studio::showUserGuide(nullptr);
    auto* browser = guide->findChild<QTextBrowser*>("userGuideBrowser");
    QVERIFY(browser);
    QVERIFY(browser->toPlainText().contains("The commissioning day"));
    for (const char* image : {"results", "plots", "3d", "grid", "replay"}) {
      const QUrl url(QString("images/%1.png").arg(image));
      QVERIFY2(browser->toHtml().contains(url.toString()), image);
      const QVariant data = browser->loadResource(QTextDocument::ImageResource, url);  // relative to the guide
      QVERIFY2(data.isValid() && !data.toByteArray().isEmpty(), image);
    }
    guide->close();
  }

  void aMarkdownReportRendersWithItsTable() {
    adit::test::TempDir dir;
    adit::test::writeText(dir.file("r.md"), "# Localization\n\n| quantity | value |\n|---|---:|\n| RMSE | 0.0398 |\n");
    ResultsPage page;
    QVERIFY(page.showMarkdown(q(dir.file("r.md"))));
    QVERIFY(page.browser()->toPlainText().contains("0.0398"));
    QVERIFY(page.browser()->toHtml().contains("<table"));
    page.clear();
    QVERIFY(page.browser()->toPlainText().isEmpty());
  }

 private:
  static QString q(const std::string& s) { return QString::fromStdString(s); }
};

QTEST_MAIN(ResultsPageTest)
#include "results_page_test.moc"
