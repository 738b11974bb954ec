#pragma once
// Smooth random functions for the coal roadway and the drone flight: sums of a few
// sinusoids with random wavelengths, amplitudes and phases. Unlike value noise they are
// infinitely differentiable, so curves built from them (the roadway axis, the flight)
// give IMU accelerations without kinks. Deterministic for a seed.

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/sim/noise.hpp"

namespace adit::sim {

class WaveSum {
 public:
  WaveSum() = default;
  /// `count` components with periods log-uniform in [period_min, period_max] (in the
  /// input's units) and amplitudes uniform in [0.5, 1] times period^amplitude_exponent,
  /// scaled so that the amplitudes add up to `bound` (so |value| <= bound everywhere).
  WaveSum(int count, double period_min, double period_max, double amplitude_exponent, double bound,
          std::uint64_t seed) {
    Rng rng(seed);
    double sum = 0;
    for (int i = 0; i < count; ++i) {
      const double period = period_min * std::pow(period_max / period_min, rng.uniform());
      const double a = rng.uniform(0.5, 1.0) * std::pow(period, amplitude_exponent);
      waves_.push_back({a, 2.0 * M_PI / period, rng.uniform(0.0, 2.0 * M_PI)});
      sum += a;
    }
    scale(sum > 0 ? bound / sum : 0.0);
  }

  double value(double x) const {
    double s = 0;
    for (const auto& w : waves_) s += w.amplitude * std::sin(w.k * x + w.phase);
    return s;
  }
  double derivative(double x) const {
    double s = 0;
    for (const auto& w : waves_) s += w.amplitude * w.k * std::cos(w.k * x + w.phase);
    return s;
  }
  void scale(double f) {
    for (auto& w : waves_) w.amplitude *= f;
  }
  /// Sum of |amplitude| * k^order: a bound of the order-th derivative.
  double derivativeBound(int order) const {
    double s = 0;
    for (const auto& w : waves_) s += std::abs(w.amplitude) * std::pow(w.k, order);
    return s;
  }

 private:
  struct Wave {
    double amplitude, k, phase;
  };
  std::vector<Wave> waves_;
};

/// Quintic smooth step on [0, 1] (clamped): zero first and second derivatives at both ends.
inline double quinticStep(double t) {
  if (t <= 0) return 0;
  if (t >= 1) return 1;
  return t * t * t * (t * (6 * t - 15) + 10);
}
/// Integral of quinticStep from 0 to t, for t in [0, 1] (0.5 at t = 1).
inline double quinticStepIntegral(double t) {
  if (t <= 0) return 0;
  if (t >= 1) return 0.5 + (t - 1);
  return t * t * t * t * (2.5 + t * (-3 + t));
}

}  // namespace adit::sim
