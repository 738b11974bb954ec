#include "engine/core/percentile.hpp"

#include <algorithm>
#include <cmath>

namespace adit::core {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double h = (q > 0 ? std::min(q, 1.0) : 0.0) * static_cast<double>(v.size() - 1);  // a NaN q counts as 0
  const double below = std::floor(h);
  const auto i = static_cast<std::size_t>(below);
  const double frac = h - below;
  if (frac == 0 || i + 1 >= v.size()) return v[i];
  return v[i] + frac * (v[i + 1] - v[i]);
}

}  // namespace adit::core
