#pragma once
// Colour maps shared by the 3D view and the grid view: Turbo for height (the rainbow of
// the papers' point-cloud figures, perceptually smoother than jet), a grey ramp for
// intensity and Viridis for time along a trajectory. Plain C++, no Qt or VTK.

#include <cstdint>

namespace adit::widgets {

enum class ColorMapKind { Turbo, Grey, Viridis };

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// t in [0, 1] (clamped).
Rgb colorAt(ColorMapKind kind, double t);

}  // namespace adit::widgets
