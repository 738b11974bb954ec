#include "engine/amcl/localize_stats.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/core/angles.hpp"
#include "engine/core/percentile.hpp"

namespace adit::amcl {

Histogram::Histogram(std::string q, std::string u, double lo_, double width_, int bins)
    : quantity(std::move(q)), unit(std::move(u)), lo(lo_), width(width_), seconds(static_cast<std::size_t>(bins), 0) {}

void Histogram::add(double value, double dt) {
  if (!std::isfinite(value) || !(dt > 0)) return;
  const auto i = static_cast<long>(std::floor((value - lo) / width));
  if (i >= static_cast<long>(seconds.size()))
    above += dt;
  else
    seconds[static_cast<std::size_t>(std::max(0L, i))] += dt;
}

double Histogram::total() const {
  double t = above;
  for (double s : seconds) t += s;
  return t;
}

double Histogram::shareAbove(double v) const {
  const double t = total();
  if (!(t > 0)) return 0;
  double s = above;
  for (std::size_t i = 0; i < seconds.size(); ++i) {
    const double a = lo + width * static_cast<double>(i), b = a + width;
    if (a >= v)
      s += seconds[i];
    else if (b > v)
      s += seconds[i] * (b - v) / width;
  }
  return s / t;
}

nlohmann::json Histogram::toJson() const {
  nlohmann::json j;
  j["quantity"] = quantity, j["unit"] = unit, j["bin_start"] = lo, j["bin_width"] = width;
  j["seconds"] = seconds, j["seconds_above"] = above;
  return j;
}

nlohmann::json LocalizeAccuracy::toJson() const {
  nlohmann::json j;
  j["truth"] = truth, j["poses"] = poses;
  j["position_rmse_m"] = position_rmse, j["position_p95_m"] = position_p95, j["position_max_m"] = position_max;
  j["heading_rmse_deg"] = heading_rmse_deg;
  j["tracking_position_rmse_m"] = tracking_position_rmse, j["tracking_heading_rmse_deg"] = tracking_heading_rmse_deg;
  j["lost_threshold_m"] = lost_threshold, j["longest_episode_s"] = longest_episode;
  j["episodes"] = nlohmann::json::array();
  for (const auto& e : episodes) j["episodes"].push_back({{"start_s", e.start}, {"end_s", e.end}, {"peak_m", e.peak}});
  return j;
}

LocalizeAccuracy measureAccuracy(const std::vector<core::StampedPose>& poses, const core::Trajectory& truth,
                                 core::Stamp logStart, double lostThreshold) {
  LocalizeAccuracy r;
  r.available = true;
  r.lost_threshold = lostThreshold;
  std::vector<double> errs;
  double se = 0, sh = 0, seIn = 0, shIn = 0;
  std::size_t nIn = 0;
  bool inEpisode = false;
  for (const auto& sp : poses) {
    const auto t = truth.at(sp.stamp);
    if (!t) continue;
    const core::Pose2 a = core::toPose2(sp.pose), b = core::toPose2(*t);
    const double e = std::hypot(a.x - b.x, a.y - b.y), h = core::wrapAngle(a.yaw - b.yaw);
    errs.push_back(e);
    se += e * e, sh += h * h;
    const double ts = (sp.stamp - logStart).seconds();
    if (e > lostThreshold) {
      if (!inEpisode) r.episodes.push_back({ts, ts, e});
      inEpisode = true;
      r.episodes.back().end = ts;
      r.episodes.back().peak = std::max(r.episodes.back().peak, e);
    } else {
      inEpisode = false;
      seIn += e * e, shIn += h * h, ++nIn;
    }
  }
  r.poses = errs.size();
  if (errs.empty()) return r;
  const double n = static_cast<double>(errs.size());
  r.position_rmse = std::sqrt(se / n), r.heading_rmse_deg = core::rad2deg(std::sqrt(sh / n));
  if (nIn > 0) {
    r.tracking_position_rmse = std::sqrt(seIn / static_cast<double>(nIn));
    r.tracking_heading_rmse_deg = core::rad2deg(std::sqrt(shIn / static_cast<double>(nIn)));
  }
  r.position_max = *std::max_element(errs.begin(), errs.end());
  r.position_p95 = core::percentile(errs, 0.95);
  for (const auto& e : r.episodes) r.longest_episode = std::max(r.longest_episode, e.end - e.start);
  return r;
}

double wallClearance(const std::vector<Eigen::Vector2d>& bodyPoints, double xMin, double xMax, double halfWidth) {
  double best = -1;
  for (const auto& q : bodyPoints) {
    if (q.x() < xMin || q.x() > xMax) continue;
    const double gap = std::abs(q.y()) - halfWidth;
    if (gap < 0) continue;
    if (best < 0 || gap < best) best = gap;
  }
  return best;
}

}  // namespace adit::amcl
