#include "engine/correct/map_index.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "engine/core/error.hpp"

namespace adit::correct {

MapIndex::MapIndex(const core::PointCloud& map, const RegistrationParams& p, const std::string& source,
                   std::size_t droppedNonFinite) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_.non_finite = droppedNonFinite;
  if (map.empty() && droppedNonFinite > 0)
    throw core::Error(source, "",
                      "the global map has no finite point: all " + std::to_string(droppedNonFinite) +
                          " points have a NaN or Inf coordinate");
  if (map.empty()) throw core::Error(source, "", "the global map has no points");
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(map.size());
  for (const auto& q : map.points) {
    if (!q.allFinite()) {
      ++stats_.non_finite;
      continue;
    }
    pts.push_back(q.cast<double>());
  }
  if (pts.empty()) throw core::Error(source, "", "the global map has no finite point (all NaN or Inf)");
  stats_.points = pts.size();
  stats_.min = stats_.max = pts.front();
  std::unordered_map<lio::VoxelKey, FloorColumn, lio::VoxelKeyHash> columns;
  for (const auto& q : pts) {
    stats_.min = stats_.min.cwiseMin(q), stats_.max = stats_.max.cwiseMax(q);
    lio::VoxelKey k = lio::voxelKeyOf(q, 1.0 / kColumnSize);
    k.z = 0;
    const auto [it, fresh] = columns.try_emplace(k);
    if (fresh || q.z() < it->second.floor_z) it->second.floor_z = q.z();
    it->second.centre = Eigen::Vector2d(k.x + 0.5, k.y + 0.5) * kColumnSize;
  }
  columns_.reserve(columns.size());
  for (const auto& [k, c] : columns) columns_.push_back(c);
  // A fixed order (the hash map's is not), so the start search is reproducible.
  std::sort(columns_.begin(), columns_.end(), [](const FloorColumn& a, const FloorColumn& b) {
    return a.centre.x() != b.centre.x() ? a.centre.x() < b.centre.x() : a.centre.y() < b.centre.y();
  });
  // Every point counts (no cap): the map is built once and its planes should settle.
  const int all = std::numeric_limits<int>::max();
  coarse_ = std::make_unique<lio::PlaneMap>(p.coarse.voxel, all, p.coarse.max_thickness);
  fine_ = std::make_unique<lio::PlaneMap>(p.fine.voxel, all, p.fine.max_thickness);
  coarse_->insert(pts);
  fine_->insert(pts);
  stats_.coarse_cells = coarse_->size(), stats_.fine_cells = fine_->size();
  const lio::PlaneMap::Census fine = fine_->census();
  stats_.fine_planes = fine.planes;
  if (fine.sparse > fine_->size() / 2) {
    char b[320];
    std::snprintf(b, sizeof b,
                  "the map is too sparse for %.2f m cells: %zu of %zu cells hold fewer than %d points (a plane needs "
                  "them; %.1f points per cell on average); use larger fine.voxel",
                  p.fine.voxel, fine.sparse, fine_->size(), lio::PlaneMap::kMinPoints,
                  static_cast<double>(pts.size()) / static_cast<double>(fine_->size()));
    stats_.warning = b;
  }
  stats_.memory_bytes = coarse_->memoryBytes() + fine_->memoryBytes() + columns_.capacity() * sizeof(FloorColumn);
  stats_.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool MapIndex::covers(const Eigen::Vector3d& p, double margin) const {
  return (p.array() >= stats_.min.array() - margin).all() && (p.array() <= stats_.max.array() + margin).all();
}

}  // namespace adit::correct
