#pragma once
// The time series a run writes as CSV (a localize run's covariance.csv, a SLAM run's
// scans.csv) read back by name, and a localize run's uncertainty over time with its events,
// as the report's figures and the studio's Plots tab both draw them.

#include <string>
#include <vector>

namespace adit::report {

/// The named columns of a CSV result file with a header row (a cell that is missing or not a
/// number reads as NaN). Throws core::Error naming the file for a file that cannot be read or
/// a column it lacks.
std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names);

/// One text column of such a file, by name ("" for a missing cell).
std::vector<std::string> readCsvTextColumn(const std::string& path, const std::string& name);

/// A localize run's covariance.csv and events.json, with times since its first scan [s].
struct LocalizationSeries {
  std::vector<double> t, position_std_m, heading_std_deg, agreement;
  struct Event {
    double t = 0;
    std::string kind, reason;
  };
  std::vector<Event> events;  ///< empty when the run wrote no events.json
};

/// Throws core::Error naming the file that cannot be read.
LocalizationSeries readLocalizationSeries(const std::string& folder);

}  // namespace adit::report
