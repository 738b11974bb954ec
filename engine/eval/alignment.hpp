#pragma once
// Aligning an estimated trajectory onto its reference, as evo does: Umeyama's (1991)
// least-squares similarity between the associated positions (SE(3): scale fixed at 1;
// Sim(3): with scale), "origin" (the estimate's first pose moved onto the reference's
// first pose, evo's align_origin), or none.

#include <optional>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::eval {

enum class AlignMode { None, Origin, SE3, Sim3 };

/// "none" | "origin" | "se3" | "sim3"; throws std::invalid_argument otherwise.
AlignMode alignModeOf(const std::string& name);
const char* toString(AlignMode mode);

/// x -> scale * rotation * x + translation.
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;

  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
  /// The pose moved by this similarity: orientation rotation * R, position (*this) * t (as
  /// evo's scale() then transform()).
  core::Pose3 apply(const core::Pose3& pose) const;
};

/// Umeyama: the similarity minimising sum |dst_i - (s R src_i + t)|^2 (s = 1 unless
/// with_scale), R a proper rotation. Columns are points. nullopt when the points are
/// degenerate (fewer than two, all equal, or all on one line: the cross-covariance has
/// rank < 2, as evo's check) or the sizes differ.
std::optional<Similarity> umeyama(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, bool with_scale);

/// evo's align_origin: ref0 * est0^-1 (scale 1).
Similarity originAlignment(const core::Pose3& ref0, const core::Pose3& est0);

/// The similarity that maps `est` onto `ref` (associated pose lists of equal size) for
/// `mode`. Throws core::Error naming est_name when the alignment is degenerate.
Similarity alignmentOf(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, AlignMode mode,
                       const std::string& est_name = "estimate");

/// Applies `s` to every pose.
std::vector<core::Pose3> applyAlignment(const Similarity& s, const std::vector<core::Pose3>& poses);

}  // namespace adit::eval
