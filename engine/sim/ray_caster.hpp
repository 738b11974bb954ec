#pragma once
// Ray casting against a triangle mesh with Embree (Debian's libembree-dev). Build once
// per world; cast() is thread-safe, so sensors cast their rays from TBB tasks.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/sim/mesh.hpp"

namespace adit::sim {

struct RayHit {
  bool hit = false;
  float range = 0;                                   ///< [m] along the (unit) direction
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  ///< unit, facing the ray origin
  Material material = Material::Rock;
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// `direction` must be unit length; hits closer than minRange or beyond maxRange miss.
  RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float minRange, float maxRange) const;

  /// Casts many rays in parallel (TBB); out has rays.size() entries.
  void castMany(const std::vector<Eigen::Vector3f>& origins, const std::vector<Eigen::Vector3f>& directions,
                float minRange, float maxRange, std::vector<RayHit>& out) const;

  std::size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adit::sim
