#include "app/report/write_report.hpp"

#include <filesystem>

#include "app/report/report_figures.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/report/report_data.hpp"
#include "engine/report/report_html.hpp"

namespace adit::report {
namespace fs = std::filesystem;

ReportFiles writeReport(const project::Project& project, const std::string& stateFile, std::string folder) {
  if (folder.empty()) folder = project.folder() + "/report";
  const nlohmann::json report = buildReport(project, stateFile);
  const std::string partial = folder + ".partial", previous = folder + ".previous";
  std::error_code ec;
  fs::remove_all(partial, ec);
  core::createFolder(partial);
  const FigureSet figures = drawReportFigures(report, partial);
  core::writeFileAtomic(partial + "/report.json", report.dump(2) + "\n");
  core::writeFileAtomic(partial + "/index.html", renderReportHtml(report, figures.figures, figures.notes));
  fs::remove_all(previous, ec);
  if (fs::exists(folder, ec)) fs::rename(folder, previous, ec);
  if (ec) throw core::Error(folder, "", "could not be replaced: " + ec.message());
  fs::rename(partial, folder, ec);
  if (ec) throw core::Error(folder, "", "could not be written: " + ec.message());
  fs::remove_all(previous, ec);
  return {folder, folder + "/index.html", folder + "/report.json", figures.figures.size(), figures.notes};
}

}  // namespace adit::report
