#pragma once
// The particles of the filter and what is done to the set as a whole: normalising,
// the effective sample size, the KLD-sampling particle count, systematic (low-variance)
// resampling in O(N), and the pose estimate: the weighted mean and covariance of the
// heaviest cluster of connected histogram bins (as ROS AMCL reports it).

#include <Eigen/Core>
#include <cstddef>
#include <random>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::amcl {

struct FilterParams;

struct Particle {
  double x = 0, y = 0, yaw = 0;  ///< pose of the vehicle's base in the map frame
  double w = 0;                  ///< weight
};

struct PoseEstimate {
  core::Pose2 pose;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  ///< x, y, yaw
  double cluster_weight = 0;                      ///< share of the weight in the best cluster
  int clusters = 0;
  double stdXy() const { return std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1))); }  ///< position std (both axes)
  double stdYaw() const { return std::sqrt(std::max(0.0, cov(2, 2))); }
};

class ParticleSet {
 public:
  std::vector<Particle>& particles() { return p_; }
  const std::vector<Particle>& particles() const { return p_; }
  std::size_t size() const { return p_.size(); }

  /// Sets every weight to 1/N.
  void setUniform();
  /// Scales the weights to sum to one; returns the sum before (0: all weights were zero,
  /// and they are reset to uniform).
  double normalize();
  /// 1 / sum(w^2) of normalised weights.
  double effectiveSampleSize() const;
  /// Fox's particle count for the current (normalised) weights, clamped to [min, max]. The
  /// bins a systematic comb of n teeth hits are expected to number k(n) = sum_b min(1, n w_b)
  /// (w_b: a bin's weight); n = kld(k(n)) is solved by a few fixed-point steps.
  std::size_t kldCount(const FilterParams& p, double z) const;
  /// Systematic resampling to n particles (one random offset, n evenly spaced teeth over the
  /// cumulative weights); the new weights are uniform.
  void resample(std::size_t n, std::mt19937_64& rng);
  /// Weighted mean and covariance of the heaviest cluster (bins of bin_xy x bin_yaw that touch).
  PoseEstimate estimate(const FilterParams& p) const;

 private:
  std::vector<Particle> p_, scratch_;
};

}  // namespace adit::amcl
