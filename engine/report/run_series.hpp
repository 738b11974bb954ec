#pragma once
// The time series a run writes as CSV (a localize run's covariance.csv, a SLAM run's
// scans.csv) read back by name, and a localize run's uncertainty over time with its events,
// as the report's figures and the studio's Plots tab both draw them.

#include <functional>
#include <string>
#include <vector>

namespace adit::report {

/// The named columns of a CSV result file with a header row (a cell that is missing or not a
/// number reads as NaN). Throws core::Error naming the file for a file that cannot be read or
/// a column it lacks.
std::vector<std::vector<double>> readCsvColumns(const std::string& path, const std::vector<std::string>& names);

/// One pass over such a file: `row` gets each data row's named cells, in the order of `names`
/// ("" for a missing cell). Throws as readCsvColumns.
void forEachCsvRow(const std::string& path, const std::vector<std::string>& names,
                   const std::function<void(const std::vector<std::string>&)>& row);
/// A cell as a number (NaN when it is not one).
double csvNumber(const std::string& cell);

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
/// The events.json of a localize run, with times since `firstScan` [s] (empty without the file).
std::vector<LocalizationSeries::Event> readLocalizationEvents(const std::string& folder, double firstScan);

}  // namespace adit::report
