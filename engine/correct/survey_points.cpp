#include "engine/correct/survey_points.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

namespace adit::correct {

SurveyPoints::SurveyPoints(std::vector<Eigen::Vector3f> points, double radius) : radius_(radius), inv_(0.5 / radius) {
  std::vector<lio::VoxelKey> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keys[i] = lio::voxelKeyOf(points[i].cast<double>(), inv_);
  const auto before = [](const lio::VoxelKey& p, const lio::VoxelKey& q) {
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  };
  // Points read back from the index cache are in order already.
  if (!std::is_sorted(keys.begin(), keys.end(), before)) {
    std::vector<std::uint32_t> order(points.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return before(keys[a], keys[b]); });
    std::vector<Eigen::Vector3f> sorted(points.size());
    std::vector<lio::VoxelKey> sortedKeys(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = points[order[i]], sortedKeys[i] = keys[order[i]];
    points.swap(sorted), keys.swap(sortedKeys);
  }
  points_ = std::move(points);
  for (std::size_t i = 0, begin = 0; i < keys.size(); ++i)  // a cell's points are contiguous
    if (i + 1 == keys.size() || !(keys[i + 1] == keys[begin])) {
      cells_.emplace(keys[begin], Span{static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(i + 1 - begin)});
      begin = i + 1;
    }
}

bool SurveyPoints::planeNear(const Eigen::Vector3d& q, int k, double maxThickness, lio::VoxelPlane& plane) const {
  k = std::min(k, kMaxNeighbours);
  // Cells of twice the radius: the sphere around q lies in the 2 x 2 x 2 cells nearest it
  // (fewer hash lookups than 27 cells of the radius, which cost more than the distances).
  const Eigen::Vector3d g = q * inv_ - Eigen::Vector3d::Constant(0.5);
  const lio::VoxelKey c{static_cast<std::int32_t>(std::floor(g.x())), static_cast<std::int32_t>(std::floor(g.y())),
                        static_cast<std::int32_t>(std::floor(g.z()))};
  // The k nearest by insertion into a small sorted buffer.
  std::array<float, kMaxNeighbours> d2;
  std::array<const Eigen::Vector3f*, kMaxNeighbours> nb;
  const Eigen::Vector3f qf = q.cast<float>();
  const auto max2 = static_cast<float>(radius_ * radius_);
  int n = 0;
  for (int dx = 0; dx <= 1; ++dx)
    for (int dy = 0; dy <= 1; ++dy)
      for (int dz = 0; dz <= 1; ++dz) {
        const auto it = cells_.find(lio::VoxelKey{c.x + dx, c.y + dy, c.z + dz});
        if (it == cells_.end()) continue;
        const Eigen::Vector3f* p = points_.data() + it->second.begin;
        for (const Eigen::Vector3f* end = p + it->second.count; p != end; ++p) {
          const float d = (*p - qf).squaredNorm();
          if (d > max2 || (n == k && d >= d2[static_cast<std::size_t>(k - 1)])) continue;
          int i = n < k ? n++ : k - 1;
          for (; i > 0 && d2[static_cast<std::size_t>(i - 1)] > d; --i) {
            d2[static_cast<std::size_t>(i)] = d2[static_cast<std::size_t>(i - 1)];
            nb[static_cast<std::size_t>(i)] = nb[static_cast<std::size_t>(i - 1)];
          }
          d2[static_cast<std::size_t>(i)] = d;
          nb[static_cast<std::size_t>(i)] = p;
        }
      }
  if (n < k) return false;
  // Moments about q, so that map coordinates far from the origin cost no precision.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = nb[static_cast<std::size_t>(i)]->cast<double>() - q;
    sum += d, outer.noalias() += d * d.transpose();
  }
  if (!lio::planeFromMoments(n, sum, outer, k, maxThickness, plane)) return false;
  plane.offset -= plane.normal.dot(q);  // back from about q to the map frame
  return true;
}

std::size_t SurveyPoints::memoryBytes() const {
  return points_.capacity() * sizeof(Eigen::Vector3f) +
         cells_.size() * (sizeof(std::pair<const lio::VoxelKey, Span>) + 2 * sizeof(void*)) +
         cells_.bucket_count() * sizeof(void*);
}

}  // namespace adit::correct
