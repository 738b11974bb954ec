#include "engine/amcl/localize_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/angles.hpp"
#include "engine/core/markdown_table.hpp"
#include "engine/core/report_header.hpp"

namespace adit::amcl {
namespace {

std::string num(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

}  // namespace

nlohmann::json eventsJson(const LocalizeResult& r) {
  nlohmann::json j = core::reportHeader("adit-localize-events", 1);
  j["events"] = nlohmann::json::array();
  for (const auto& e : r.events)
    j["events"].push_back({{"time", core::formatSeconds(e.stamp, 6)},
                           {"t", (e.stamp - r.log_start).seconds()},
                           {"kind", e.kind},
                           {"reason", e.reason},
                           {"pose", {e.pose.x, e.pose.y, core::rad2deg(e.pose.yaw)}},
                           {"agreement", e.agreement},
                           {"std_xy", e.std_xy},
                           {"std_yaw_deg", core::rad2deg(e.std_yaw)}});
  return j;
}

nlohmann::json localizeJson(const LocalizeResult& r) {
  const LocalizeSummary& s = r.summary;
  nlohmann::json j = core::reportHeader("adit-localize", 1);
  j["inputs"] = {{"log", r.input.log},
                 {"map", r.input.map},
                 {"initial_pose", r.input.params.filter.initial_pose},
                 {"initial_pose_from", r.input.initial_pose_from},
                 {"truth", r.input.truth}};
  j["frames"] = {{"body", s.body_frame}, {"odometry_topic", s.odom_topic}};
  j["tilt"] = {{"beams", s.tilt}, {"updates_taken_flat", s.updates_flat}};
  j["counts"] = {{"scans", s.scans},
                 {"steps", s.steps},
                 {"filter_updates", r.counts.updates},
                 {"resamples", r.counts.resamples},
                 {"relocalization_searches", r.counts.relocalizations},
                 {"random_particles", r.counts.random_particles},
                 {"updates_across_odometry_gaps", r.counts.gap_updates},
                 {"scans_without_valid_beams", s.empty_scans},
                 {"scans_outside_odometry", s.scans_outside_odometry},
                 {"odometry_gaps", s.odometry_gaps}};
  j["timing"] = {{"update_ms_median", s.update_ms_median},
                 {"update_ms_p95", s.update_ms_p95},
                 {"replay_s", s.replay_s},
                 {"log_s", s.log_s}};
  j["events"] = {{"total", s.events}, {"delocalized", s.delocalizations}, {"recovered", s.recoveries}};
  j["wall_clearance"] = {{"threshold_m", r.input.params.stats.clearance_threshold},
                         {"share_of_time_above", s.clearance_share_above}};
  j["histograms"] = nlohmann::json::array();
  for (const auto& h : r.histograms) j["histograms"].push_back(h.toJson());
  if (r.accuracy.available) j["accuracy"] = r.accuracy.toJson();
  if (!s.warning.empty()) j["warning"] = s.warning;
  return j;
}

std::string localizeMarkdown(const LocalizeResult& r) {
  const LocalizeSummary& s = r.summary;
  std::ostringstream m;
  m << "# Localization\n\n";
  m << "- log: `" << r.input.log << "`\n- map: `" << r.input.map << "`\n";
  m << "- body: `" << s.body_frame << "` (odometry `" << s.odom_topic << "`)\n";
  m << "- beams' tilt: " << s.tilt;
  if (s.updates_flat > 0) m << " (" << s.updates_flat << " updates outside the IMU's time taken flat)";
  m << "\n";
  m << "- " << s.scans << " scans, " << r.counts.updates << " filter updates, median " << num(s.update_ms_median, 3)
    << " ms (p95 " << num(s.update_ms_p95, 3) << " ms); replay " << num(s.replay_s, 1) << " s for " << num(s.log_s, 1)
    << " s of log\n";
  m << "- skipped: " << s.empty_scans << " scans without valid beams, " << s.scans_outside_odometry
    << " outside the odometry; " << s.odometry_gaps << " odometry gaps\n";
  m << "- wall clearance above " << num(r.input.params.stats.clearance_threshold, 2)
    << " m: " << num(100 * s.clearance_share_above, 1) << " % of the time\n";
  if (!s.warning.empty()) m << "\n**Warning:** " << s.warning << "\n";
  if (r.accuracy.available) {
    const LocalizeAccuracy& a = r.accuracy;
    core::MarkdownTable t({{"poses"},
                           {"position RMSE"},
                           {"p95"},
                           {"max"},
                           {"heading RMSE"},
                           {"while localized: position / heading RMSE"},
                           {"longest error > " + num(a.lost_threshold, 1) + " m"}});
    t.row({std::to_string(a.poses), num(a.position_rmse, 4) + " m", num(a.position_p95, 4) + " m",
           num(a.position_max, 3) + " m", num(a.heading_rmse_deg, 3) + " deg",
           num(a.tracking_position_rmse, 4) + " m / " + num(a.tracking_heading_rmse_deg, 3) + " deg",
           num(a.longest_episode, 2) + " s"});
    m << "\n## Accuracy against `" << a.truth << "`\n\n" << t.str();
  }
  m << "\n## Events\n\n";
  if (r.events.empty())
    m << "none\n";
  else {
    core::MarkdownTable t({{"t [s]"}, {"event"}, {"reason"}});
    for (const auto& e : r.events) t.row({num((e.stamp - r.log_start).seconds(), 2), e.kind, e.reason});
    m << t.str();
  }
  for (const auto& h : r.histograms) {
    core::MarkdownTable t({{"bin"}, {"s"}});
    for (std::size_t i = 0; i < h.seconds.size(); ++i)
      if (h.seconds[i] > 0)
        t.row({num(h.lo + h.width * static_cast<double>(i), 2) + " - " +
                   num(h.lo + h.width * static_cast<double>(i + 1), 2),
               num(h.seconds[i], 1)});
    if (h.above > 0) t.row({"above", num(h.above, 1)});
    m << "\n## " << h.quantity << " [" << h.unit << "] (seconds per bin)\n\n" << t.str();
  }
  return m.str();
}

}  // namespace adit::amcl
