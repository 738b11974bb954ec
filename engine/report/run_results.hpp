#pragma once
// The results of one step's run, read back from the files the run wrote (slam.json,
// eval.json, grid.json, mapcheck.json, localize.json + events.json, the correction's
// corrections.json + accuracy.json, the merge's diff.json): the numbers a person reads to
// judge it, and the warnings a run that "succeeded" can still carry (a delocalization, a
// re-seed after a look-alike place, rejected corrections, a refused merge). The pipeline
// report (report_data.hpp) holds one such item per task; the studio's results page shows one.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/project/project.hpp"

namespace adit::report {

struct Warning {
  std::string text;
  bool bad = false;  ///< a failure of the result (delocalized, refused), not only worth a look
};

struct RunResults {
  /// The report.json list the item belongs to: "slam", "eval", "grids", "mapchecks",
  /// "localization", "corrections", "merges"; "" for a step without result files.
  std::string section;
  /// {run, folder, <step>: numbers, ...} (report_data.hpp); numbers are null when unreadable.
  nlohmann::json item;
  std::vector<Warning> warnings;
  std::vector<std::string> read_problems;  ///< result files that could not be read, and why
};

/// The section a step's results go to ("" when it has none).
std::string resultsSection(const std::string& step);

/// The results in `folder` of a run of `step` (`run` and `project` when it is a project's
/// run: its inputs add what the files do not say, such as the map a check was of).
RunResults runResults(const std::string& step, const std::string& folder, const project::RunRecord* run = nullptr,
                      const project::Project* project = nullptr);

/// The step whose results a plain output folder holds (by the result files in it), "" if none.
std::string stepOfFolder(const std::string& folder);

}  // namespace adit::report
