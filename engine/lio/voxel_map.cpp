#include "engine/lio/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace adit::lio {

VoxelMap::VoxelMap(double spacing, bool keepFirst) : spacing_(spacing), inv_(1.0 / spacing), keep_first_(keepFirst) {
  cells_.reserve(1 << 16);
}

void VoxelMap::insert(const std::vector<Eigen::Vector3d>& points) {
  // Keeping the point nearest the cell's centre (as ikd-tree's downsampling does) pulls
  // surfaces slightly towards the grid; keeping the first point avoids that bias but lets
  // early, less accurate points stay. On the simulated roadways neither wins everywhere
  // (see OdometryParams::map_point).
  for (const auto& p : points) {
    const Key k = keyOf(p);
    const auto [it, added] = cells_.try_emplace(k, p);
    if (added || keep_first_) continue;
    const Eigen::Vector3d centre = (Eigen::Vector3d(k.x, k.y, k.z) + Eigen::Vector3d::Constant(0.5)) * spacing_;
    if ((p - centre).squaredNorm() < (it->second - centre).squaredNorm()) it->second = p;
  }
}

int VoxelMap::nearest(const Eigen::Vector3d& q, int k, double maxDistance,
                      std::array<Eigen::Vector3d, kMaxNeighbours>& out) const {
  k = std::min(k, kMaxNeighbours);
  const Key c = keyOf(q);
  const double max2 = maxDistance * maxDistance;
  // Insertion sort into a small fixed buffer: k is 5, the candidates at most 27.
  std::array<double, kMaxNeighbours> d2;
  int n = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(Key{c.x + dx, c.y + dy, c.z + dz});
        if (it == cells_.end()) continue;
        const double d = (it->second - q).squaredNorm();
        if (d > max2 || (n == k && d >= d2[static_cast<std::size_t>(k - 1)])) continue;
        int i = n < k ? n++ : k - 1;
        while (i > 0 && d2[static_cast<std::size_t>(i - 1)] > d) {
          d2[static_cast<std::size_t>(i)] = d2[static_cast<std::size_t>(i - 1)];
          out[static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(i - 1)];
          --i;
        }
        d2[static_cast<std::size_t>(i)] = d;
        out[static_cast<std::size_t>(i)] = it->second;
      }
  return n;
}

std::size_t VoxelMap::removeFarFrom(const Eigen::Vector3d& centre, double radius) {
  const double r2 = radius * radius;
  std::size_t removed = 0;
  for (auto it = cells_.begin(); it != cells_.end();) {
    if ((it->second - centre).squaredNorm() > r2) {
      it = cells_.erase(it);
      ++removed;
    } else {
      ++it;
    }
  }
  return removed;
}

std::vector<Eigen::Vector3d> VoxelMap::points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(cells_.size());
  for (const auto& kv : cells_) out.push_back(kv.second);
  return out;
}

std::size_t VoxelMap::memoryBytes() const {
  // Node (key + point + next pointer + hash) plus the bucket array.
  return cells_.size() * (sizeof(Key) + sizeof(Eigen::Vector3d) + 2 * sizeof(void*)) +
         cells_.bucket_count() * sizeof(void*);
}

std::vector<std::size_t> voxelDownsampleIndices(const std::vector<Eigen::Vector3d>& points, double voxel) {
  struct KeyHash {
    std::size_t operator()(std::int64_t k) const { return static_cast<std::size_t>(k * 0x9E3779B97F4A7C15ULL); }
  };
  std::unordered_set<std::int64_t, KeyHash> seen;
  seen.reserve(points.size());
  std::vector<std::size_t> kept;
  const double inv = 1.0 / voxel;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    const auto x = static_cast<std::int64_t>(std::floor(p.x() * inv)) & 0x1FFFFF;
    const auto y = static_cast<std::int64_t>(std::floor(p.y() * inv)) & 0x1FFFFF;
    const auto z = static_cast<std::int64_t>(std::floor(p.z() * inv)) & 0x1FFFFF;
    if (seen.insert((x << 42) | (y << 21) | z).second) kept.push_back(i);
  }
  return kept;
}

std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points, double voxel) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i : voxelDownsampleIndices(points, voxel)) out.push_back(points[i]);
  return out;
}

}  // namespace adit::lio
