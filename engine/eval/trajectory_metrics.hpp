#pragma once
// APE and RPE with the definitions of the evo package (evo/core/metrics.py), on
// associated and aligned pose lists (ref[i] and est[i] belong to the same time):
//  * APE: translation part |t_est - t_ref| [m]; rotation angle of R_ref^T R_est [deg];
//    full transformation |est^-1 ref - I|_F (dimensionless).
//  * RPE: for pose pairs (i, j), E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j) with Q the reference and
//    P the estimate; translation part |t_E| [m], rotation angle of R_E [deg], full |E - I|_F.
//    Pairs as evo's consecutive pairs (all_pairs = False): every delta frames, or every
//    delta metres of path.

#include <cstddef>
#include <utility>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/eval/statistics.hpp"

namespace adit::eval {

enum class PoseRelation { TranslationPart, RotationAngleDeg, FullTransformation };
const char* toString(PoseRelation r);
/// "m", "deg" or "" (full transformation).
const char* unitOf(PoseRelation r);

struct MetricResult {
  Statistics stats;
  std::vector<double> errors;      ///< one per pose (APE) or per pair (RPE)
  std::vector<std::size_t> index;  ///< APE: the pose index; RPE: the pair's second index (evo's delta_ids)
};

/// Throws std::invalid_argument when the lists are empty or differ in size.
MetricResult ape(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, PoseRelation relation);

enum class DeltaUnit { Frames, Meters };
using IdPairs = std::vector<std::pair<std::size_t, std::size_t>>;

/// evo's filter_pairs_by_index / filter_pairs_by_path with all_pairs = False. Frames:
/// (0, d), (d, 2d), ...; delta must be a whole number >= 1. Metres: the poses at which
/// the path travelled since the previous kept pose reaches delta are kept (as in evo the
/// first kept pose is the first one delta along the path, not pose 0), and consecutive
/// kept poses form the pairs. May be empty.
IdPairs rpePairs(const std::vector<core::Pose3>& poses, double delta, DeltaUnit unit);

/// Throws std::invalid_argument when the lists differ in size or `pairs` is empty.
MetricResult rpe(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, const IdPairs& pairs,
                 PoseRelation relation);

}  // namespace adit::eval
