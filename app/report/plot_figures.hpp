#pragma once
// The report's 2D figures with QCustomPlot (needs a QApplication): a grid map with
// trajectories and outlined regions, a time series with event marks, histograms, and
// grouped bars. Each writes one PNG and throws core::Error when it cannot.

#include <string>
#include <utility>
#include <vector>

#include "engine/core/grid_map.hpp"

namespace adit::report {

struct Polyline {
  std::string name;  ///< the legend's text ("" for none)
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
  bool closed = false;
};

/// The map (free white, unknown grey, occupied black; a large map is reduced so that every
/// wall stays at least a pixel wide) with the lines over it, axes in metres, 1:1.
void plotGridMap(const std::string& png, const core::GridMap& map, const std::vector<Polyline>& lines,
                 const std::string& title);

struct Series {
  std::string name;
  std::vector<double> x, y;
  bool right_axis = false;  ///< on the second y axis
};

struct Mark {
  double x = 0;
  std::string label;
  bool bad = false;  ///< drawn red (a delocalization), else orange
};

void plotTimeSeries(const std::string& png, const std::vector<Series>& series, const std::vector<Mark>& marks,
                    const std::string& xLabel, const std::string& yLabel, const std::string& y2Label,
                    const std::string& title);

struct Histogram {
  std::string quantity, unit;
  double bin_start = 0, bin_width = 1;
  std::vector<double> seconds;  ///< time in each bin [s]
};

/// The histograms side by side (2 per row), time [s] over each quantity.
void plotHistograms(const std::string& png, const std::vector<Histogram>& histograms, const std::string& title);

/// Grouped bars: one group per label, one bar per series value.
void plotGroupedBars(const std::string& png, const std::vector<std::string>& labels,
                     const std::vector<std::pair<std::string, std::vector<double>>>& series, const std::string& yLabel,
                     const std::string& title, double lineAt = -1, const std::string& lineLabel = "");

}  // namespace adit::report
