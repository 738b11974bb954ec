#pragma once
// Internal to engine/review: a grid map as OpenCV masks (occupied, free, unknown; 255 where
// true, row y = the map's row y), and a mask's region back as a finding's outline in map
// coordinates.

#include <opencv2/core.hpp>

#include "engine/core/grid_map.hpp"
#include "engine/review/finding.hpp"
#include "engine/review/review_params.hpp"

namespace adit::review {

struct CellMasks {
  cv::Mat occupied, free, unknown;  // CV_8U
};

CellMasks cellMasks(const core::GridMap& map, const ReviewParams& p);

/// A disc of `radius` cells, for dilation.
cv::Mat disc(int radius);

/// Fills the finding's polygon (the outer contour of the mask's largest blob, simplified)
/// and its bounding box (of the whole mask) in map coordinates.
void outline(Finding& f, const cv::Mat& mask, const core::GridMap& map);

/// The cells of the polygons (map coordinates) and `margin` cells around them.
cv::Mat polygonMask(const std::vector<std::vector<Eigen::Vector2d>>& polygons, const core::GridMap& map, int margin);

/// [m^2] of a count of cells.
double areaOf(int cells, const core::GridMap& map);

}  // namespace adit::review
