#include "engine/core/trajectory.hpp"

#include <algorithm>
#include <stdexcept>

namespace adit::core {

Trajectory::Trajectory(std::vector<StampedPose> poses) : poses_(std::move(poses)) {
  for (std::size_t i = 1; i < poses_.size(); ++i)
    if (!(poses_[i - 1].stamp < poses_[i].stamp))
      throw std::invalid_argument("trajectory stamps must be strictly increasing (pose " + std::to_string(i) + ")");
}

void Trajectory::push_back(const StampedPose& p) {
  if (!poses_.empty() && !(poses_.back().stamp < p.stamp))
    throw std::invalid_argument("trajectory stamps must be strictly increasing (pose " + std::to_string(poses_.size()) +
                                ")");
  poses_.push_back(p);
}

std::optional<Pose3> Trajectory::at(Stamp t) const {
  if (poses_.empty() || t < poses_.front().stamp || t > poses_.back().stamp) return std::nullopt;
  auto hi =
      std::lower_bound(poses_.begin(), poses_.end(), t, [](const StampedPose& p, Stamp s) { return p.stamp < s; });
  if (hi->stamp == t) return hi->pose;
  auto lo = hi - 1;
  const double f = static_cast<double>((t - lo->stamp).ns) / static_cast<double>((hi->stamp - lo->stamp).ns);
  return interpolate(lo->pose, hi->pose, f);
}

double Trajectory::length() const {
  double len = 0;
  for (std::size_t i = 1; i < poses_.size(); ++i)
    len += (poses_[i].pose.translation() - poses_[i - 1].pose.translation()).norm();
  return len;
}

}  // namespace adit::core
