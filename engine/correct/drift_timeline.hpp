#pragma once
// The drift correction T_GM of Algorithm 1 over time: map <- odometry world, piecewise
// constant, each value valid from the scan time its correction was computed at. The live
// output composes every odometry pose with the T_GM known when the pose went out; the
// re-composed trajectory applies each correction from its own scan time on, so a slow
// correction still corrects the poses that went out while it ran (no pose is lost, none
// moves backwards in time).

#include <vector>

#include "engine/core/trajectory.hpp"

namespace adit::correct {

class DriftTimeline {
 public:
  explicit DriftTimeline(const core::Pose3& initial);

  /// T_GM from `from` on. `from` must not precede the last change (throws std::invalid_argument):
  /// corrections are applied in the order they were computed.
  void apply(core::Stamp from, const core::Pose3& T_GM);
  const core::Pose3& initial() const { return segments_.front().T_GM; }
  const core::Pose3& current() const { return segments_.back().T_GM; }
  /// T_GM valid at t (the latest change at or before t; the initial one before any).
  const core::Pose3& at(core::Stamp t) const;
  std::size_t changes() const { return segments_.size() - 1; }

  /// Every pose of `odometry` (odometry world <- body) composed with T_GM at its stamp.
  core::Trajectory recompose(const core::Trajectory& odometry) const;

 private:
  struct Segment {
    core::Stamp from;
    core::Pose3 T_GM;
  };
  std::vector<Segment> segments_;  // segments_[0] is the initial alignment, from -inf
};

}  // namespace adit::correct
