#include "engine/grid/pose_chain.hpp"

#include <algorithm>

#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"

namespace adit::grid {
std::string defaultBaseFrame(const io::LogReader& log, const std::vector<std::string>& laserTopics) {
  const core::TransformTree tree = log.staticTransforms();
  for (const auto& t : log.topicsOfKind(io::MessageKind::PointCloud2)) {
    const std::string& f = log.topic(t)->frame_id;
    if (tree.hasFrame(f)) return tree.rootOf(f);
  }
  // A log without a 3D LiDAR (2D localization logs): the IMU sits on the same body.
  for (const auto& t : log.topicsOfKind(io::MessageKind::Imu)) {
    const std::string& f = log.topic(t)->frame_id;
    if (tree.hasFrame(f)) return tree.rootOf(f);
  }
  const std::string& f = log.topic(laserTopics.front())->frame_id;
  if (!tree.hasFrame(f))
    throw core::Error(log.path(), "/tf_static",
                      "no extrinsics for the 2D LiDAR frame '" + f + "' (topic " + laserTopics.front() + ")");
  return tree.rootOf(f);
}

PoseChain::PoseChain(const io::LogReader& log, core::Trajectory trajectory, const std::string& trajectoryFrame,
                     const std::vector<std::string>& laserTopics, const PoseChainParams& p)
    : log_path_(log.path()),
      trajectory_(std::move(trajectory)),
      base_(trajectoryFrame),
      tree_(log.staticTransforms()),
      params_(p) {
  if (trajectory_.size() < 2) throw core::Error(log_path_, "", "the trajectory has fewer than two poses");
  if (!tree_.hasFrame(base_))
    throw core::Error(log_path_, "/tf_static",
                      "the trajectory frame '" + base_ + "' is not in the log's static transforms" +
                          (tree_.empty() ? std::string(" (the log has no /tf_static)") : std::string()));
  bool needJoint = false;
  for (const auto& topic : laserTopics) {
    const std::string& frame = log.topic(topic)->frame_id;
    if (!tree_.hasFrame(frame))
      throw core::Error(log_path_, "/tf_static",
                        "no extrinsics for the 2D LiDAR frame '" + frame + "' (topic " + topic + ")");
    if (tree_.rootOf(frame) != tree_.rootOf(base_)) needJoint = true;
  }
  if (needJoint) {
    if (!tree_.hasFrame(p.joint_name) || tree_.rootOf(p.joint_name) != tree_.rootOf(base_))
      throw core::Error(log_path_, "/tf_static",
                        "the 2D LiDARs are on another body than the trajectory frame '" + base_ +
                            "' and the joint frame '" + p.joint_name + "' is not on the trajectory's body");
    std::string topic = p.joint_topic;
    if (topic.empty()) {
      const auto js = log.topicsOfKind(io::MessageKind::JointState);
      if (js.empty())
        throw core::Error(log_path_, "joint '" + p.joint_name + "'",
                          "the 2D LiDARs are on another body than '" + base_ +
                              "' and the log has no JointState topic for the articulation angle");
      topic = js.front();
    }
    if (!log.topic(topic)) throw core::Error(log_path_, "topic '" + topic + "'", "no such topic in the log");
    joint_ = p.joint_name;
    base_from_joint_ = tree_.lookup(base_, joint_);
    io::LogStream s = log.stream({topic});
    while (auto r = s.next()) {
      const auto& j = std::get<core::JointStateSample>(r->message);
      const auto it = std::find(j.names.begin(), j.names.end(), joint_);
      if (it == j.names.end()) continue;
      const auto k = static_cast<std::size_t>(it - j.names.begin());
      if (k >= j.positions.size()) continue;
      if (!joint_stamps_.empty() && j.stamp <= joint_stamps_.back()) continue;
      joint_stamps_.push_back(j.stamp);
      joint_q_.push_back(j.positions[k]);
    }
    if (joint_stamps_.empty())
      throw core::Error(log_path_, "topic '" + topic + "'", "no joint state names the joint '" + joint_ + "'");
  }
  for (const auto& topic : laserTopics) resolve(log.topic(topic)->frame_id);
}

void PoseChain::resolve(const std::string& frame) {
  if (mounts_.count(frame)) return;
  if (!tree_.hasFrame(frame))
    throw core::Error(log_path_, "/tf_static", "no extrinsics for the 2D LiDAR frame '" + frame + "'");
  Mount m;
  if (tree_.rootOf(frame) == tree_.rootOf(base_)) {
    m.base_from_laser = tree_.lookup(base_, frame);
  } else {
    if (joint_.empty())
      throw core::Error(log_path_, "frame '" + frame + "'",
                        "not connected to the trajectory frame '" + base_ + "' and no joint was read");
    m.via_joint = true;
    m.child_from_laser = tree_.lookup(tree_.rootOf(frame), frame);
  }
  mounts_[frame] = m;
}

double PoseChain::jointAngle(core::Stamp t) const {
  if (joint_stamps_.empty()) return 0;
  if (t <= joint_stamps_.front()) return joint_q_.front();
  if (t >= joint_stamps_.back()) return joint_q_.back();
  const auto it = std::upper_bound(joint_stamps_.begin(), joint_stamps_.end(), t);
  const auto i = static_cast<std::size_t>(it - joint_stamps_.begin());
  const double f = (t - joint_stamps_[i - 1]).seconds() / (joint_stamps_[i] - joint_stamps_[i - 1]).seconds();
  return joint_q_[i - 1] + f * (joint_q_[i] - joint_q_[i - 1]);
}

core::Pose3 PoseChain::baseFromLaser(const std::string& laserFrame, core::Stamp t) const {
  const auto it = mounts_.find(laserFrame);
  if (it == mounts_.end())
    throw core::Error(log_path_, "frame '" + laserFrame + "'",
                      "a scan names a frame that the topics' first scans did not");
  const Mount& m = it->second;
  if (!m.via_joint) return m.base_from_laser;
  return base_from_joint_ * core::makePose3(0, 0, 0, 0, 0, jointAngle(t)) * m.child_from_laser;
}

std::optional<core::Pose3> PoseChain::basePose(core::Stamp t) const {
  const auto& ps = trajectory_.poses();
  if (t < ps.front().stamp || t > ps.back().stamp) return std::nullopt;
  const auto it =
      std::lower_bound(ps.begin(), ps.end(), t, [](const core::StampedPose& p, core::Stamp s) { return p.stamp < s; });
  if (it->stamp == t) return it->pose;
  const auto& b = *it;
  const auto& a = *(it - 1);
  if ((b.stamp - a.stamp).seconds() > params_.max_gap) return std::nullopt;
  return core::interpolate(a.pose, b.pose, (t - a.stamp).seconds() / (b.stamp - a.stamp).seconds());
}

std::optional<core::Pose3> PoseChain::laserPose3(const std::string& laserFrame, core::Stamp t) const {
  const auto base = basePose(t);
  if (!base) return std::nullopt;
  return *base * baseFromLaser(laserFrame, t);
}

std::optional<core::Pose2> PoseChain::laserPose2(const std::string& laserFrame, core::Stamp t) const {
  const auto base = basePose(t);
  if (!base) return std::nullopt;
  return core::toPose2(*base) * core::toPose2(baseFromLaser(laserFrame, t));
}

}  // namespace adit::grid
