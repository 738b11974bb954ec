#pragma once
// The merge rule of a map update: inside the area the update map B observed (its free and
// occupied cells), B's knowledge replaces A's (free where rock was blasted away, occupied
// for the new walls); everywhere else A is kept cell for cell; unknown (and uncertain)
// cells of B never overwrite anything. Both maps must already be on the same frame.

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"

namespace adit::merge {

struct MergeStats {
  std::size_t observed = 0;        ///< cells B knows
  std::size_t replaced = 0;        ///< cells A knew whose value B changed
  std::size_t added = 0;           ///< cells A did not know that B filled in
  std::size_t kept = 0;            ///< cells taken from A (B did not observe them)
  std::size_t kept_differing = 0;  ///< of those, cells not identical to A (always 0: a check)
};

/// C = B where B knows the cell, else A. Throws std::invalid_argument when the frames differ.
core::GridMap mergeMaps(const core::GridMap& a, const core::GridMap& b, const CellClassifier& cls, MergeStats* stats);

}  // namespace adit::merge
