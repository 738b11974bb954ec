#pragma once
// Summary statistics of a list of errors, as evo reports them: rmse, mean, median
// (core::percentile at 0.5: the mean of the two middle values for an even count, as
// numpy.median), std (population, as numpy.std), min, max and sse (sum of squares).

#include <cstddef>
#include <vector>

namespace adit::eval {

struct Statistics {
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0, sse = 0;
  std::size_t count = 0;
};

/// Throws std::invalid_argument when `errors` is empty.
Statistics computeStatistics(const std::vector<double>& errors);

}  // namespace adit::eval
