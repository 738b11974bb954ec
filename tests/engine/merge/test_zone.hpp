#pragma once
// Fixtures of the merge tests: the simulator's true maps of a small room-and-pillar zone
// blasted six times (states 0..6; cached per state for the test program), and update maps
// made from them the way a short update drive would see the area: cells within a radius
// of the new face only, wall gaps, walls one cell off, speckle, expressed in a frame whose
// origin is the drive's start (as a SLAM map of the drive would be).

#include <Eigen/Core>
#include <vector>

#include "engine/core/grid_map.hpp"

namespace adit::test {

/// Headings blasted by state 1..6: N2, N3, E1, N2 (again), W1, N4, 6 m each.
const core::GridMap& zoneTruth(int state);
/// The face centre of the heading blasted by blast k (1..6) and its direction of advance, after it.
void blastFace(int k, Eigen::Vector2d& centre, Eigen::Vector2d& direction);

struct Damage {
  double radius = 14;        ///< [m] around the centre that the drive mapped
  double wall_drop = 0.03;   ///< share of wall cells missing
  double wall_shift = 0.10;  ///< share of wall cells one cell off
  double speckle = 0.001;    ///< share of free cells reported occupied
  unsigned seed = 1;
};

/// The part of `truth` an update drive around `centre` mapped, damaged, in the frame of the
/// drive's start pose `start` (given in the truth's frame): B with T_truth_from_B = start.
core::GridMap updateMap(const core::GridMap& truth, const Eigen::Vector2d& centre, const core::Pose2& start,
                        const Damage& d = {});

/// Cells of the truth frame within `radius` of `centre` (what updateMap keeps), as a mask.
std::vector<bool> observedMask(const core::GridMap& truth, const Eigen::Vector2d& centre, double radius);

}  // namespace adit::test
