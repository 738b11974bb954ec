#include "engine/review/cell_masks.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace adit::review {

CellMasks cellMasks(const core::GridMap& map, const ReviewParams& p) {
  const int occ = static_cast<int>(std::lround(100 * p.occupied_thresh));
  const int fr = static_cast<int>(std::lround(100 * p.free_thresh));
  CellMasks m;
  m.occupied = cv::Mat::zeros(map.height, map.width, CV_8U);
  m.free = cv::Mat::zeros(map.height, map.width, CV_8U);
  m.unknown = cv::Mat::zeros(map.height, map.width, CV_8U);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int v = map.at(x, y);
      cv::Mat& target = v < 0 ? m.unknown : v >= occ ? m.occupied : v <= fr ? m.free : m.unknown;
      target.at<std::uint8_t>(y, x) = 255;
    }
  return m;
}

cv::Mat disc(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

cv::Mat polygonMask(const std::vector<std::vector<Eigen::Vector2d>>& polygons, const core::GridMap& map, int margin) {
  cv::Mat mask = cv::Mat::zeros(map.height, map.width, CV_8U);
  for (const auto& poly : polygons) {
    std::vector<cv::Point> pts;
    for (const Eigen::Vector2d& v : poly)
      pts.emplace_back(static_cast<int>(std::floor((v.x() - map.origin.x) / map.resolution)),
                       static_cast<int>(std::floor((v.y() - map.origin.y) / map.resolution)));
    if (pts.size() >= 3) cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, 255);
  }
  if (margin > 0) cv::dilate(mask, mask, disc(margin));
  return mask;
}

double areaOf(int cells, const core::GridMap& map) { return cells * map.resolution * map.resolution; }

void outline(Finding& f, const cv::Mat& mask, const core::GridMap& map) {
  const double res = map.resolution;
  const cv::Rect box = cv::boundingRect(mask);
  f.x_min = map.origin.x + box.x * res, f.y_min = map.origin.y + box.y * res;
  f.x_max = f.x_min + box.width * res, f.y_max = f.y_min + box.height * res;
  std::vector<std::vector<cv::Point>> contours;
  cv::Mat work = mask.clone();
  cv::findContours(work, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const std::vector<cv::Point>* best = nullptr;
  for (const auto& c : contours)
    if (!best || cv::contourArea(c) > cv::contourArea(*best)) best = &c;
  f.polygon.clear();
  if (!best) return;
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*best, simple, 1.0, true);
  // Cell corners: a contour point (x, y) is the cell; its outline runs along the cell edge.
  for (const cv::Point& pt : simple)
    f.polygon.emplace_back(map.origin.x + (pt.x + 0.5) * res, map.origin.y + (pt.y + 0.5) * res);
}

}  // namespace adit::review
