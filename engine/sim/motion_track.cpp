#include "engine/sim/motion_track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adit::sim {

MotionTrack::MotionTrack(core::Stamp start, double dt_s, std::vector<core::Pose3> poses, std::vector<std::size_t> jumps)
    : start_(start), dt_(dt_s), poses_(std::move(poses)), jumps_(std::move(jumps)) {
  if (poses_.size() < 3) throw std::invalid_argument("a motion track needs at least 3 samples");
  if (!(dt_ > 0)) throw std::invalid_argument("a motion track needs a positive sample period");
  if (!std::is_sorted(jumps_.begin(), jumps_.end()) ||
      (!jumps_.empty() && (jumps_.front() < 1 || jumps_.back() >= poses_.size())))
    throw std::invalid_argument("a motion track's jumps must be sorted sample indices inside the track");
}

bool MotionTrack::jumpsAt(std::size_t i) const { return std::binary_search(jumps_.begin(), jumps_.end(), i); }

std::size_t MotionTrack::segmentAt(double s) const {
  const auto i = std::min(static_cast<std::size_t>(s), poses_.size() - 2);
  if (!jumpsAt(i + 1)) return i;
  // The nearer side of the jump; the vehicle stands still there, so either is right.
  if ((s - static_cast<double>(i) < 0.5 && i >= 1) || i + 2 >= poses_.size()) return i - 1;
  return i + 1;
}

core::Stamp MotionTrack::endTime() const {
  return start_ + core::Duration::fromSeconds(dt_ * static_cast<double>(poses_.size() - 1));
}

double MotionTrack::sampleIndex(core::Stamp t) const {
  const double s = (t - start_).seconds() / dt_;
  return std::clamp(s, 0.0, static_cast<double>(poses_.size() - 1));
}

core::Pose3 MotionTrack::poseAt(core::Stamp t) const {
  const double s = sampleIndex(t);
  const auto i = std::min(static_cast<std::size_t>(s), poses_.size() - 2);
  if (jumpsAt(i + 1)) return s - static_cast<double>(i) < 1.0 ? poses_[i] : poses_[i + 1];  // no pose in between
  return core::interpolate(poses_[i], poses_[i + 1], s - static_cast<double>(i));
}

namespace {
// Central difference at a fractional index, clamped so that i-1 and i+1 exist.
std::size_t centre(double s, std::size_t n) {
  return std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(s)), 1, n - 2);
}
}  // namespace

Eigen::Vector3d MotionTrack::velocityAt(core::Stamp t) const {
  const std::size_t i = segmentAt(sampleIndex(t));
  // Between samples i and i+1 the interpolated position moves at this velocity exactly.
  return (poses_[i + 1].translation() - poses_[i].translation()) / dt_;
}

Eigen::Vector3d MotionTrack::accelerationAt(core::Stamp t) const {
  std::size_t i = centre(sampleIndex(t), poses_.size());
  if (jumpsAt(i))
    ++i;
  else if (jumpsAt(i + 1))
    --i;
  if (i < 1 || i + 1 >= poses_.size() || jumpsAt(i) || jumpsAt(i + 1)) return Eigen::Vector3d::Zero();
  return (poses_[i + 1].translation() - 2.0 * poses_[i].translation() + poses_[i - 1].translation()) / (dt_ * dt_);
}

Eigen::Vector3d MotionTrack::angularVelocityAt(core::Stamp t) const {
  const std::size_t i = segmentAt(sampleIndex(t));
  const Eigen::AngleAxisd delta(poses_[i].linear().transpose() * poses_[i + 1].linear());
  return delta.axis() * delta.angle() / dt_;
}

core::Trajectory MotionTrack::toTrajectory(double rate_hz) const {
  const auto step = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(1.0 / (rate_hz * dt_))));
  core::Trajectory t;
  for (std::size_t i = 0; i < poses_.size(); i += step)
    t.push_back({start_ + core::Duration::fromSeconds(dt_ * static_cast<double>(i)), poses_[i]});
  return t;
}

MotionTrack MotionTrack::attached(const core::Pose3& T_body_frame) const {
  std::vector<core::Pose3> out;
  out.reserve(poses_.size());
  for (const auto& p : poses_) out.push_back(p * T_body_frame);
  return MotionTrack(start_, dt_, std::move(out), jumps_);
}

}  // namespace adit::sim
