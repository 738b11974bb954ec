#include "engine/lio/log_odometry.hpp"

#include <algorithm>
#include <deque>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/core/transform_tree.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/lio/plane_map.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::lio {
namespace {

// A standing start has moved once a pose is this far from the first: a filter at rest stays
// within a few millimetres.
constexpr double kMovedDistance = 0.02;  // [m]
// A vehicle still standing this long after the log began keeps its start as filtered, so the
// held scans stay bounded (600 at 10 Hz).
constexpr double kLongestStand = 60.0;  // [s]
// A moving start's first scans were deskewed with a velocity the filter did not know yet
// (0 +- odometry.moving_start_velocity_sigma): their points are bent by centimetres, and
// alone they ask for turns of a tenth of a degree or more. They are revised, but they do
// not vote.
constexpr double kUnknownVelocity = 1.0;  // [s]

Extrinsics extrinsicsOf(const io::LogReader& log, const OdometryParams& p, const std::string& lidarTopic,
                        const std::string& imuTopic) {
  Extrinsics e;
  e.lidar_frame = log.topic(lidarTopic)->frame_id;
  e.imu_frame = imuTopic.empty() ? e.lidar_frame : log.topic(imuTopic)->frame_id;
  const core::TransformTree tree = log.staticTransforms();
  const auto lookup = [&](const std::string& target, const std::string& source) {
    if (target == source) return core::Pose3::Identity();
    try {
      return tree.lookup(target, source);
    } catch (const core::Error& err) {
      throw core::Error(
          log.path(), "/tf_static",
          std::string(err.reason()) + " (give odometry.extrinsic / odometry.base_frame in the parameters)");
    }
  };
  if (p.extrinsic.size() == 6) {
    e.imu_lidar = core::makePose3(p.extrinsic[0], p.extrinsic[1], p.extrinsic[2], core::deg2rad(p.extrinsic[3]),
                                  core::deg2rad(p.extrinsic[4]), core::deg2rad(p.extrinsic[5]));
  } else if (!p.extrinsic.empty()) {
    throw core::Error("", "key 'odometry.extrinsic'", "expected 6 numbers x y z roll pitch yaw");
  } else {
    e.imu_lidar = lookup(e.imu_frame, e.lidar_frame);
  }
  e.base_frame = !p.base_frame.empty()          ? p.base_frame
                 : tree.hasFrame(e.lidar_frame) ? tree.rootOf(e.lidar_frame)
                                                : e.imu_frame;
  e.imu_base = lookup(e.imu_frame, e.base_frame);
  return e;
}

}  // namespace

LogOdometry::LogOdometry(const std::string& logPath, const OdometryParams& params)
    : params_(params), log_(std::make_unique<io::LogReader>(logPath)) {
  const io::LogReader& log = *log_;
  lidar_topic_ = io::chooseTopic(log, params.lidar_topic, io::MessageKind::PointCloud2, "sensor_msgs/PointCloud2");
  if (lidar_topic_.empty())
    throw core::Error(logPath, "", "has no sensor_msgs/PointCloud2 topic: nothing to run the odometry on");
  imu_topic_ =
      params.use_imu ? io::chooseTopic(log, params.imu_topic, io::MessageKind::Imu, "sensor_msgs/Imu") : std::string();
  if (params.use_imu && imu_topic_.empty())
    throw core::Error(logPath, "", "has no sensor_msgs/Imu topic; set odometry.use_imu: false for LiDAR-only odometry");
  if (params.use_imu) {
    const io::TopicInfo *l = log.topic(lidar_topic_), *i = log.topic(imu_topic_);
    if (i->last < l->first || l->last < i->first)
      throw core::Error(logPath, "",
                        "the IMU (" + imu_topic_ + ", " + core::formatSeconds(i->first, 3) + " - " +
                            core::formatSeconds(i->last, 3) + ") and the LiDAR (" + lidar_topic_ + ", " +
                            core::formatSeconds(l->first, 3) + " - " + core::formatSeconds(l->last, 3) +
                            ") do not overlap in time");
  }
  extrinsics_ = extrinsicsOf(log, params, lidar_topic_, imu_topic_);
  odometry_ = std::make_unique<Odometry>(params, extrinsics_.imu_lidar, extrinsics_.imu_base);
}

LogOdometry::~LogOdometry() = default;

std::size_t LogOdometry::scanCount() const { return log_->topic(lidar_topic_)->count; }

void LogOdometry::run(core::Progress& progress,
                      const std::function<void(const ScanResult&, const ScanPoints&)>& onScan) {
  Odometry& odo = *odometry_;
  std::vector<std::string> topics{lidar_topic_};
  if (!imu_topic_.empty()) topics.push_back(imu_topic_);
  io::LogStream stream = log_->stream(topics);
  struct PendingScan {
    core::LidarScan scan;
    core::Stamp end;  // computed once: the wait loop below checks it at every IMU sample
  };
  std::deque<PendingScan> pending;
  std::optional<core::Stamp> last;
  // The start's results, held until the filter has learnt the gyro bias after the motion began.
  std::vector<HeldScan> held;
  bool holding = params_.use_imu && params_.start_anchor > 0;
  std::optional<std::size_t> lastStill;  // the last held pose before the vehicle moved
  const auto release = [&](bool revise) {
    if (revise) reviseStart(held, *lastStill);
    for (const auto& h : held) onScan(h.first, h.second);
    held.clear();
    holding = false;
  };
  const auto handle = [&](const core::LidarScan& scan) {
    const auto r = odo.addScan(scan);
    progress.advance();
    progress.throwIfCancelled();
    if (!r || (last && !(*last < r->stamp))) return;
    last = r->stamp;
    if (!holding) {
      onScan(*r, odo.lastScan());
      return;
    }
    held.emplace_back(*r, odo.lastScan());
    if (!lastStill &&
        (!odo.staticStart() ||
         (r->base_pose.translation() - held.front().first.base_pose.translation()).norm() > kMovedDistance))
      lastStill = odo.staticStart() ? held.size() - 2 : 0;
    const double waited = (r->stamp - held[lastStill.value_or(0)].first.stamp).seconds();
    if (lastStill && waited >= std::max(params_.start_settle, params_.start_anchor))
      release(true);
    else if (!lastStill && waited >= kLongestStand)
      release(false);  // a long stand keeps its start as filtered, and the held scans stay bounded
  };
  while (auto rec = stream.next()) {
    if (const auto* imu = std::get_if<core::ImuSample>(&rec->message)) {
      odo.addImu(*imu);
    } else {
      core::LidarScan scan = std::get<core::LidarScan>(std::move(rec->message));
      const core::Stamp end = scanEndTime(scan);
      pending.push_back({std::move(scan), end});
    }
    // A scan waits until the IMU has passed its end (or there is no IMU).
    while (!pending.empty()) {
      const auto latest = odo.latestImu();
      if (params_.use_imu && (!latest || *latest < pending.front().end)) break;
      handle(pending.front().scan);
      pending.pop_front();
    }
  }
  for (const auto& s : pending) handle(s.scan);       // IMU ended first: propagate on the last sample
  if (!held.empty()) release(lastStill.has_value());  // the log ended before the filter settled
}

void LogOdometry::reviseStart(std::vector<HeldScan>& held, std::size_t lastStill) {
  const Odometry& odo = *odometry_;
  // The anchor: the last pose by start_anchor after the motion began.
  const std::size_t m = lastStill;
  std::size_t anchor = m;
  while (anchor + 1 < held.size() &&
         (held[anchor + 1].first.stamp - held[m].first.stamp).seconds() <= params_.start_anchor)
    ++anchor;
  if (anchor == 0) return;  // the log ended with the first pose
  // First the moving poses before the anchor, carried back from it through the gyro less the
  // bias learnt by now, and the standing ones turned with the last of them.
  std::vector<core::Stamp> stamps;
  for (std::size_t i = m; i < anchor; ++i) stamps.push_back(held[i].first.stamp);
  const std::vector<Eigen::Matrix3d> attitudes =
      odo.attitudesBefore(stamps, held[anchor].first.stamp, held[anchor].first.imu_pose.linear(), odo.state().bg);
  if (!attitudes.empty()) {
    const Eigen::Matrix3d withMotion = attitudes.front() * held[m].first.imu_pose.linear().transpose();
    for (std::size_t i = 0; i < anchor; ++i) {
      core::Pose3& T = held[i].first.imu_pose;
      T.linear() = i < m ? Eigen::Matrix3d(withMotion * T.linear()) : attitudes[i - m];
    }
  }
  // Then all of them turned as one rigid cloud against the map of the poses from the anchor
  // on, which the rest of the run agrees with: the anchor's single update and the gyro's noise
  // average out over the start's scans.
  // Only the map odometry.planes registers against is filled (registerTo ignores the other).
  const bool voxelPlanes = params_.planes == "voxel";
  VoxelMap map(params_.map_voxel, params_.map_point == "first");
  PlaneMap planes(params_.plane_voxel, params_.plane_max_points, params_.plane_max_thickness);
  for (std::size_t i = anchor; i < held.size(); ++i) {
    std::vector<Eigen::Vector3d> world;
    world.reserve(held[i].second.size());
    for (const auto& q : held[i].second) world.push_back(held[i].first.imu_pose * q);
    if (voxelPlanes)
      planes.insert(world);
    else
      map.insert(world);
  }
  const core::Pose3 reference = held[m].first.imu_pose;
  std::vector<Eigen::Vector3d> start;
  for (std::size_t i = 0; i < anchor; ++i) {
    if (!odo.staticStart() && (held[i].first.stamp - held[0].first.stamp).seconds() < kUnknownVelocity) continue;
    const core::Pose3 toReference = reference.inverse() * held[i].first.imu_pose;
    for (const auto& q : held[i].second) start.push_back(toReference * q);
  }
  UpdateReport report;
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  if (!start.empty()) {
    // Only the turn is kept: the positions are the filter's (centimetres), and a start of many
    // scans in a roadway with steel sets every metre can slide along it to the next set.
    const core::Pose3 registered = odo.registerTo(map, planes, start, reference, report);
    turn = registered.linear() * reference.linear().transpose();
  }
  for (std::size_t i = 0; i < anchor; ++i) {
    ScanResult& r = held[i].first;
    r.imu_pose.linear() = turn * r.imu_pose.linear();
    r.base_pose = r.imu_pose * extrinsics_.imu_base;
  }
  revision_.poses = anchor;
  revision_.still = m + (odo.staticStart() ? 1 : 0);
  revision_.matched = report.matched;
  revision_.turn_deg = core::rad2deg(Eigen::AngleAxisd(turn).angle());
}

}  // namespace adit::lio
