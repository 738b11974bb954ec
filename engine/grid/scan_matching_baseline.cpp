#include "engine/grid/scan_matching_baseline.hpp"

#include <cmath>
#include <map>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/grid/correlative_matcher.hpp"
#include "engine/grid/occupancy_mapper.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/grid/scan_rays.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/log_topics.hpp"

namespace adit::grid {
namespace {

struct LastScan {
  core::LaserScan2D scan;
  core::Pose2 odom0, odom1;  // odometry at the first and last beam
  bool valid = false;
};

// End points of a scan in the body frame at time `at` (odometry pose odomAt).
void bodyPoints(const LastScan& s, const core::Pose2& mount, const core::Pose2& odomAt, const MappingParams& mp,
                int stride, std::vector<Eigen::Vector2d>& out) {
  MappingParams q = mp;
  q.beam_stride = stride;
  std::vector<Ray> rays;
  BeamCounts c;
  scanRays(s.scan, core::between(odomAt, s.odom0) * mount, core::between(odomAt, s.odom1) * mount, q, rays, c);
  for (const Ray& r : rays)
    if (r.hit) out.push_back(r.end);
}

}  // namespace

ScanMatchingResult runScanMatching(const io::LogReader& log, const std::vector<std::string>& laserTopics,
                                   const MappingParams& mapping, const MatchingParams& p, core::Progress& progress) {
  ScanMatchingResult out;
  out.odom_topic = io::requireTopic(log, p.odom_topic, io::MessageKind::Odometry, "wheel odometry (nav_msgs/Odometry)");
  io::OdometryReadOptions flat;
  flat.flatten = true;
  flat.min_poses = 2;
  io::OdometryTrack track = io::readOdometryTopic(log, out.odom_topic, flat);
  out.body_frame = track.child_frame;
  const core::Trajectory odom = std::move(track.trajectory);
  std::map<std::string, core::Pose2> mounts = io::laserMounts(log, laserTopics, out.body_frame);

  OccupancyMapper map(mapping);
  std::map<std::string, LastScan> last;
  std::vector<std::pair<core::Stamp, core::Pose2>> corrections;  // map <- odom at each match
  core::Pose2 correction;                                        // identity: the map frame starts as odom
  core::Pose2 lastOdom;
  bool started = false;
  double scoreSum = 0;
  io::LogStream stream = log.stream(laserTopics);
  progress.begin("2D scan matching", static_cast<std::int64_t>(stream.total()), "scans");
  std::vector<Eigen::Vector2d> pts;
  std::vector<Ray> rays;
  while (auto r = stream.next()) {
    progress.advance();
    progress.throwIfCancelled();
    LastScan s;
    s.scan = std::get<core::LaserScan2D>(r->message);
    const auto o0 = odom.at(s.scan.stamp), o1 = odom.at(scanEnd(s.scan));
    if (!o0 || !o1) continue;
    s.odom0 = core::toPose2(*o0), s.odom1 = core::toPose2(*o1), s.valid = true;
    last[r->topic] = s;
    const core::Pose2 d = core::between(lastOdom, s.odom0);
    const double rad = core::deg2rad(p.update_angle_deg);
    if (started && std::hypot(d.x, d.y) < p.update_distance && std::abs(d.yaw) < rad) continue;
    // Points of the newest scan of every laser, in the body frame now.
    pts.clear();
    for (const auto& [topic, ls] : last)
      if (ls.valid && std::abs((ls.scan.stamp - s.scan.stamp).seconds()) < 0.2)
        bodyPoints(ls, mounts[topic], s.odom0, mapping, p.beam_stride, pts);
    const core::Pose2 predicted = correction * s.odom0;
    core::Pose2 pose = predicted;
    if (started) {
      const MatchResult m = matchScan(map, pts, predicted, p);
      if (m.matched) {
        pose = m.pose;
        ++out.matches;
        scoreSum += m.score;
      } else {
        ++out.unmatched;
      }
    }
    correction = pose * s.odom0.inverse();
    corrections.emplace_back(s.scan.stamp, correction);
    for (const auto& [topic, ls] : last) {
      if (!ls.valid || std::abs((ls.scan.stamp - s.scan.stamp).seconds()) >= 0.2) continue;
      rays.clear();
      BeamCounts c;
      scanRays(ls.scan, correction * ls.odom0 * mounts[topic], correction * ls.odom1 * mounts[topic], mapping, rays, c);
      map.insert(rays);
    }
    lastOdom = s.odom0;
    started = true;
  }
  if (corrections.empty()) throw core::Error(log.path(), "", "no laser scan falls inside the odometry's time span");
  out.mean_score = out.matches ? scoreSum / static_cast<double>(out.matches) : 0.0;
  // The body trajectory: odometry with the corrections interpolated between matches.
  std::vector<core::StampedPose> body;
  std::size_t k = 0;
  for (const auto& sp : odom.poses()) {
    while (k + 1 < corrections.size() && corrections[k + 1].first <= sp.stamp) ++k;
    core::Pose2 c = corrections[k].second;
    if (k + 1 < corrections.size() && sp.stamp > corrections[k].first) {
      const auto& [ta, ca] = corrections[k];
      const auto& [tb, cb] = corrections[k + 1];
      const double f = (sp.stamp - ta).seconds() / (tb - ta).seconds();
      c = core::Pose2(ca.x + f * (cb.x - ca.x), ca.y + f * (cb.y - ca.y),
                      ca.yaw + f * core::wrapAngle(cb.yaw - ca.yaw));
    }
    body.push_back({sp.stamp, core::toPose3(c * core::toPose2(sp.pose))});
  }
  out.body = core::Trajectory(std::move(body));
  progress.finish();
  return out;
}

}  // namespace adit::grid
