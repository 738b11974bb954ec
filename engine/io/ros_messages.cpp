#include "engine/io/ros_messages.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/error.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io::detail {
namespace {

core::Error bad(const std::string& reason) { return core::Error("", "", reason); }

Eigen::Quaterniond fromRos(const geometry_msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
Eigen::Vector3d fromRos(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Vector3d fromRos(const geometry_msgs::Point& v) { return {v.x, v.y, v.z}; }

geometry_msgs::Quaternion toRosQ(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion out;
  out.w = q.w();
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  return out;
}
geometry_msgs::Vector3 toRosV(const Eigen::Vector3d& v) {
  geometry_msgs::Vector3 out;
  out.x = v.x();
  out.y = v.y();
  out.z = v.z();
  return out;
}

/// A unit quaternion from a message; a zero or non-finite one is an error.
Eigen::Quaterniond unitQuaternion(const geometry_msgs::Quaternion& q, const char* what) {
  Eigen::Quaterniond e = fromRos(q);
  const double n = e.norm();
  if (!std::isfinite(n) || n < 1e-6) throw bad(std::string(what) + " has an invalid quaternion");
  return e.normalized();
}

core::Pose3 poseFromRos(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  core::Pose3 pose = core::Pose3::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = t;
  return pose;
}

Eigen::Matrix<double, 6, 6> covFromRos(const boost::array<double, 36>& c) {
  Eigen::Matrix<double, 6, 6> m;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) m(r, k) = c[static_cast<std::size_t>(r * 6 + k)];  // row-major
  }
  return m;
}
boost::array<double, 36> covToRos(const Eigen::Matrix<double, 6, 6>& m) {
  boost::array<double, 36> c{};
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) c[static_cast<std::size_t>(r * 6 + k)] = m(r, k);
  }
  return c;
}

void checkSize(std::size_t n, std::size_t names, const char* what) {
  if (n != 0 && n != names) {
    throw bad("JointState has " + std::to_string(n) + " " + what + " for " + std::to_string(names) + " names");
  }
}

}  // namespace

core::ImuSample fromRos(const sensor_msgs::Imu& msg) {
  core::ImuSample m;
  m.stamp = fromRos(msg.header.stamp);
  m.frame_id = cleanFrame(msg.header.frame_id);
  // REP 145: orientation_covariance[0] == -1 means "no orientation". Some drivers send a
  // zero quaternion instead: treat that the same way.
  const double qn = fromRos(msg.orientation).norm();
  m.has_orientation = msg.orientation_covariance[0] != -1.0 && std::isfinite(qn) && qn > 1e-6;
  if (m.has_orientation) m.orientation = fromRos(msg.orientation).normalized();
  m.angular_velocity = fromRos(msg.angular_velocity);
  m.linear_acceleration = fromRos(msg.linear_acceleration);
  return m;
}

core::LaserScan2D fromRos(const sensor_msgs::LaserScan& msg) {
  const double span = static_cast<double>(msg.angle_max) - msg.angle_min;
  if (!std::isfinite(span) || !std::isfinite(msg.angle_increment)) throw bad("LaserScan has non-finite angles");
  if (msg.angle_increment == 0.f) {
    if (msg.ranges.size() > 1) {
      throw bad("LaserScan has " + std::to_string(msg.ranges.size()) + " ranges but angle_increment 0");
    }
  } else {
    const double beams = std::round(span / msg.angle_increment) + 1;
    // Drivers round the last angle either way: allow one beam more or less.
    if (beams < 1 || std::abs(static_cast<double>(msg.ranges.size()) - beams) > 1) {
      // beams may be far beyond any integer type (angle_increment 1e-40): printed as a double.
      char given[32];
      std::snprintf(given, sizeof given, "%.15g", beams);
      throw bad("LaserScan has " + std::to_string(msg.ranges.size()) + " ranges but its angles give " + given);
    }
  }
  if (!msg.intensities.empty() && msg.intensities.size() != msg.ranges.size()) {
    throw bad("LaserScan has " + std::to_string(msg.intensities.size()) + " intensities for " +
              std::to_string(msg.ranges.size()) + " ranges");
  }
  core::LaserScan2D m;
  m.stamp = fromRos(msg.header.stamp);
  m.frame_id = cleanFrame(msg.header.frame_id);
  m.angle_min = msg.angle_min;
  m.angle_max = msg.angle_max;
  m.angle_increment = msg.angle_increment;
  m.time_increment = msg.time_increment;
  m.scan_time = msg.scan_time;
  m.range_min = msg.range_min;
  m.range_max = msg.range_max;
  m.ranges = msg.ranges;  // NaN/Inf kept as sent: later steps skip and count them
  m.intensities = msg.intensities;
  return m;
}

core::OdometrySample fromRos(const nav_msgs::Odometry& msg) {
  core::OdometrySample m;
  m.stamp = fromRos(msg.header.stamp);
  m.frame_id = cleanFrame(msg.header.frame_id);
  m.child_frame_id = cleanFrame(msg.child_frame_id);
  m.pose = poseFromRos(fromRos(msg.pose.pose.position), unitQuaternion(msg.pose.pose.orientation, "Odometry pose"));
  m.twist.head<3>() = fromRos(msg.twist.twist.linear);
  m.twist.tail<3>() = fromRos(msg.twist.twist.angular);
  m.pose_covariance = covFromRos(msg.pose.covariance);
  m.twist_covariance = covFromRos(msg.twist.covariance);
  return m;
}

std::vector<core::TransformStamped> fromRos(const tf2_msgs::TFMessage& msg) {
  std::vector<core::TransformStamped> out;
  out.reserve(msg.transforms.size());
  for (const auto& t : msg.transforms) {
    core::TransformStamped e;
    e.stamp = fromRos(t.header.stamp);
    e.parent_frame = cleanFrame(t.header.frame_id);
    e.child_frame = cleanFrame(t.child_frame_id);
    e.transform = poseFromRos(fromRos(t.transform.translation), unitQuaternion(t.transform.rotation, "transform"));
    out.push_back(e);
  }
  return out;
}

core::JointStateSample fromRos(const sensor_msgs::JointState& msg) {
  checkSize(msg.position.size(), msg.name.size(), "positions");
  checkSize(msg.velocity.size(), msg.name.size(), "velocities");
  checkSize(msg.effort.size(), msg.name.size(), "efforts");
  core::JointStateSample m;
  m.stamp = fromRos(msg.header.stamp);
  m.names = msg.name;
  m.positions = msg.position;
  m.velocities = msg.velocity;
  m.efforts = msg.effort;
  return m;
}

core::ModeSample fromRos(const std_msgs::String& msg, core::Stamp receive_time) { return {receive_time, msg.data}; }

sensor_msgs::Imu toRos(const core::ImuSample& m) {
  sensor_msgs::Imu msg;
  msg.header.stamp = toRos(m.stamp);
  msg.header.frame_id = m.frame_id;
  msg.orientation = toRosQ(m.has_orientation ? m.orientation : Eigen::Quaterniond::Identity());
  if (!m.has_orientation) msg.orientation_covariance[0] = -1.0;  // REP 145: "no orientation"
  msg.angular_velocity = toRosV(m.angular_velocity);
  msg.linear_acceleration = toRosV(m.linear_acceleration);
  return msg;
}

sensor_msgs::LaserScan toRos(const core::LaserScan2D& m) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = toRos(m.stamp);
  msg.header.frame_id = m.frame_id;
  msg.angle_min = m.angle_min;
  msg.angle_max = m.angle_max;
  msg.angle_increment = m.angle_increment;
  msg.time_increment = m.time_increment;
  msg.scan_time = m.scan_time;
  msg.range_min = m.range_min;
  msg.range_max = m.range_max;
  msg.ranges = m.ranges;
  msg.intensities = m.intensities;
  return msg;
}

nav_msgs::Odometry toRos(const core::OdometrySample& m) {
  nav_msgs::Odometry msg;
  msg.header.stamp = toRos(m.stamp);
  msg.header.frame_id = m.frame_id;
  msg.child_frame_id = m.child_frame_id;
  const Eigen::Vector3d t = m.pose.translation();
  msg.pose.pose.position.x = t.x();
  msg.pose.pose.position.y = t.y();
  msg.pose.pose.position.z = t.z();
  msg.pose.pose.orientation = toRosQ(Eigen::Quaterniond(m.pose.rotation()));
  msg.twist.twist.linear = toRosV(m.twist.head<3>());
  msg.twist.twist.angular = toRosV(m.twist.tail<3>());
  msg.pose.covariance = covToRos(m.pose_covariance);
  msg.twist.covariance = covToRos(m.twist_covariance);
  return msg;
}

tf2_msgs::TFMessage toRos(const std::vector<core::TransformStamped>& tfs) {
  tf2_msgs::TFMessage msg;
  for (const auto& e : tfs) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = toRos(e.stamp);
    t.header.frame_id = e.parent_frame;
    t.child_frame_id = e.child_frame;
    t.transform.translation = toRosV(e.transform.translation());
    t.transform.rotation = toRosQ(Eigen::Quaterniond(e.transform.rotation()));
    msg.transforms.push_back(t);
  }
  return msg;
}

sensor_msgs::JointState toRos(const core::JointStateSample& m) {
  sensor_msgs::JointState msg;
  msg.header.stamp = toRos(m.stamp);
  msg.name = m.names;
  msg.position = m.positions;
  msg.velocity = m.velocities;
  msg.effort = m.efforts;
  return msg;
}

std_msgs::String toRos(const core::ModeSample& m) {
  std_msgs::String msg;
  msg.data = m.mode;
  return msg;
}

}  // namespace adit::io::detail
