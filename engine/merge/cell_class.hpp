#pragma once
// The three states a merge reasons about: a cell value (-1 or 0..100 percent) is occupied
// at or above the occupied threshold, free at or below the free threshold, unknown
// otherwise (including -1 and the uncertain values in between).

#include <cmath>
#include <cstdint>

#include "engine/merge/merge_params.hpp"

namespace adit::merge {

enum class CellState : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

struct CellClassifier {
  int occ = 65, fr = 25;  ///< [percent]
  explicit CellClassifier(const CellParams& p)
      : occ(static_cast<int>(std::lround(100 * p.occupied_thresh))),
        fr(static_cast<int>(std::lround(100 * p.free_thresh))) {}
  CellState operator()(std::int8_t v) const {
    if (v < 0) return CellState::Unknown;
    if (v >= occ) return CellState::Occupied;
    if (v <= fr) return CellState::Free;
    return CellState::Unknown;
  }
};

}  // namespace adit::merge
