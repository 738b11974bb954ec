#include "widgets/color_map.hpp"

#include <algorithm>
#include <cmath>

namespace adit::widgets {
namespace {

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Polynomial fit of Google's Turbo (A. Mikhailov, 2019).
Rgb turbo(double x) {
  const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
  const double r =
      0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 - 152.94239396 * x4 + 59.28637943 * x5;
  const double g = 0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 + 4.27729857 * x4 + 2.82956604 * x5;
  const double b =
      0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 - 89.90310912 * x4 + 27.34824973 * x5;
  return {byte(r), byte(g), byte(b)};
}

// Polynomial fit of matplotlib's Viridis.
Rgb viridis(double t) {
  const double c[7][3] = {{0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
                          {0.1050930431085774, 1.404613529898575, 1.384590162594685},
                          {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
                          {-4.634230498983486, -5.799100973351585, -19.33244095627987},
                          {6.228269936347081, 14.17993336680509, 56.69055260068105},
                          {4.776384997670288, -13.74514537774601, -65.35303263337234},
                          {-5.435455855934631, 4.645852612178535, 26.3124352495832}};
  double v[3];
  for (int k = 0; k < 3; ++k) {
    double acc = c[6][k];
    for (int i = 5; i >= 0; --i) acc = c[i][k] + t * acc;
    v[k] = acc;
  }
  return {byte(v[0]), byte(v[1]), byte(v[2])};
}

}  // namespace

Rgb colorAt(ColorMapKind kind, double t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  switch (kind) {
    case ColorMapKind::Turbo: return turbo(t);
    case ColorMapKind::Viridis: return viridis(t);
    case ColorMapKind::Grey: break;
  }
  const std::uint8_t g = byte(0.15 + 0.85 * t);
  return {g, g, g};
}

}  // namespace adit::widgets
