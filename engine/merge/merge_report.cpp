#include "engine/merge/merge_report.hpp"
#include "engine/core/report_header.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::merge {
namespace {

using nlohmann::json;

double r6(double v) { return std::round(v * 1e6) / 1e6; }

json poseJson(const core::Pose2& p) {
  return {{"x", r6(p.x)}, {"y", r6(p.y)}, {"yaw_deg", r6(p.yaw * core::kDegPerRad)}};
}

json mapJson(const std::string& name, const core::GridMap* m) {
  json j = {{"path", name}};
  if (m)
    j.update({{"width", m->width},
              {"height", m->height},
              {"resolution", m->resolution},
              {"origin", {r6(m->origin.x), r6(m->origin.y), r6(m->origin.yaw)}}});
  return j;
}

// A dashed polyline (closed): dashes `on` px long with `off` px gaps, the phase carried across corners.
void dashed(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour, int thickness, double on,
            double off) {
  double phase = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i], b = pts[(i + 1) % pts.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double t = 0;
    while (t < len) {
      const bool drawing = phase < on;
      const double step = std::min(len - t, drawing ? on - phase : on + off - phase);
      if (drawing) {
        const cv::Point2d p = a + (b - a) * (t / len), q = a + (b - a) * ((t + step) / len);
        cv::line(img, cv::Point(cvRound(p.x), cvRound(p.y)), cv::Point(cvRound(q.x), cvRound(q.y)), colour, thickness,
                 cv::LINE_AA);
      }
      t += step;
      phase += step;
      if (phase >= on + off - 1e-9) phase = 0;
    }
  }
}

}  // namespace

std::string mergeJson(const MergeReport& r) {
  const MergeResult& m = *r.result;
  const Alignment& al = m.alignment;
  json j = core::reportHeader("adit-merge-diff", 1);
  j["base"] = mapJson(r.base_name, r.base);
  j["update"] = mapJson(r.update_name, r.update);
  j["notes"] = m.notes;
  j["refused"] = m.refused;
  j["reason"] = m.reason;
  json levels = json::array();
  for (const auto& l : al.levels)
    levels.push_back({{"cell_m", l.cell}, {"correlation", r6(l.correlation)}, {"seconds", r6(l.seconds)}});
  j["alignment"] = {
      {"method", "ECC (Euclidean) on Gaussian-blurred wall images of the ground both maps know, coarse to fine"},
      {"initial", poseJson(al.initial)},
      {"transform", poseJson(al.a_from_b)},
      {"correlation", r6(al.correlation)},
      {"walls_b_on_a", r6(al.walls_b_on_a)},
      {"walls_a_on_b", r6(al.walls_a_on_b)},
      {"conditioning", r6(al.conditioning)},
      {"weak_direction_deg", r6(al.weak_direction_deg)},
      {"min_correlation", r.params.align.min_correlation},
      {"overlap", r6(al.overlap)},
      {"min_overlap", r.params.align.min_overlap},
      {"shift_from_initial_m", r6(al.shift)},
      {"turn_from_initial_deg", r6(al.turn_deg)},
      {"levels", levels},
      {"refused", al.refused},
      {"reason", al.reason},
      {"seconds", r6(al.seconds)}};
  j["version"] = {{"id", r.version}, {"parent", r.parent}};
  j["seconds"] = r6(m.seconds);
  if (!m.c.cells.empty() || m.refused) {
    json regions = json::array();
    for (const auto& g : m.diff.regions) {
      json poly = json::array();
      for (const auto& q : g.polygon) poly.push_back({r6(q.x()), r6(q.y())});
      regions.push_back(
          {{"polygon", poly},
           {"area_m2", r6(g.area)},
           {"bbox", {{"x_min", r6(g.x_min)}, {"y_min", r6(g.y_min)}, {"x_max", r6(g.x_max)}, {"y_max", r6(g.y_max)}}},
           {"cells", {{"new_free", g.new_free}, {"opened", g.opened}, {"new_walls", g.new_walls}}}});
    }
    j["diff"] = {
        {"regions", regions}, {"changed_area_m2", r6(m.diff.changed_area)}, {"changed_cells", m.diff.changed_cells}};
    j["overlap"] = {{"omega", r6(m.diff.overlap_omega)},
                    {"agree", m.diff.overlap_agree},
                    {"disagree", m.diff.overlap_disagree},
                    {"wall_omega", r6(m.diff.wall_omega)},
                    {"wall_agree", m.diff.wall_agree},
                    {"wall_disagree", m.diff.wall_disagree},
                    {"min_wall_omega", r.params.align.min_wall_omega},
                    {"wall_tolerance_cells", r.params.diff.wall_tolerance},
                    {"margin_m", r.params.diff.omega_margin}};
    j["clean"] = {{"closed_cells", m.clean.closed},
                  {"dropped_cells", m.clean.dropped},
                  {"dropped_components", m.clean.components_dropped},
                  {"close_size", r.params.clean.close_size},
                  {"min_component", r.params.clean.min_component}};
    j["merge"] = {{"observed_cells", m.merge.observed},
                  {"replaced_cells", m.merge.replaced},
                  {"added_cells", m.merge.added},
                  {"kept_cells", m.merge.kept},
                  {"kept_cells_differing_from_base", m.merge.kept_differing}};
    j["update_footprint"] = {{"x_min", r6(m.update_box[0])},
                             {"y_min", r6(m.update_box[1])},
                             {"x_max", r6(m.update_box[2])},
                             {"y_max", r6(m.update_box[3])}};
    j["output"] = {{"width", m.frame.width},
                   {"height", m.frame.height},
                   {"resolution", m.frame.resolution},
                   {"origin", {r6(m.frame.x0), r6(m.frame.y0), 0.0}}};
  }
  if (r.truth) {
    const auto& t = *r.truth;
    j["truth"] = {{"path", r.truth_name},
                  {"wall_distance", {{"mean", r6(t.wall_mean)}, {"p95", r6(t.wall_p95)}, {"max", r6(t.wall_max)}}},
                  {"wall_distance_mean_cells", r6(t.wall_mean / t.resolution)},
                  {"precision", r6(t.precision)},
                  {"recall", r6(t.recall)},
                  {"omega", r6(t.omega)},
                  {"double_wall_length_m", r6(t.double_wall_length)}};
  }
  return j.dump(2) + "\n";
}

std::string mergeSummary(const MergeReport& r) {
  const MergeResult& m = *r.result;
  const Alignment& al = m.alignment;
  std::string s = fmt::format(
      "alignment: x {:.3f} m, y {:.3f} m, yaw {:.3f} deg (moved {:.3f} m / {:.3f} deg from the initial guess), "
      "correlation {:.3f}, walls agreeing {:.0f}% (B on A) / {:.0f}% (A on B), {:.0f}% of B on ground A knows, "
      "{:.2f} s\n",
      al.a_from_b.x, al.a_from_b.y, al.a_from_b.yaw * core::kDegPerRad, al.shift, al.turn_deg, al.correlation,
      100 * al.walls_b_on_a, 100 * al.walls_a_on_b, 100 * al.overlap, al.seconds);
  for (const auto& n : m.notes) s += "note: " + n + "\n";
  if (m.refused && m.c.cells.empty()) return s + "refused: " + m.reason + "\n";
  s += fmt::format(
      "merged: {} change region(s), {:.1f} m^2 changed; on the overlap outside the change omega {:.4f}, "
      "wall omega {:.3f}; {} cells replaced, {} added, {} kept from the base\n",
      m.diff.regions.size(), m.diff.changed_area, m.diff.overlap_omega, m.diff.wall_omega, m.merge.replaced,
      m.merge.added, m.merge.kept);
  if (r.truth) {
    s += fmt::format("against the truth: wall distance mean {:.3f} m ({:.2f} cells), p95 {:.3f} m\n",
                     r.truth->wall_mean, r.truth->wall_mean / r.truth->resolution, r.truth->wall_p95);
  }
  if (!r.version.empty()) s += "new version " + r.version + " (parent " + r.parent + ")\n";
  return s;
}

void renderChanges(const std::string& pngPath, const MergeResult& r) {
  const core::GridMap& c = r.c;
  if (c.width <= 0) throw core::Error(pngPath, "", "nothing to render (the merge was refused)");
  const CellClassifier cls{CellParams{}};
  cv::Mat img(c.height, c.width, CV_8UC3);
  const bool haveB = r.b_on_frame.width == c.width && r.b_on_frame.height == c.height;
  for (int y = 0; y < c.height; ++y) {
    auto* row = img.ptr<cv::Vec3b>(c.height - 1 - y);
    for (int x = 0; x < c.width; ++x) {
      const CellState st = cls(c.at(x, y));
      cv::Vec3b px = st == CellState::Occupied ? cv::Vec3b(0, 0, 0)
                     : st == CellState::Free   ? cv::Vec3b(255, 255, 255)
                                               : cv::Vec3b(205, 205, 205);
      if (haveB && st == CellState::Free && cls(r.b_on_frame.at(x, y)) != CellState::Unknown)
        px = cv::Vec3b(255, 236, 214);  // BGR: light blue where the update observed
      row[x] = px;
    }
  }
  const int thick = std::max(2, std::min(c.width, c.height) / 400);
  for (const auto& g : r.diff.regions) {
    std::vector<cv::Point2d> pts;
    for (const auto& q : g.polygon)
      pts.emplace_back((q.x() - c.origin.x) / c.resolution, c.height - (q.y() - c.origin.y) / c.resolution);
    dashed(img, pts, cv::Scalar(0, 0, 230), thick, 6.0 * thick, 4.0 * thick);
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw core::Error(pngPath, "", "PNG encoding failed");
  core::writeFileAtomic(pngPath, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace adit::merge
