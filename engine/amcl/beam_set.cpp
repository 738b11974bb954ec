#include "engine/amcl/beam_set.hpp"

#include <algorithm>
#include <cmath>

#include "engine/amcl/amcl_params.hpp"

namespace adit::amcl {

void BeamSet::clear() { ends.clear(), origins.clear(), angles.clear(), ranges.clear(), max_reading.clear(); }

namespace {

// Chooses up to max_beams beams evenly among the valid ones and hands each to `place`
// (beam index, range, whether it is a max reading, the body's pose when it fired), which
// appends its origin, angle and end.
template <class Place>
void chooseBeams(const core::LaserScan2D& scan, const core::Pose2& first, const core::Pose2& last, const LaserParams& p,
                 bool withMaxReadings, BeamSet& out, BeamCounts& counts, Place place) {
  ++counts.scans;
  const double maxRange = std::min(static_cast<double>(scan.range_max), p.max_range);
  const double minRange = scan.range_min;
  std::vector<std::size_t> valid;
  valid.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    const bool ret = std::isfinite(r) && r >= minRange && r < maxRange;
    const bool maxReading = withMaxReadings && !std::isnan(r) && r >= maxRange;
    if (ret || maxReading)
      valid.push_back(i);
    else
      ++counts.invalid;
  }
  counts.valid += valid.size();
  if (valid.empty()) {
    ++counts.empty_scans;
    return;
  }
  const std::size_t n = std::min<std::size_t>(valid.size(), static_cast<std::size_t>(p.max_beams));
  const double step = n > 1 ? static_cast<double>(valid.size() - 1) / static_cast<double>(n - 1) : 0.0;
  const double span = scan.ranges.size() > 1 ? static_cast<double>(scan.ranges.size() - 1) : 1.0;
  const double dyaw = core::wrapAngle(last.yaw - first.yaw);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = valid[static_cast<std::size_t>(std::lround(static_cast<double>(k) * step))];
    // The body's pose when this beam fired, interpolated over the sweep.
    const double f = static_cast<double>(i) / span;
    const core::Pose2 body(first.x + f * (last.x - first.x), first.y + f * (last.y - first.y), first.yaw + f * dyaw);
    const float r = scan.ranges[i];
    const bool maxReading = !(std::isfinite(r) && r < maxRange);
    out.max_reading.push_back(maxReading);
    place(i, maxReading ? maxRange : static_cast<double>(r), body, out);
  }
  counts.used += n;
}

}  // namespace

void addScanBeams(const core::LaserScan2D& scan, const core::Pose2& mount, const core::Pose2& first,
                  const core::Pose2& last, const LaserParams& p, bool withMaxReadings, BeamSet& out,
                  BeamCounts& counts) {
  chooseBeams(scan, first, last, p, withMaxReadings, out, counts,
              [&](std::size_t i, double range, const core::Pose2& body, BeamSet& o) {
                const core::Pose2 laser = body * mount;
                const double a = laser.yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
                o.origins.emplace_back(laser.x, laser.y);
                o.angles.push_back(a);
                o.ranges.push_back(range);
                o.ends.emplace_back(laser.x + range * std::cos(a), laser.y + range * std::sin(a));
              });
}

void addScanBeams(const core::LaserScan2D& scan, const core::Pose3& mount3, const Eigen::Matrix3d& tilt,
                  const core::Pose2& first, const core::Pose2& last, const LaserParams& p, bool withMaxReadings,
                  BeamSet& out, BeamCounts& counts) {
  // The laser in the level frame that turns with the body: tilt * mount.
  const Eigen::Matrix3d R = tilt * mount3.linear();
  const Eigen::Vector3d o = tilt * mount3.translation();
  chooseBeams(scan, first, last, p, withMaxReadings, out, counts,
              [&](std::size_t i, double range, const core::Pose2& body, BeamSet& b) {
                const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
                // The beam's end in the level frame; on the map plane its x, y.
                const Eigen::Vector3d e = o + R * Eigen::Vector3d(range * std::cos(a), range * std::sin(a), 0.0);
                const Eigen::Vector2d origin = body * Eigen::Vector2d(o.x(), o.y());
                const Eigen::Vector2d end = body * Eigen::Vector2d(e.x(), e.y());
                const Eigen::Vector2d d = end - origin;
                b.origins.push_back(origin);
                b.angles.push_back(std::atan2(d.y(), d.x()));
                b.ranges.push_back(d.norm());
                b.ends.push_back(end);
              });
}

}  // namespace adit::amcl
