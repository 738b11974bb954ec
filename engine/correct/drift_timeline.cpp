#include "engine/correct/drift_timeline.hpp"

#include <algorithm>
#include <stdexcept>

namespace adit::correct {

DriftTimeline::DriftTimeline(const core::Pose3& initial) { segments_.push_back({core::Stamp(), initial}); }

void DriftTimeline::apply(core::Stamp from, const core::Pose3& T_GM) {
  if (segments_.size() > 1 && from < segments_.back().from)
    throw std::invalid_argument("DriftTimeline::apply: a correction older than the last one applied");
  segments_.push_back({from, T_GM});
}

const core::Pose3& DriftTimeline::at(core::Stamp t) const {
  // The last segment whose start is at or before t; segment 0 covers everything before.
  const auto it = std::upper_bound(segments_.begin() + 1, segments_.end(), t,
                                   [](core::Stamp s, const Segment& seg) { return s < seg.from; });
  return std::prev(it)->T_GM;
}

core::Trajectory DriftTimeline::recompose(const core::Trajectory& odometry) const {
  core::Trajectory out;
  for (const auto& p : odometry.poses()) out.push_back({p.stamp, at(p.stamp) * p.pose});
  return out;
}

}  // namespace adit::correct
