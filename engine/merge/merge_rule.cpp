#include "engine/merge/merge_rule.hpp"

#include <stdexcept>

namespace adit::merge {

core::GridMap mergeMaps(const core::GridMap& a, const core::GridMap& b, const CellClassifier& cls, MergeStats* stats) {
  if (a.width != b.width || a.height != b.height || a.resolution != b.resolution)
    throw std::invalid_argument("mergeMaps: the maps are not on the same frame");
  core::GridMap c = a;
  MergeStats st;
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    const CellState sb = cls(b.cells[i]);
    if (sb == CellState::Unknown) {
      ++st.kept;
      st.kept_differing += c.cells[i] != a.cells[i];  // a self-check: always 0
      continue;
    }
    ++st.observed;
    const CellState sa = cls(a.cells[i]);
    if (sa == CellState::Unknown)
      ++st.added;
    else if (a.cells[i] != b.cells[i])
      ++st.replaced;
    c.cells[i] = b.cells[i];
  }
  if (stats) *stats = st;
  return c;
}

}  // namespace adit::merge
