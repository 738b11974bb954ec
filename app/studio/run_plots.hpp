#pragma once
// The plots of a run, from the files it wrote: localization standard deviation over time with
// its events and the paper's histograms (covariance.csv, events.json, localize.json), per-scan
// LIO time and matched points (scans.csv), the correction's per-correction jump and
// acceptance (corrections.json), trajectory error over time and distance (eval.json with
// per_pose, and its reference trajectory).

#include <QString>
#include <vector>

#include "widgets/plot_view.hpp"

namespace adit::studio {

struct RunPlots {
  std::vector<widgets::Plot> plots;
  QString note;  ///< what could not be plotted, and why ("" when all)
};

/// The plots of a run of `step` whose files are in `folder`. Never throws: a file that cannot
/// be read becomes the note.
RunPlots runPlots(const std::string& step, const QString& folder);

}  // namespace adit::studio
