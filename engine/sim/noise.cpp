#include "engine/sim/noise.hpp"

namespace adit::sim {
namespace {

double lattice(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t seed) {
  const std::uint64_t h = hash3(hashCombine(seed, static_cast<std::uint64_t>(x)), static_cast<std::uint64_t>(y),
                                static_cast<std::uint64_t>(z));
  return 2.0 * uniform01(h) - 1.0;
}

double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace

double valueNoise2(double x, double y, std::uint64_t seed) { return valueNoise3(x, y, 0.0, seed); }

double valueNoise3(double x, double y, double z, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
  const double tx = smooth(x - fx), ty = smooth(y - fy), tz = smooth(z - fz);
  double c[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      c[dz][dy] = lattice(ix, iy + dy, iz + dz, seed) * (1 - tx) + lattice(ix + 1, iy + dy, iz + dz, seed) * tx;
  const double z0 = c[0][0] * (1 - ty) + c[0][1] * ty;
  const double z1 = c[1][0] * (1 - ty) + c[1][1] * ty;
  return z0 * (1 - tz) + z1 * tz;
}

}  // namespace adit::sim
