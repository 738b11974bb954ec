#pragma once
// The Results tab: a run's results as a readable page (the numbers of its result files in
// tables, its warnings first: a delocalization, a re-seed after a look-alike place, rejected
// corrections, a refused merge; its 2D figures), or a Markdown report rendered. The page is
// built by engine/report (run_results.hpp, runResultsHtml) and the figures by app/report, the
// same code as the pipeline report's.

#include <QWidget>
#include <memory>

#include "engine/project/project.hpp"

class QLabel;
class QTemporaryDir;
class QTextBrowser;

namespace adit::studio {

class ResultsPage : public QWidget {
  Q_OBJECT
 public:
  explicit ResultsPage(QWidget* parent = nullptr);
  ~ResultsPage() override;

  /// A project's run. False (and a sentence on the page) when the step writes no results.
  bool showRun(const project::RunRecord& run, const project::Project& project);
  /// A plain output folder (`adit localize --out DIR`), by the result files in it.
  bool showFolder(const QString& folder);
  /// A Markdown report (localize.md, eval.md, ...).
  bool showMarkdown(const QString& path);
  /// Empties the page (a project closed).
  void clear();

  QTextBrowser* browser() const { return browser_; }
  /// How many warnings the shown run has, and how many of them are failures.
  int warnings() const { return warnings_; }
  int failures() const { return failures_; }

 private:
  bool show(const std::string& step, const std::string& folder, const project::RunRecord* run,
            const project::Project* project, const QString& title);
  QLabel* empty_;
  QTextBrowser* browser_;
  std::unique_ptr<QTemporaryDir> figures_;  // this page's figures, removed with the next page
  int warnings_ = 0, failures_ = 0;
};

}  // namespace adit::studio
