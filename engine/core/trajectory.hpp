#pragma once
// A time-ordered sequence of 3D poses, with interpolation at arbitrary times.

#include <optional>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"

namespace adit::core {

struct StampedPose {
  Stamp stamp;
  Pose3 pose = Pose3::Identity();
};

class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<StampedPose> poses);

  /// Appends a pose; stamps must be strictly increasing (throws std::invalid_argument).
  void push_back(const StampedPose& p);

  const std::vector<StampedPose>& poses() const { return poses_; }
  std::size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  const StampedPose& operator[](std::size_t i) const { return poses_[i]; }
  Stamp startTime() const { return poses_.front().stamp; }
  Stamp endTime() const { return poses_.back().stamp; }

  /// Pose at time t by linear + SLERP interpolation between the neighbours; nullopt
  /// outside [startTime, endTime].
  std::optional<Pose3> at(Stamp t) const;

  /// Total path length [m].
  double length() const;

 private:
  std::vector<StampedPose> poses_;
};

}  // namespace adit::core
