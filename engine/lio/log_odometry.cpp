#include "engine/lio/log_odometry.hpp"

#include <algorithm>
#include <deque>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/core/transform_tree.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/log_topics.hpp"

namespace adit::lio {
namespace {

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
  // A moving start's first results, held until the filter has learnt the gyro bias.
  std::vector<std::pair<ScanResult, ScanPoints>> held;
  bool holding = params_.use_imu && params_.moving_start_anchor > 0;
  const auto release = [&] {
    // The anchor: the last pose by moving_start_anchor, whose map already holds a few scans.
    const core::Stamp first = held.front().first.stamp;
    std::size_t anchor = 0;
    while (anchor + 1 < held.size() && (held[anchor + 1].first.stamp - first).seconds() <= params_.moving_start_anchor)
      ++anchor;
    std::vector<core::Stamp> stamps;
    for (std::size_t i = 0; i < anchor; ++i) stamps.push_back(held[i].first.stamp);
    const ScanResult& a = held[anchor].first;
    const std::vector<Eigen::Matrix3d> attitudes =
        odo.attitudesBefore(stamps, a.stamp, a.imu_pose.linear(), odo.state().bg);
    for (std::size_t i = 0; i < attitudes.size(); ++i) {
      ScanResult& r = held[i].first;
      r.imu_pose.linear() = attitudes[i];
      r.base_pose = r.imu_pose * extrinsics_.imu_base;
      ++settled_poses_;
    }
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
    if (holding && !odo.staticStart()) {
      held.emplace_back(*r, odo.lastScan());
      if ((r->stamp - held.front().first.stamp).seconds() >=
          std::max(params_.moving_start_settle, params_.moving_start_anchor))
        release();
      return;
    }
    holding = false;
    onScan(*r, odo.lastScan());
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
  for (const auto& s : pending) handle(s.scan);  // IMU ended first: propagate on the last sample
  if (!held.empty()) release();                  // the log ended before the filter settled
}

}  // namespace adit::lio
