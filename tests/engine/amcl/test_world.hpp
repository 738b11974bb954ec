#pragma once
// A small synthetic mine for the AMCL tests: a 40 m x 30 m zone of rectangular pillars
// (not all alike, so that places can be told apart) drawn straight into a grid, and a
// planar laser rendered by ray casting in it.

#include "engine/amcl/likelihood_field.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"

namespace adit::amcl::test {

/// Walls (100, two cells thick) around the pillars and along the zone's edge with unknown rock
/// (-1) behind them, free (0) elsewhere.
core::GridMap pillarMap(double resolution = 0.05);

/// `map` as a survey that saw only within `radius` of `centre` (a short mapping range): every
/// cell farther away is unknown.
core::GridMap surveyedWithin(const core::GridMap& map, const Eigen::Vector2d& centre, double radius);

/// A 270-degree scan at 0.5-degree steps from `laser` (map frame), 30 m range, with
/// Gaussian range noise; beams that hit nothing return +Inf.
core::LaserScan2D renderScan(const LikelihoodField& field, const core::Pose2& laser, double noise, unsigned seed,
                             core::Stamp stamp = {});

}  // namespace adit::amcl::test
