#pragma once
// The integer cell of a point in a voxel grid, and its hash (Teschner et al.'s primes),
// shared by the LIO's point map and plane map.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace adit::lio {

struct VoxelKey {
  std::int32_t x, y, z;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^ (static_cast<std::size_t>(k.y) * 19349669u) ^
           (static_cast<std::size_t>(k.z) * 83492791u);
  }
};

/// The cell of p in a grid of cell size 1 / inverseSize.
inline VoxelKey voxelKeyOf(const Eigen::Vector3d& p, double inverseSize) {
  return {static_cast<std::int32_t>(std::floor(p.x() * inverseSize)),
          static_cast<std::int32_t>(std::floor(p.y() * inverseSize)),
          static_cast<std::int32_t>(std::floor(p.z() * inverseSize))};
}

}  // namespace adit::lio
