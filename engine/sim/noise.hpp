#pragma once
// Deterministic randomness for the simulator. Every random number is a pure function of
// (seed, stream, index), so that results do not depend on thread scheduling or on the
// order in which sensors are simulated: the same scenario and seed give the same bag.

#include <cmath>
#include <cstdint>

namespace adit::sim {

/// SplitMix64 finaliser: a good 64-bit mix of its input.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

inline std::uint64_t hashCombine(std::uint64_t a, std::uint64_t b) {
  return mix64(a ^ (mix64(b) + 0x632BE59BD9B4E019ULL));
}
inline std::uint64_t hash3(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return hashCombine(hashCombine(a, b), c);
}

/// Uniform in [0, 1) from a hash.
inline double uniform01(std::uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

/// Standard normal from two hashes (Box-Muller).
inline double gaussian(std::uint64_t h) {
  const double u1 = std::max(uniform01(h), 1e-300);
  const double u2 = uniform01(mix64(h + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

/// A sequential generator for code that draws many numbers in a fixed order.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(mix64(seed)) {}
  std::uint64_t next() { return mix64(state_++); }
  double uniform() { return uniform01(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double gaussian() { return adit::sim::gaussian(next()); }

 private:
  std::uint64_t state_;
};

/// Smooth value noise in 2D / 3D, roughly in [-1, 1], with features of size ~1 in its
/// input units (scale the input to choose the wavelength).
double valueNoise2(double x, double y, std::uint64_t seed);
double valueNoise3(double x, double y, double z, std::uint64_t seed);

}  // namespace adit::sim
