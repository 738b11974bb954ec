#pragma once
// Images of a grid map for the grid view, one pixel per cell, top row = highest y (as
// map_server images): occupancy in grey levels (free white, occupied black, unknown a
// blue-grey), probability in the Turbo colour map (unknown transparent), and an overlay
// that shows only the occupied cells of another map version in one colour.

#include <QColor>
#include <QImage>
#include <QTransform>

#include "engine/core/grid_map.hpp"

namespace adit::widgets {

/// Colour of unknown cells in the occupancy image.
inline const QColor kUnknownCell(196, 203, 214);

QImage occupancyImage(const core::GridMap& map);
QImage probabilityImage(const core::GridMap& map);
/// Cells with occupancy >= threshold [%] in `colour`, all others transparent.
QImage overlayImage(const core::GridMap& map, const QColor& colour, int threshold = 65);
/// Maps image pixel coordinates to world coordinates [m] (y up).
QTransform imageToWorld(const core::GridMap& map);

}  // namespace adit::widgets
