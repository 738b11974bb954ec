#pragma once
// A pipeline run's report folder: report.json (engine/report/report_data.hpp), the figures
// (report_figures.hpp) and index.html (engine/report/report_html.hpp). The folder is written
// beside the old one and then put in its place, so a reader never sees half a report.

#include <string>
#include <vector>

#include "engine/project/project.hpp"

namespace adit::report {

struct ReportFiles {
  std::string folder, html, json;
  std::size_t figures = 0;
  std::vector<std::string> notes;  ///< figures left out, and why
};

/// Writes the report of the pipeline state `stateFile` into `folder` (default
/// <project>/report). Throws core::Error when the state cannot be read or the folder written.
ReportFiles writeReport(const project::Project& project, const std::string& stateFile, std::string folder = "");

}  // namespace adit::report
