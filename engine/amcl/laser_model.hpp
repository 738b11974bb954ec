#pragma once
// Measurement models: how well a particle's pose explains the beams of an update.
//   likelihood field  each beam end looked up in the precomputed field (max readings skipped)
//   beam model        the expected range ray-cast in the map per particle and beam, mixed
//                     from hit, short (lambda_short), max (z_max) and random readings
// The beams combine as nav2's p = 1 + sum(pz^3) or as a tempered product (laser.combination),
// multiplied into the weights. Each returns the fit of the best particle: its mean pz^3
// (cubic_sum) or geometric-mean pz (log_product), which augmented MCL averages.
// Also the scan-to-map agreement used to detect delocalization.

#include <vector>

#include "engine/core/pose.hpp"

namespace adit::amcl {

class LikelihoodField;
struct BeamSet;
struct LaserParams;
struct Particle;

double weighLikelihoodField(const LikelihoodField& field, const BeamSet& beams, const LaserParams& p,
                            std::vector<Particle>& particles);
double weighBeamModel(const LikelihoodField& field, const BeamSet& beams, const LaserParams& p,
                      std::vector<Particle>& particles);

struct Agreement {
  double share = 0;    ///< of the returns that end within near_wall of an occupied cell
  double off_map = 0;  ///< share of returns that end off the map or in unknown cells
  /// The agreeing share of the returns the map can judge: a return that reaches unknown space
  /// without crossing a mapped wall neither confirms nor refutes the pose (a map surveyed with a
  /// 12 m mapping range, seen by a laser that reaches 56 m, leaves 30 % of the returns there at
  /// the right pose), while one that ends in unknown rock behind a wall still counts against
  /// it. 0 when more than half of the returns cannot be judged.
  double judged = 0;
};
/// At one pose of the body; max readings are left out.
Agreement scanAgreement(const LikelihoodField& field, const BeamSet& beams, const core::Pose2& pose, double nearWall);

/// Share of the returns that pass through a mapped wall (measured range longer than the ray
/// cast in the map by more than `margin`), at one pose. Things the map lacks (a parked
/// machine, a full bucket, a curtain) only shorten beams; a wrong pose makes beams cross walls.
double throughWallShare(const LikelihoodField& field, const BeamSet& beams, const core::Pose2& pose, double margin);

}  // namespace adit::amcl
