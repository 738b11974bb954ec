#pragma once
// Cleaning of the update map before it is merged (the paper's Algorithm 1): a
// morphological close of the occupied cells (fills the gaps a wall gets when it is
// resampled or seen at a grazing angle), then removal of occupied connected components
// (8-connected) smaller than min_component cells (speckle from dust, people, the
// vehicle's own bucket). Cells the close adds become occupied (100); dropped speckle
// becomes free when a free cell touches it, unknown otherwise.

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"

namespace adit::merge {

struct CleanStats {
  std::size_t closed = 0;   ///< cells the close made occupied
  std::size_t dropped = 0;  ///< occupied cells removed as small components
  std::size_t components_dropped = 0;
};

CleanStats cleanMap(core::GridMap& m, const CleanParams& p, const CellClassifier& cls);

}  // namespace adit::merge
