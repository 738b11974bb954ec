#include "engine/amcl/beam_tilt.hpp"

#include <cmath>

#include "engine/amcl/tilt_filter.hpp"
#include "engine/core/error.hpp"
#include "engine/core/transform_tree.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/io/bag_reader.hpp"

namespace adit::amcl {
namespace {

constexpr double kSamplePeriod = 0.02;    // [s] of the tilt track (the lasers scan at 25-50 Hz)
constexpr double kSpeedHalfWindow = 0.1;  // [s] central differences of the odometry

// Forward speed of the odometry body at t [m/s] (central difference along its heading).
std::optional<double> forwardSpeed(const core::Trajectory& odom, core::Stamp t) {
  const core::Duration h = core::Duration::fromSeconds(kSpeedHalfWindow);
  const auto a = odom.at(t - h), b = odom.at(t + h), c = odom.at(t);
  if (!a || !b || !c) return std::nullopt;
  const double yaw = core::yawOf(*c);
  const Eigen::Vector3d d = b->translation() - a->translation();
  return (d.x() * std::cos(yaw) + d.y() * std::sin(yaw)) / (2 * kSpeedHalfWindow);
}

}  // namespace

BeamTilt::~BeamTilt() = default;

std::unique_ptr<BeamTilt> BeamTilt::make(const io::LogReader& log, const TiltParams& p, const std::string& odomBody,
                                         const core::Trajectory& odometry, const std::vector<std::string>& lasers,
                                         std::string& whyNot, core::Progress& progress) {
  whyNot.clear();
  if (p.mode == "none") {
    whyNot = "tilt.mode none";
    return nullptr;
  }
  const bool required = p.mode == "imu";
  const auto refuse = [&](const std::string& why) -> std::unique_ptr<BeamTilt> {
    if (required) throw core::Error(log.path(), "tilt.mode imu", why);
    whyNot = why;
    return nullptr;
  };
  std::string topic = p.imu_topic;
  if (topic.empty()) {
    const auto imus = log.topicsOfKind(io::MessageKind::Imu);
    if (imus.empty()) return refuse("the log has no sensor_msgs/Imu topic");
    if (imus.size() > 1 && required)
      throw core::Error(log.path(), "tilt.mode imu", "the log has several Imu topics: name one in tilt.imu_topic");
    topic = imus.front();
  }
  const io::TopicInfo* info = log.topic(topic);
  if (!info) return refuse("no topic '" + topic + "' in the log");
  if (info->kind != io::MessageKind::Imu) return refuse("topic '" + topic + "' is not sensor_msgs/Imu");
  const core::TransformTree tree = log.staticTransforms();
  const std::string& imuFrame = info->frame_id;
  if (!tree.hasFrame(imuFrame)) return refuse("no static transform for the IMU frame '" + imuFrame + "'");
  if (!tree.hasFrame(odomBody)) return refuse("no static transform for the odometry frame '" + odomBody + "'");

  std::unique_ptr<BeamTilt> bt(new BeamTilt);
  bt->imu_topic_ = topic;
  bt->imu_body_ = tree.rootOf(imuFrame);
  for (const std::string& l : lasers) bt->mounts_[l] = tree.lookup(odomBody, log.topic(l)->frame_id);
  bt->laser_frame_ = log.topic(lasers.front())->frame_id;
  bt->laser_mount_inverse_ = bt->mounts_.at(lasers.front()).inverse();

  // The IMU body's tilt over the log.
  const Eigen::Matrix3d bodyFromImu = tree.lookup(bt->imu_body_, imuFrame).linear();
  TiltFilter filter(p, bodyFromImu);
  std::vector<core::StampedPose> track;
  std::optional<core::Stamp> next;
  Eigen::Vector3d motion = Eigen::Vector3d::Zero();  // the vehicle's own acceleration, renewed every sample period
  io::LogStream s = log.stream({topic});
  progress.begin("reading the IMU for the beams' tilt", static_cast<std::int64_t>(s.total()), "samples");
  while (auto r = s.next()) {
    progress.advance();
    progress.throwIfCancelled();
    const auto& m = std::get<core::ImuSample>(r->message);
    const bool due = !next || m.stamp >= *next;
    if (due) {
      motion.setZero();
      const core::Duration h = core::Duration::fromSeconds(kSpeedHalfWindow);
      const auto v = forwardSpeed(odometry, m.stamp), v0 = forwardSpeed(odometry, m.stamp - h),
                 v1 = forwardSpeed(odometry, m.stamp + h);
      if (v && v0 && v1) {
        const double yawRate = (bodyFromImu * (m.angular_velocity - filter.gyroBias())).z();
        // Along the floor, and the turn's centripetal part.
        motion = Eigen::Vector3d((*v1 - *v0) / (2 * kSpeedHalfWindow), *v * yawRate, 0.0);
      }
    }
    filter.add(m, motion);
    if (!due || !filter.started()) continue;
    core::Pose3 T = core::Pose3::Identity();
    T.linear() = filter.tilt();
    track.push_back({m.stamp, T});
    next = m.stamp + core::Duration::fromSeconds(kSamplePeriod);
  }
  if (track.size() < 2) return refuse("the Imu topic '" + topic + "' has fewer than two samples");
  grid::PoseChainParams cp;
  cp.max_gap = 0.5;
  try {
    bt->chain_ = std::make_unique<grid::PoseChain>(log, core::Trajectory(std::move(track)), bt->imu_body_,
                                                   std::vector<std::string>{lasers.front()}, cp);
  } catch (const core::Error& e) {  // the IMU's body does not reach the lasers' (no joint state)
    if (required) throw;
    whyNot = e.what();
    return nullptr;
  }
  return bt;
}

std::optional<Eigen::Matrix3d> BeamTilt::bodyTilt(core::Stamp t) const {
  const auto laser = chain_->laserPose3(laser_frame_, t);  // level frame of the IMU's body <- laser
  if (!laser) return std::nullopt;
  return withoutYaw((*laser * laser_mount_inverse_).linear());
}

}  // namespace adit::amcl
