#pragma once
// The true 2D occupancy grid of a world in the height band the 2D LiDARs sweep (their
// mounting height above the local floor, plus and minus half a band: a LiDAR on a vehicle
// that pitches on ramps meets a leaning wall higher or lower than its own mount): the
// ground truth that grid maps are measured against.
// Walls are found by casting short horizontal rays between neighbouring cell centres
// through the world's mesh, so the map follows the real (rough, leaning) walls at that
// height. Cells reachable from a seed without crossing a wall are free, the cells a
// wall passes through are occupied, the rest (inside rock) unknown.

#include <Eigen/Core>

#include "engine/core/grid_map.hpp"
#include "engine/core/progress.hpp"
#include "engine/sim/ray_caster.hpp"
#include "engine/sim/world.hpp"

namespace adit::sim {

struct TruthMapSpec {
  double resolution = 0.05;         ///< [m/cell]
  double height_above_floor = 2.8;  ///< [m] centre of the band
  double band_half_height = 0.5;    ///< [m] the band spans centre +- this
  int band_levels = 5;              ///< heights sampled across the band
  double margin = 1.0;              ///< [m] around the world's extent
};

/// `seed` must be a planar point in open ground (e.g. the vehicle's start).
core::GridMap makeTruthMap(const World& world, const RayCaster& rays, const TruthMapSpec& spec,
                           const Eigen::Vector2d& seed, core::Progress* progress = nullptr);

}  // namespace adit::sim
