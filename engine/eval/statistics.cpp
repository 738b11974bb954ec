#include "engine/eval/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/percentile.hpp"

namespace adit::eval {

Statistics computeStatistics(const std::vector<double>& errors) {
  if (errors.empty()) throw std::invalid_argument("computeStatistics: no errors");
  Statistics s;
  s.count = errors.size();
  const double n = static_cast<double>(s.count);
  double sum = 0;
  s.min = errors.front();
  s.max = errors.front();
  for (double e : errors) {
    sum += e;
    s.sse += e * e;
    s.min = std::min(s.min, e);
    s.max = std::max(s.max, e);
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(s.sse / n);
  double var = 0;  // two-pass: no cancellation when the mean is large
  for (double e : errors) var += (e - s.mean) * (e - s.mean);
  s.std = std::sqrt(var / n);

  s.median = core::percentile(errors, 0.5);
  return s;
}

}  // namespace adit::eval
