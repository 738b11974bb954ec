#pragma once
// The report's HTML page: report.json's numbers laid out as sections of tables and figures,
// rendered from a mustache template (engine/report/report.html.mustache, built into the
// program) with mstch. The page is self-contained: its figures are PNG files next to it,
// nothing is fetched from a network.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace adit::report {

/// A figure file next to index.html and what it shows. `key` places it: "slam:TASK",
/// "grid:TASK", "localize:TASK", "correct:TASK", "merge:TASK".
struct Figure {
  std::string key;
  std::string file;  ///< relative to the report folder
  std::string caption;
};

/// The page's data as the template reads it (sections, tables, figures), from report.json.
nlohmann::json reportView(const nlohmann::json& report, const std::vector<Figure>& figures,
                          const std::vector<std::string>& figureNotes);

/// The HTML page.
std::string renderReportHtml(const nlohmann::json& report, const std::vector<Figure>& figures,
                             const std::vector<std::string>& figureNotes = {});

struct RunResults;

/// One run's results page (the studio's Results tab): its warnings first, then the same
/// tables as the pipeline report's, and the figures given (keyed by the item's "task", as
/// the pipeline report's are; `width` in pixels).
std::string runResultsHtml(const RunResults& results, const std::string& title, const std::string& subtitle,
                           const std::vector<Figure>& figures, int figureWidth = 640);

}  // namespace adit::report
