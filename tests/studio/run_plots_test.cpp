// The Plots tab: a run's plots come from its own files (events where they happened, the
// paper's histograms, error over time and distance), and the shown plot exports as PNG and CSV.
#include "app/studio/run_plots.hpp"

#include <QFile>
#include <QImage>
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/studio/project_runs.hpp"
#include "tests/support/temp_dir.hpp"
#include "widgets/plot_view.hpp"

using adit::project::Project;
using adit::studio::runPlots;
using adit::widgets::PlotView;

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// A 50 m straight drive and an estimate that drifts sideways by 1 % of the distance.
void writeDrive(const std::string& ref, const std::string& est) {
  std::string r, e;
  for (int i = 0; i <= 500; ++i) {
    const double t = 100 + 0.1 * i, x = 0.1 * i;
    r += std::to_string(t) + " " + std::to_string(x) + " 0 0 0 0 0 1\n";
    e += std::to_string(t) + " " + std::to_string(x) + " " + std::to_string(0.01 * x) + " 0 0 0 0 1\n";
  }
  adit::test::writeText(ref, r);
  adit::test::writeText(est, e);
}

}  // namespace

class RunPlotsTest : public QObject {
  Q_OBJECT
 private slots:
  void aLocalizationsPlotsMarkItsEventsWhereTheyHappenedAndExport() {
    adit::test::TempDir dir;
    Project p = Project::create(dir.file("p"), "kidnap");
    const auto r = adit::test::runKidnappedLocalization(p);
    const auto plots = runPlots("localize", q(p.outputFolder(r)));
    QVERIFY2(plots.note.isEmpty(), qPrintable(plots.note));
    QCOMPARE(static_cast<int>(plots.plots.size()), 2 + 4);  // std, agreement, four histograms
    // The delocalization mark at its time since the first scan (events.json's t).
    const nlohmann::json events = nlohmann::json::parse(adit::core::readFile(p.outputFolder(r) + "/events.json"));
    double t = -1;
    for (const auto& e : events["events"])
      if (e["kind"] == "delocalized") t = e["t"].get<double>();
    QVERIFY(t > 0);
    bool found = false;
    for (const auto& m : plots.plots[0].marks) found = found || (m.bad && std::abs(m.x - t) < 0.2);
    QVERIFY(found);
    QVERIFY(plots.plots[2].series[0].bars);
    PlotView view;
    view.resize(900, 500);
    view.setPlots(plots.plots);
    QCOMPARE(view.plotCount(), 6);
    view.showPlot(1);
    QCOMPARE(view.currentPlot(), 1);
    QVERIFY(view.exportCsv(q(dir.file("plot.csv"))));
    const QString csv = q(adit::core::readFile(dir.file("plot.csv")));
    QVERIFY(csv.startsWith("series,time since the first scan [s],value\n"));
    QVERIFY(csv.count('\n') > 1000);
    QVERIFY(view.exportPng(q(dir.file("plot.png")), 800, 400));
    QCOMPARE(QImage(q(dir.file("plot.png"))).size(), QSize(800, 400));
  }

  void trajectoryErrorIsPlottedOverTimeAndDistanceWhenEvalKeptThePerPoseErrors() {
    adit::test::TempDir dir;
    writeDrive(dir.file("ref.tum"), dir.file("est.tum"));
    Project p = Project::create(dir.file("p"), "drive");
    const auto with = adit::test::runInProject(p, "eval", {{"ref", dir.file("ref.tum")}, {"est", dir.file("est.tum")}},
                                               "per_pose: true\nalign: none\n");
    const auto plots = runPlots("eval", q(p.outputFolder(with)));
    QCOMPARE(static_cast<int>(plots.plots.size()), 2);
    const auto& byDistance = plots.plots[1].series[0];
    // At 40 m along the reference, 1 % of sideways drift: 0.40 m.
    const auto it = std::lower_bound(byDistance.x.begin(), byDistance.x.end(), 40.0);
    QVERIFY(it != byDistance.x.end());
    QVERIFY(std::abs(byDistance.y[static_cast<std::size_t>(it - byDistance.x.begin())] - 0.40) < 0.01);
    const auto without = adit::test::runInProject(
        p, "eval", {{"ref", dir.file("ref.tum")}, {"est", dir.file("est.tum")}}, "align: none\n");
    const auto none = runPlots("eval", q(p.outputFolder(without)));
    QVERIFY(none.plots.empty());
    QVERIFY(none.note.contains("per_pose: true"));
  }
};

QTEST_MAIN(RunPlotsTest)
#include "run_plots_test.moc"
