#pragma once
// Global relocalization: a branch-and-bound correlative scan match (Olson 2009; Hess et
// al. 2016, Cartographer's fast correlative matcher) of the current beams over the whole
// map. The map's match score per cell, exp(-d^2 / 2 sigma^2) from the distance field, is
// pooled to the search resolution and precomputed at 2^h windows (a window's maximum
// bounds the score of every pose inside it), so that whole blocks of poses are rejected
// at once. Keeps the best `candidates` poses that are distinct (more than 1 m or 15 deg
// apart) and lie in free space: in a room-and-pillar mine many places look alike, so the
// filter is seeded with all of them and driving decides.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::amcl {

class LikelihoodField;
struct RelocalizerParams;

struct Candidate {
  core::Pose2 pose;
  double score = 0;  ///< mean match score of the points (0..1)
};

class GlobalRelocalizer {
 public:
  /// Precomputes the pooled score grids (once per map).
  GlobalRelocalizer(const LikelihoodField& field, const RelocalizerParams& p, double sigma);

  /// Best distinct candidates, best first, each with score >= min_score. `points`: beam end
  /// points in the body frame. `region`: restrict the poses to this box (map frame); empty
  /// box = the whole map.
  std::vector<Candidate> search(const std::vector<Eigen::Vector2d>& points,
                                const Eigen::AlignedBox2d& region = Eigen::AlignedBox2d()) const;

 private:
  struct Level {
    int offset = 0;                   ///< cells of margin on the low side (2^h - 1)
    int w = 0, h = 0;                 ///< including the margin
    std::vector<std::uint8_t> score;  ///< max over the window [x, x + 2^h) x [y, y + 2^h)
  };
  std::uint8_t at(const Level& l, int x, int y) const;

  const RelocalizerParams& p_;
  int w_ = 0, h_ = 0;
  double res_ = 0.1;
  Eigen::Vector2d origin_;
  std::vector<Level> levels_;
  std::vector<std::uint8_t> free_;  ///< search cells whose centre is free in the map
};

}  // namespace adit::amcl
