#include "engine/grid/scan_rays.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::grid {
namespace {

// Range of beam i as a ray length: > 0 a return, < 0 a clear-only length, 0 skipped.
double beamLength(float r, double minRange, double maxRange, BeamCounts& c) {
  if (std::isnan(r) || r == -std::numeric_limits<float>::infinity()) {
    ++c.non_finite;
    return 0;
  }
  if (r < minRange) {
    ++c.too_close;
    return 0;
  }
  if (!std::isfinite(r) || r > maxRange) {
    ++c.max_range;
    return -maxRange;
  }
  ++c.hits;
  return r;
}

template <class PoseAt>
void forEachBeam(const core::LaserScan2D& scan, const MappingParams& p, BeamCounts& counts, PoseAt&& emit) {
  ++counts.scans;
  const double minRange = std::max<double>(scan.range_min, p.min_range);
  const double maxRange = std::min<double>(p.max_range, scan.range_max > 0 ? scan.range_max : p.max_range);
  const auto n = scan.ranges.size();
  const int stride = std::max(1, p.beam_stride);
  // Near-field thinning: within R0 = resolution / beam spacing the beams are denser than
  // the cells. Beams whose index k has exactly j trailing zero bits start clearing at
  // 0.7 R0 / 2^(j+1), where the beams with more trailing zeros no longer cover every cell.
  const double spacing = std::abs(scan.angle_increment) * stride;
  const double r0 = p.near_field_thinning && spacing > 0 ? p.resolution / spacing : 0.0;
  for (std::size_t i = 0, k = 0; i < n; i += static_cast<std::size_t>(stride), ++k) {
    const double len = beamLength(scan.ranges[i], minRange, maxRange, counts);
    if (len == 0) continue;
    const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    double start = 0;
    if (r0 > 0 && k > 0) {
      int j = 0;
      while (((k >> j) & 1u) == 0) ++j;
      start = 0.7 * r0 / static_cast<double>(std::size_t{1} << (j + 1));
      if (start < 2 * p.resolution) start = 0;
    }
    emit(f, a, std::abs(len), len > 0, std::min(start, std::abs(len)));
  }
}

}  // namespace

BeamCounts& BeamCounts::operator+=(const BeamCounts& o) {
  scans += o.scans;
  hits += o.hits;
  max_range += o.max_range;
  non_finite += o.non_finite;
  too_close += o.too_close;
  return *this;
}

core::Stamp scanEnd(const core::LaserScan2D& scan) {
  const double n = scan.ranges.empty() ? 0.0 : static_cast<double>(scan.ranges.size() - 1);
  return scan.stamp + core::Duration::fromSeconds(n * std::max(0.f, scan.time_increment));
}

void scanRays(const core::LaserScan2D& scan, const core::Pose2& first, const core::Pose2& last, const MappingParams& p,
              std::vector<Ray>& rays, BeamCounts& counts) {
  const double dyaw = core::wrapAngle(last.yaw - first.yaw);
  forEachBeam(scan, p, counts, [&](double f, double a, double len, bool hit, double start) {
    const double x = first.x + f * (last.x - first.x), y = first.y + f * (last.y - first.y);
    const double th = first.yaw + f * dyaw + a;
    const double c = std::cos(th), s = std::sin(th);
    rays.push_back(Ray{{x + start * c, y + start * s}, {x + len * c, y + len * s}, hit});
  });
}

void scanRays(const core::LaserScan2D& scan, const core::Pose3& first, const core::Pose3& last, const MappingParams& p,
              std::vector<Ray>& rays, BeamCounts& counts) {
  forEachBeam(scan, p, counts, [&](double f, double a, double len, bool hit, double start) {
    const core::Pose3 T = core::interpolate(first, last, f);
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
    rays.push_back(Ray{(T * (start * d)).head<2>(), (T * (len * d)).head<2>(), hit});
  });
}

}  // namespace adit::grid
