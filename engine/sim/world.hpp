#pragma once
// A simulated mine world: the triangle mesh that sensors see, plus the few geometric
// queries that vehicles and the ground-truth products need. Two kinds exist:
// RoomAndPillarWorld (room_and_pillar.hpp) and CoalRoadwayWorld (coal_roadway.hpp).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/sim/mesh.hpp"

namespace adit::sim {

/// A surveyed point with a known true position (the drone paper's distance markers).
struct Marker {
  std::string id;            ///< e.g. "M300"
  Eigen::Vector3d position;  ///< [m] world frame, on the floor at the roadway axis
  double distance_m = 0;     ///< along the roadway axis from its start
};

class World {
 public:
  virtual ~World() = default;
  virtual std::string kind() const = 0;
  virtual const TriangleMesh& mesh() const = 0;
  /// Floor height [m] below a planar position inside the free space.
  virtual double floorHeight(double x, double y) const = 0;
  /// The floor that sensor heights refer to when a map is made: the floor without
  /// loose material on it (muck piles). Defaults to floorHeight.
  virtual double baseFloorHeight(double x, double y) const { return floorHeight(x, y); }
  /// Whether a disc of radius `clearance` [m] around (x, y) lies in free space (walls,
  /// pillars and rock excluded), for checking routes.
  virtual bool isFree(double x, double y, double clearance) const = 0;
  /// Planar bounding box of the free space.
  virtual Eigen::AlignedBox2d extent() const = 0;
  virtual std::vector<Marker> markers() const { return {}; }
  /// Whether a point of the mesh's surface (with its triangle's unit normal) can be seen
  /// from open ground; meshes may hold hidden parts (walls reaching below the floor),
  /// which ground-truth clouds leave out. Defaults to every point.
  virtual bool isVisibleSurface(const Eigen::Vector3f& /*p*/, const Eigen::Vector3f& /*normal*/) const { return true; }
};

}  // namespace adit::sim
