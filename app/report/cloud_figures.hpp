#pragma once
// The report's 3D figures with VTK offscreen: a point cloud seen from above and from the
// side, coloured by height (with its colour bar and a scale in metres), the trajectory drawn
// over it. Needs an X display (hasDisplay()).

#include <string>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::report {

/// True when VTK can open a render window here (an X display answers).
bool hasDisplay();

enum class CloudView { Top, Side };

/// Writes the view as PNG. The top view leaves out what lies more than `roofCut` above the
/// trajectory's highest point (the roof would hide the floor and walls); <= 0 keeps all.
/// Throws core::Error when the image cannot be written.
void renderCloudView(const std::string& png, const core::PointCloud& cloud, const core::Trajectory& trajectory,
                     CloudView view, const std::string& title, double roofCut = 1.0);

}  // namespace adit::report
