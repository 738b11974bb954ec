#include "app/studio/results_page.hpp"

#include <QFileInfo>
#include <QLabel>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "app/report/report_figures.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/report/report_html.hpp"
#include "engine/report/run_results.hpp"

namespace adit::studio {
namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

ResultsPage::ResultsPage(QWidget* parent) : QWidget(parent), empty_(new QLabel), browser_(new QTextBrowser) {
  setObjectName("resultsPage");
  browser_->setObjectName("resultsBrowser");
  browser_->setOpenExternalLinks(true);
  empty_->setWordWrap(true);
  empty_->setText(tr("Select a run in the project tree, or open a Markdown report, to see its results here."));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(empty_);
  layout->addWidget(browser_, 1);
}

ResultsPage::~ResultsPage() = default;

void ResultsPage::clear() {
  browser_->clear();
  figures_.reset();
  warnings_ = failures_ = 0;
  empty_->show();
}

bool ResultsPage::showRun(const project::RunRecord& run, const project::Project& project) {
  return show(run.step, project.outputFolder(run), &run, &project,
              tr("Run %1: %2 — %3").arg(q(run.id), q(run.step), q(project::toString(run.status))));
}

bool ResultsPage::showFolder(const QString& folder) {
  const std::string step = report::stepOfFolder(folder.toStdString());
  return show(step, folder.toStdString(), nullptr, nullptr, tr("%1 (%2)").arg(QFileInfo(folder).fileName(), q(step)));
}

bool ResultsPage::showMarkdown(const QString& path) {
  try {
    browser_->setMarkdown(q(core::readFile(path.toStdString())));
  } catch (const std::exception& e) {
    browser_->setPlainText(q(e.what()));
    return false;
  }
  browser_->setSearchPaths({QFileInfo(path).absolutePath()});  // images next to the report
  warnings_ = failures_ = 0;
  empty_->hide();
  return true;
}

bool ResultsPage::show(const std::string& step, const std::string& folder, const project::RunRecord* run,
                       const project::Project* project, const QString& title) {
  empty_->hide();
  warnings_ = failures_ = 0;
  if (report::resultsSection(step).empty()) {
    browser_->setHtml(tr("<h2>%1</h2><p>This step writes no results page; its files are in %2.</p>")
                          .arg(title.toHtmlEscaped(), q(folder).toHtmlEscaped()));
    return false;
  }
  report::RunResults res = report::runResults(step, folder, run, project);
  res.item["task"] = run ? "run-" + run->id : "results";
  for (const report::Warning& w : res.warnings) ++warnings_, failures_ += w.bad;
  // The 2D figures only: the 3D map is what the 3D view shows.
  figures_ = std::make_unique<QTemporaryDir>();
  const report::FigureSet figures =
      report::drawRunFigures(res.section, res.item, figures_->path().toStdString(), false);
  for (const std::string& n : figures.notes) res.read_problems.push_back(n);
  std::vector<report::Figure> placed;
  for (report::Figure f : figures.figures) {
    f.file = figures_->path().toStdString() + "/" + f.file;
    placed.push_back(f);
  }
  const int width = std::max(400, browser_->viewport()->width() - 40);
  browser_->setHtml(q(report::runResultsHtml(res, title.toStdString(), folder, placed, std::min(width, 900))));
  return true;
}

}  // namespace adit::studio
