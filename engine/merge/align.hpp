#pragma once
// Registration of an update map B to the current map A (the paper's Algorithm 1): the
// transform A_from_B that maximises the correlation of the two maps' Gaussian-blurred wall
// images, found coarse to fine (an image pyramid from `coarsest_cell` down to
// `finest_cell`, blur shrinking with it) by OpenCV's ECC (findTransformECC, Euclidean
// motion), starting from the vehicle's localization at the start of the update drive.
// Only the cells both maps know take part (grown by two blur widths, so that walls on the edge
// of the known ground count; the update's new ground is rock in A and left out), and only a
// window of A around where the guess puts B.
// ECC's basin is a few blur widths, so the coarsest level first tries the guess turned by
// multiples of `yaw_step_deg` within +- max_correction_deg (about B's centre) and continues
// from the best of them. Levels over a megapixel run the same ECC iteration on the pixels
// near walls only (sparse_ecc.hpp). The correlation reported (and tested against
// min_correlation) is the zero-mean normalised correlation of the blurred wall images over
// the pixels near walls at the finest level, whatever the map size.
//
// The result is refused (refused = true, reason says why) when ECC does not converge, when
// the final correlation is below min_correlation and the walls do not agree both ways (the
// correlation of blurred images also drops with walls drawn thinner or sparser than A's; the
// distance of each map's walls to the other's does not), when the walls both maps know do not
// pin the shift in every direction (a straight stretch: the result there is wherever the guess
// put it, below min_conditioning), when less than min_overlap of what B
// observed lies on ground A knows (the correlation only sees that part: a look-alike place
// can score well on a small overlap), or when it moved B farther from the guess
// than max_correction / max_correction_deg (a localization is never that wrong; a pillar
// layout repeats, so a far optimum is a look-alike, not the truth). The workstation then
// offers manual alignment.

#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"
#include "engine/merge/merge_params.hpp"

namespace adit::merge {

struct AlignLevel {
  double cell = 0;         ///< [m]
  double correlation = 0;  ///< ECC correlation reached at this level
  double seconds = 0;
};

struct Alignment {
  core::Pose2 initial;     ///< the guess A_from_B
  core::Pose2 a_from_b;    ///< the result (the guess when ECC failed)
  double correlation = 0;  ///< at the finest level
  double shift = 0;        ///< [m] how far the result moved B's centre from the guess
  double turn_deg = 0;     ///< how far it turned B from the guess
  double overlap = 0;      ///< share of B's observed ground (grown) that A knows, at the result
  /// Both-way wall agreement at the result: the share of B's walls (where A knows the ground)
  /// within wall_agreement_tolerance of an A wall, and of A's walls (where B knows it) of a B wall.
  double walls_b_on_a = 0, walls_a_on_b = 0;
  /// How well the walls both maps know pin the shift: the smaller over the larger eigenvalue of
  /// the structure tensor of A's blurred walls there (about 0 along a straight stretch).
  double conditioning = 0;
  double weak_direction_deg = 0;  ///< the direction the shift is least pinned in
  std::vector<AlignLevel> levels;
  bool refused = false;
  std::string reason;  ///< why it was refused ("" if not)
  double seconds = 0;
};

/// Throws core::Error naming `bName` when B has fewer than min_wall_cells occupied cells, and
/// naming `aName` when the guess puts B's known cells entirely outside A.
Alignment alignMaps(const core::GridMap& a, const core::GridMap& b, const core::Pose2& initial, const AlignParams& p,
                    const CellClassifier& cls, const std::string& aName = "A", const std::string& bName = "B");

}  // namespace adit::merge
