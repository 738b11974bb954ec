#pragma once
// A grid map's cells as an OpenCV image of CellState values (0 unknown, 1 free, 2 occupied),
// row y of the image = row y of the map (no flip), made with one table lookup per cell.

#include <opencv2/core.hpp>

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"

namespace adit::merge {

cv::Mat stateImage(const core::GridMap& m, const CellClassifier& cls);

}  // namespace adit::merge
