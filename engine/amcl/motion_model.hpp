#pragma once
// Odometry motion models (Thrun et al., Probabilistic Robotics 5.4, in nav2's form): the
// odometry's relative motion between two updates is applied to every particle with noise
// drawn from the alphas.
//   diff   rotate - translate - rotate, nav2's "corrected" differential model: the rotation
//          noise is measured from the nearer of forward and reverse, so driving backwards
//          (an LHD reverses half of its cycle) is not taken for a half turn.
//   omni   translation, strafe (alpha5) and rotation, for holonomic platforms.
// Which body's odometry: the body whose frame the odometry reports (child_frame_id), which
// is the body the filter estimates. On the articulated LHD that is the rear body: it carries
// the drive-line encoder and both 2D LiDARs.

#include <random>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::amcl {

struct MotionParams;
struct Particle;

struct Alphas {
  double a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0;
  /// Largest share of the wheel travel that slip may have lost: each particle's travel is
  /// scaled by 1 - slip * u, u uniform in [0, 1] (0: none). While the bucket pushes into a
  /// pile the wheels only ever report too much travel, never too little.
  double slip = 0;
};

/// The alphas of the parameters, with alpha3 replaced while loading, all scaled by `gain`.
Alphas alphasOf(const MotionParams& p, double alpha3, double gain);

/// Moves every particle by the odometry step from `before` to `after` (both odometry-frame
/// poses of the body), with noise.
void applyMotion(const std::string& model, const Alphas& a, const core::Pose2& before, const core::Pose2& after,
                 std::vector<Particle>& particles, std::mt19937_64& rng);

}  // namespace adit::amcl
