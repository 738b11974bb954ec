#pragma once
// engine/merge: map updates after blasting (the room-and-pillar paper's Algorithm 1).
// MapMerger takes the current map A and an update map B of the changed area (built with
// the same pipeline from a short drive) with the vehicle's localization at the start of
// the update as the initial guess, and
//   1. aligns B to A (align.hpp: coarse-to-fine ECC on blurred wall images; refused when
//      the correlation is low or the correction implausible),
//   2. puts both on A's cell grid, grown to cover B (regrid.hpp; other resolutions are
//      re-gridded and noted),
//   3. cleans B (clean.hpp: close, then drop occupied components < 3 cells),
//   4. merges (merge_rule.hpp: what B observed replaces A, the rest of A is kept as is),
//   5. outlines what changed and measures the agreement on the rest of the overlap
//      (map_diff.hpp; a low omega there refuses the merge: a bad alignment, not a blast).
// A is never modified. versions.hpp keeps the history; merge_report.hpp writes diff.json
// and the PNG.

#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/core/progress.hpp"
#include "engine/merge/align.hpp"
#include "engine/merge/clean.hpp"
#include "engine/merge/map_diff.hpp"
#include "engine/merge/merge_params.hpp"
#include "engine/merge/merge_rule.hpp"
#include "engine/merge/regrid.hpp"

namespace adit::merge {

struct MergeResult {
  Alignment alignment;
  std::vector<std::string> notes;  ///< things the user should know (re-gridding, ...)
  bool refused = false;
  std::string reason;                   ///< why it was refused
  Frame frame;                          ///< C's frame
  double update_box[4] = {0, 0, 0, 0};  ///< [m] x_min, y_min, x_max, y_max of B's known cells, placed
  CleanStats clean;
  MergeStats merge;
  MapDiff diff;
  core::GridMap c;           ///< the merged map (empty when refused)
  core::GridMap b_on_frame;  ///< the cleaned update on C's frame (for reports)
  double seconds = 0;        ///< align + merge + diff
};

class MapMerger {
 public:
  explicit MapMerger(MergeParams p = {}) : p_(std::move(p)) {}

  /// Throws core::Error naming aName / bName for bad input: an empty map, B without walls,
  /// B placed entirely outside A, a rotated origin of A. `evenIfRefused`: a refused result is
  /// still merged (refused and reason stay set: an engineer accepts it after looking at it).
  MergeResult merge(const core::GridMap& a, const core::GridMap& b, const core::Pose2& initial,
                    const std::string& aName = "A", const std::string& bName = "B", core::Progress* progress = nullptr,
                    bool evenIfRefused = false) const;

  const MergeParams& params() const { return p_; }

 private:
  MergeParams p_;
};

}  // namespace adit::merge
