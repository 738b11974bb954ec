#pragma once
// The q-quantile of a list of values (nearest rank, rounded), for timing summaries.

#include <algorithm>
#include <cmath>
#include <vector>

namespace adit::core {

/// 0 for an empty list; q in [0, 1] (0.5 the median, 1 the maximum).
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double rank = std::floor(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), rank))];
}

}  // namespace adit::core
