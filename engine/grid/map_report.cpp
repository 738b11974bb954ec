#include "engine/grid/map_report.hpp"
#include "engine/core/report_header.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/markdown_table.hpp"
#include "engine/grid/map_render.hpp"

namespace adit::grid {

std::string mapCheckJson(const MapCheckReport& r) {
  const MapMetrics& m = r.metrics;
  nlohmann::json j = core::reportHeader("adit-mapcheck", 1);
  j["map"] = r.map_name;
  j["truth"] = r.truth_name;
  j["params"] = {{"region", r.params.region},
                 {"tolerance_cells", r.params.tolerance},
                 {"double_wall_min", r.params.double_wall_min},
                 {"double_wall_max", r.params.double_wall_max},
                 {"double_wall_length", r.params.double_wall_length},
                 {"parallel_tolerance", r.params.parallel_tolerance}};
  j["resolution"] = m.resolution;
  j["cells"] = {{"map_occupied", m.map_occupied}, {"map_free", m.map_free}, {"truth_walls_in_region", m.truth_walls}};
  j["precision"] = m.precision;
  j["recall"] = m.recall;
  j["wall_distance"] = {{"mean", m.wall_mean},
                        {"p95", m.wall_p95},
                        {"max", m.wall_max},
                        {"mean_cells", m.wall_mean / m.resolution},
                        {"p95_cells", m.wall_p95 / m.resolution}};
  nlohmann::json dw = nlohmann::json::array();
  for (const auto& w : m.double_walls)
    dw.push_back({{"box", {w.x_min, w.y_min, w.x_max, w.y_max}}, {"length", w.length}, {"offset", w.offset}});
  j["double_walls"] = {{"count", m.double_walls.size()}, {"length", m.double_wall_length}, {"segments", dw}};
  j["omega"] = {{"value", m.omega}, {"agree", m.agree}, {"disagree", m.disagree}};
  return j.dump(2) + "\n";
}

std::string mapCheckMarkdown(const MapCheckReport& r) {
  const MapMetrics& m = r.metrics;
  core::MarkdownTable t({{"metric"}, {"value", core::MarkdownTable::Right}});
  t.row({"occupied-cell precision", fmt::format("{:.4f}", m.precision)})
      .row({"occupied-cell recall", fmt::format("{:.4f}", m.recall)})
      .row({"wall distance mean", fmt::format("{:.4f} m ({:.2f} cells)", m.wall_mean, m.wall_mean / m.resolution)})
      .row({"wall distance p95", fmt::format("{:.4f} m ({:.2f} cells)", m.wall_p95, m.wall_p95 / m.resolution)})
      .row({"wall distance max", fmt::format("{:.3f} m", m.wall_max)})
      .row({"double walls", fmt::format("{} ({:.1f} m)", m.double_walls.size(), m.double_wall_length)})
      .row({"Birk-Carpin omega", fmt::format("{:.4f} ({} agree, {} disagree)", m.omega, m.agree, m.disagree)});
  return fmt::format(
             "# Map check\n\n* map: `{}`\n* truth: `{}`\n* region: {} (truth walls evaluated: {}), tolerance {} "
             "cell(s), resolution {:.3f} m\n\n",
             r.map_name, r.truth_name, m.region, m.truth_walls, r.params.tolerance, m.resolution) +
         t.str();
}

std::string mapCheckSummary(const MapCheckReport& r) {
  const MapMetrics& m = r.metrics;
  return fmt::format(
      "precision {:.3f}, recall {:.3f} (1 cell)\nwall distance mean {:.3f} m, p95 {:.3f} m\n"
      "double walls {} ({:.1f} m)\nomega {:.4f}\n",
      m.precision, m.recall, m.wall_mean, m.wall_p95, m.double_walls.size(), m.double_wall_length, m.omega);
}

void writeMapCheck(const std::string& dir, const MapCheckReport& r, const core::GridMap& map,
                   const core::GridMap& truth) {
  core::createFolder(dir);
  core::writeFileAtomic(dir + "/mapcheck.json", mapCheckJson(r));
  core::writeFileAtomic(dir + "/mapcheck.md", mapCheckMarkdown(r));
  renderComparison(dir + "/comparison.png", map, truth);
}

}  // namespace adit::grid
