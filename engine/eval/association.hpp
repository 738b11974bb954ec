#pragma once
// Timestamp association of an estimate with a reference, as evo's
// sync.associate_trajectories: the stamps of the shorter trajectory are matched to the
// nearest stamp of the longer one (after adding `offset` to the estimate's stamps) when
// they differ by at most `max_diff`. Unlike evo, pairs are one-to-one: when two stamps
// pick the same partner the closer pair stays. Pairs keep the time order.

#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/trajectory.hpp"

namespace adit::eval {

struct AssociationParams {
  double max_diff = 0.01;  ///< [s] largest stamp difference of a pair
  double offset = 0.0;     ///< [s] added to the estimate's stamps before matching
  int min_pairs = 3;       ///< fewer pairs than this is an error

  template <class V>
  void visit(V& v) {
    v.field("max_diff", max_diff, {"s", "largest time difference of an associated pair", 0, 1e6});
    v.field("offset", offset, {"s", "added to the estimate's stamps before matching", -1e9, 1e9});
    v.field("min_pairs", min_pairs, {"", "fewest associated poses accepted", 1, 1e9});
  }
};

/// Index pairs into the reference and the estimate, in time order.
struct Association {
  std::vector<std::size_t> ref_index, est_index;
  std::size_t size() const { return ref_index.size(); }
};

/// Names appear in error messages (the files the trajectories came from). Throws
/// core::Error naming the estimate when either trajectory is empty, when the spans do
/// not overlap (both spans are given), or when fewer than min_pairs pairs are found.
Association associate(const core::Trajectory& ref, const core::Trajectory& est, const AssociationParams& params,
                      const std::string& ref_name = "reference", const std::string& est_name = "estimate");

}  // namespace adit::eval
