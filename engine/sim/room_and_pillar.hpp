#pragma once
// The room-and-pillar operation zone of the LHD paper: a main tunnel along the south
// edge, rooms (cross-cuts and drifts) 6-8 m wide between rectangular pillars, a floor
// that rises and falls smoothly by metres, a ceiling 3.5-4.5 m above it, rough walls
// that lean by up to 8 degrees, muck piles at draw points, and headings (the room ends
// at the zone's edges) that blasts extend.
//
// Frame: x east, y north, z up; the zone spans [0, zone_x] x [0, zone_y]. Headings are
// named by the edge they open on and their index from west/south: "N1".."Nk" (rooms
// running north), "E1".., "W1".. (rooms running east / west). The main tunnel
// (y in [0, main_tunnel_width]) opens on the east and west edges too: "E0", "W0".

#include <memory>
#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/sim/plan_grid.hpp"
#include "engine/sim/world.hpp"

namespace adit::sim {

struct MuckPileSpec {
  std::string heading;  ///< draw point at this heading's face
  double height = 1.8;  ///< [m]
  double radius = 3.5;  ///< [m] footprint radius
  template <class V>
  void visit(V& v) {
    v.field("heading", heading, {"", "heading whose face holds the pile"});
    v.field("height", height, {"m", "pile height", 0.2, 3.0});
    v.field("radius", radius, {"m", "footprint radius", 0.5, 8.0});
  }
};

struct BlastSpec {
  std::string heading;
  double advance = 6.0;  ///< [m] how far the blast extends the heading
  template <class V>
  void visit(V& v) {
    v.field("heading", heading, {"", "heading the blast extends"});
    v.field("advance", advance, {"m", "advance of the face", 0.5, 60.0});
  }
};

struct RoomAndPillarSpec {
  double zone_x = 120, zone_y = 90;             ///< [m]
  double pillar_x = 14, pillar_y = 12;          ///< [m] pillar size
  double room_width = 7;                        ///< [m]
  double main_tunnel_width = 8;                 ///< [m]
  double elevation_change = 4;                  ///< [m] floor rise across the zone
  double ceiling_min = 3.5, ceiling_max = 4.5;  ///< [m] above the floor
  double wall_tilt_max_deg = 8;
  double wall_roughness = 0.03;             ///< [m]
  double wall_spacing = 0.2;                ///< [m] wall mesh column spacing
  std::vector<double> dump_point = {6, 4};  ///< [m] x, y of the dump (ore pass) in the main tunnel
  std::vector<MuckPileSpec> muck_piles;
  std::vector<BlastSpec> blasts;

  template <class V>
  void visit(V& v) {
    v.field("zone_x", zone_x, {"m", "zone size east-west", 20, 2000});
    v.field("zone_y", zone_y, {"m", "zone size south-north", 20, 2000});
    v.field("pillar_x", pillar_x, {"m", "pillar size east-west", 2, 200});
    v.field("pillar_y", pillar_y, {"m", "pillar size south-north", 2, 200});
    v.field("room_width", room_width, {"m", "width of rooms between pillars", 3, 20});
    v.field("main_tunnel_width", main_tunnel_width, {"m", "width of the main tunnel (south edge)", 3, 20});
    v.field("elevation_change", elevation_change, {"m", "floor rise across the zone", 0, 20});
    v.field("ceiling_min", ceiling_min, {"m", "lowest ceiling above the floor", 2.5, 10});
    v.field("ceiling_max", ceiling_max, {"m", "highest ceiling above the floor", 2.5, 10});
    v.field("wall_tilt_max_deg", wall_tilt_max_deg, {"deg", "largest lean of a wall", 0, 20});
    v.field("wall_roughness", wall_roughness, {"m", "wall surface roughness", 0, 0.3});
    v.field("wall_spacing", wall_spacing, {"m", "wall mesh spacing", 0.05, 1.0});
    v.field("dump_point", dump_point, {"m", "x, y of the dump point"});
    visitList(v, "muck_piles", muck_piles);
    visitList(v, "blasts", blasts);
  }
};

/// A heading: where a room meets the zone's edge, and where blasts advance its face.
struct Heading {
  std::string name;
  Eigen::Vector2d face_centre;  ///< [m] centre of the face (after the blasts applied)
  Eigen::Vector2d direction;    ///< unit, pointing out of the zone (the direction of advance)
  double width = 0;             ///< [m]
};

class RoomAndPillarWorld : public World {
 public:
  /// Builds the world with the first `blastsApplied` blasts of the spec applied (0 = the
  /// state before any blast). Throws core::Error(source, key, reason) for impossible
  /// geometry or unknown headings.
  RoomAndPillarWorld(const RoomAndPillarSpec& spec, std::uint64_t seed, int blastsApplied = 0,
                     const std::string& source = "");

  std::string kind() const override { return "room_and_pillar"; }
  const TriangleMesh& mesh() const override { return mesh_; }
  double floorHeight(double x, double y) const override;
  bool isFree(double x, double y, double clearance) const override;
  Eigen::AlignedBox2d extent() const override;
  /// Walls extend below the floor and above the ceiling, and floors and ceilings run
  /// under the pillars: no ray reaches those parts.
  bool isVisibleSurface(const Eigen::Vector3f& p, const Eigen::Vector3f& normal) const override;

  /// Floor without muck piles, and the ceiling, at (x, y) [m].
  double baseFloorHeight(double x, double y) const override;
  double ceilingHeight(double x, double y) const;
  const std::vector<Heading>& headings() const { return headings_; }
  const Heading* heading(const std::string& name) const;
  /// Planar centres of the pillars' footprints (for tests and reports).
  const std::vector<Eigen::AlignedBox2d>& pillars() const { return pillars_; }
  const PlanGrid& plan() const { return plan_; }
  const RoomAndPillarSpec& spec() const { return spec_; }
  int blastsApplied() const { return blasts_applied_; }

 private:
  void layOut(const std::string& source);
  void buildMesh();
  void buildWalls();
  void buildFloorAndCeiling();

  RoomAndPillarSpec spec_;
  std::uint64_t seed_;
  int blasts_applied_;
  std::vector<Eigen::AlignedBox2d> pillars_;
  std::vector<Eigen::AlignedBox2d> open_rects_;
  std::vector<Heading> headings_;
  struct Pile {
    Eigen::Vector2d centre;
    double height, radius;
  };
  std::vector<Pile> piles_;
  PlanGrid plan_;
  TriangleMesh mesh_;
};

}  // namespace adit::sim
