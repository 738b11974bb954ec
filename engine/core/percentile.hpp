#pragma once
// The q-quantile of a list of values: the one definition behind every median and p95 we
// report (timings, localization and map errors, trajectory statistics).

#include <vector>

namespace adit::core {

/// The q-quantile of `v` by linear interpolation between the closest ranks (numpy's default,
/// Hyndman and Fan's type 7): with v sorted and h = q (n - 1),
/// v[floor h] + (h - floor h) (v[floor h + 1] - v[floor h]). q is clamped to [0, 1] (0 the
/// minimum, 0.5 the median, 1 the maximum); an empty list gives 0.
double percentile(std::vector<double> v, double q);

}  // namespace adit::core
