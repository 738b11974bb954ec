// drawReportFigures for a build without the GUI libraries (ADIT_BUILD_GUI=OFF): the report
// has its tables and says why the figures are missing.
#include "app/report/report_figures.hpp"

namespace adit::report {

FigureSet drawReportFigures(const nlohmann::json&, const std::string&) {
  return {{}, {"figures were not drawn: this adit was built without Qt, QCustomPlot and VTK (ADIT_BUILD_GUI=OFF)"}};
}

FigureSet drawRunFigures(const std::string&, const nlohmann::json&, const std::string&, bool) {
  return {{}, {"figures were not drawn: this adit was built without Qt, QCustomPlot and VTK (ADIT_BUILD_GUI=OFF)"}};
}

}  // namespace adit::report
