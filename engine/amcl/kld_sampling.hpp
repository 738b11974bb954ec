#pragma once
// KLD-sampling (Fox 2003): how many particles keep the KL distance between the sample
// and the true posterior below err with probability 1 - delta, given the number k of
// histogram bins with support:
//   n = (k - 1) / (2 err) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) * z)^3,
// z the upper 1 - delta quantile of the standard normal. ROS / nav2 AMCL pass their
// `pf_z` (0.99) in as z itself; kld_z_mode "ros" reproduces that.

#include <cstddef>
#include <string>

namespace adit::amcl {

/// Upper quantile of the standard normal: P(Z <= z) = p (0.99 -> 2.3263).
double normalQuantile(double p);

/// The z that enters the formula for kld_z under kld_z_mode ("quantile" | "ros").
double kldZ(double kldZ, const std::string& mode);

/// Fox's bound for k occupied bins (k <= 1 gives the minimum: 0 here, the caller clamps).
double kldSampleCount(std::size_t k, double err, double z);

}  // namespace adit::amcl
