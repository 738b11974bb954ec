#pragma once
// The numbers of a pipeline run's report (report.json): what each task did and took, and
// for each step's run the figures that say how good its result is, read back from the files
// the run wrote (slam.json, eval.json, grid.json, mapcheck.json, localize.json and
// events.json, the correction's accuracy.json and corrections.json, the merge's diff.json),
// plus the project's map versions, reviews and bundles. The HTML page (report_html.hpp) and
// the figures show exactly these numbers.
//
// report.json: the report header, then
//   project {name, folder}, recipe {file, name, description}, started, finished, ok,
//   tasks [{id, what, status, run, output, message, seconds}], logs [{name, folder, simulated, seconds}],
//   slam [], eval [], grids [], mapchecks [], localization [], corrections [], merges [] (one per
//   task of that step: {task, run, folder, ...its numbers}), maps [{id, kind, versions [...]}],
//   reviews [...], bundles [...], warnings [sentences: a result file that could not be read].

#include <nlohmann/json.hpp>
#include <string>

#include "engine/project/project.hpp"

namespace adit::report {

constexpr const char* kReportFormat = "adit-pipeline-report";
constexpr int kReportFormatVersion = 1;

/// The report of the pipeline state file `stateFile` (engine/pipeline) in `project`.
/// Throws core::Error when the state file cannot be read; a step's result file that cannot
/// be read becomes a warning in the report.
nlohmann::json buildReport(const project::Project& project, const std::string& stateFile);

}  // namespace adit::report
