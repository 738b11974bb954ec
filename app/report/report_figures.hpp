#pragma once
// The report's figures, drawn with the project's libraries: QCustomPlot for the plots and the
// grid maps (axes in metres, legends), VTK offscreen for the 3D maps (top and side views
// coloured by height, with the trajectory). VTK needs an X display (Xvfb will do); without
// one the 3D views are left out and a note says so. Files are written next to index.html.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/report/report_html.hpp"

namespace adit::report {

struct FigureSet {
  std::vector<Figure> figures;
  std::vector<std::string> notes;  ///< figures that could not be drawn, and why
};

/// Draws every figure report.json (report_data.hpp) calls for into `dir` (which exists).
/// A figure whose data cannot be read becomes a note. Creates a QApplication (offscreen
/// platform) when the process has none.
FigureSet drawReportFigures(const nlohmann::json& report, const std::string& dir);

/// The figures of one report item (`section` as in report.json: "grids", "localization", ...;
/// the item with its "task"), without the 3D views when `views3d` is false.
FigureSet drawRunFigures(const std::string& section, const nlohmann::json& item, const std::string& dir,
                         bool views3d = true);

}  // namespace adit::report
