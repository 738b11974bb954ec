#include "engine/merge/map_diff.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace adit::merge {

MapDiff diffMaps(const core::GridMap& a, const core::GridMap& b, const DiffParams& p, const CellClassifier& cls) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("diffMaps: the maps are not on the same frame");
  const int w = a.width, h = a.height;
  const double res = a.resolution;
  MapDiff d;
  cv::Mat changed = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    auto* row = changed.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const CellState sb = cls(b.at(x, y));
      if (sb != CellState::Unknown && sb != cls(a.at(x, y))) {
        row[x] = 255;
        ++d.changed_cells;
      }
    }
  }
  // Regions: grown back from the part of the change an opening keeps, within the change.
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(p.open_size, p.open_size));
  cv::Mat core, grown, region;
  cv::morphologyEx(changed, core, cv::MORPH_OPEN, k);
  cv::dilate(core, grown,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * p.open_size + 1, 2 * p.open_size + 1)));
  region = (grown & changed) | core;
  cv::morphologyEx(region, region, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  region &= grown;

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(region, labels, stats, centroids, 8, CV_32S);
  const double minCells = p.min_area / (res * res);
  std::vector<int> index(static_cast<std::size_t>(n), -1);
  cv::Mat kept = cv::Mat::zeros(h, w, CV_8U);
  for (int l = 1; l < n; ++l) {
    if (stats.at<int>(l, cv::CC_STAT_AREA) < minCells) continue;
    index[static_cast<std::size_t>(l)] = static_cast<int>(d.regions.size());
    ChangeRegion r;
    const int x = stats.at<int>(l, cv::CC_STAT_LEFT), y = stats.at<int>(l, cv::CC_STAT_TOP);
    r.x_min = a.origin.x + x * res, r.y_min = a.origin.y + y * res;
    r.x_max = r.x_min + stats.at<int>(l, cv::CC_STAT_WIDTH) * res;
    r.y_max = r.y_min + stats.at<int>(l, cv::CC_STAT_HEIGHT) * res;
    d.regions.push_back(r);
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0 || index[static_cast<std::size_t>(l)] < 0) continue;
      kept.at<std::uint8_t>(y, x) = 255;
      if (!changed.at<std::uint8_t>(y, x)) continue;
      ChangeRegion& r = d.regions[static_cast<std::size_t>(index[static_cast<std::size_t>(l)])];
      r.area += res * res;
      const CellState sa = cls(a.at(x, y)), sb = cls(b.at(x, y));
      if (sb == CellState::Occupied)
        ++r.new_walls;
      else if (sa == CellState::Occupied)
        ++r.opened;
      else
        ++r.new_free;
    }
  // Outlines: one external contour per region (the largest, if a region has several pieces).
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(kept, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<double> best(d.regions.size(), -1);
  for (const auto& c : contours) {
    const int l = labels.at<int>(c.front());
    const int i = l > 0 ? index[static_cast<std::size_t>(l)] : -1;
    if (i < 0) continue;
    const double area = std::abs(cv::contourArea(c)) + static_cast<double>(c.size());
    if (area <= best[static_cast<std::size_t>(i)]) continue;
    best[static_cast<std::size_t>(i)] = area;
    auto& poly = d.regions[static_cast<std::size_t>(i)].polygon;
    poly.clear();
    for (const auto& q : c) poly.emplace_back(a.origin.x + (q.x + 0.5) * res, a.origin.y + (q.y + 0.5) * res);
  }
  for (const auto& r : d.regions) d.changed_area += r.area;

  // Agreement on the overlap outside the change: a blast opens new ground where A knew rock
  // (A unknown, B free); what A knew next to that (the old face) may differ. Everything
  // else both maps know must agree; a misaligned B also opens "new ground", but puts its
  // walls into A's free space far from it, which counts.
  cv::Mat newGround = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (kept.at<std::uint8_t>(y, x) && cls(a.at(x, y)) == CellState::Unknown && cls(b.at(x, y)) == CellState::Free)
        newGround.at<std::uint8_t>(y, x) = 255;
  cv::Mat excluded = newGround;
  const int m = static_cast<int>(std::ceil(p.omega_margin / res));
  if (m > 0)
    cv::dilate(newGround, excluded, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * m + 1, 2 * m + 1)));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (excluded.at<std::uint8_t>(y, x)) continue;
      const CellState sa = cls(a.at(x, y)), sb = cls(b.at(x, y));
      if (sa == CellState::Unknown || sb == CellState::Unknown) continue;
      (sa == sb ? d.overlap_agree : d.overlap_disagree)++;
    }
  // The same index on the wall cells (either map occupied), a wall agreeing with a wall of the
  // other map within wall_tolerance cells: free cells dominate the plain omega of a
  // room-and-pillar map (0.99 even 1 m off), the walls do not.
  cv::Mat occA = cv::Mat::zeros(h, w, CV_8U), occB = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      occA.at<std::uint8_t>(y, x) = cls(a.at(x, y)) == CellState::Occupied ? 255 : 0;
      occB.at<std::uint8_t>(y, x) = cls(b.at(x, y)) == CellState::Occupied ? 255 : 0;
    }
  cv::Mat nearA = occA, nearB = occB;
  if (p.wall_tolerance > 0) {
    const cv::Mat kt = cv::Mat::ones(2 * p.wall_tolerance + 1, 2 * p.wall_tolerance + 1, CV_8U);
    cv::dilate(occA, nearA, kt);
    cv::dilate(occB, nearB, kt);
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (excluded.at<std::uint8_t>(y, x)) continue;
      const CellState sa = cls(a.at(x, y)), sb = cls(b.at(x, y));
      if (sa == CellState::Unknown || sb == CellState::Unknown) continue;
      if (sb == CellState::Occupied) (nearA.at<std::uint8_t>(y, x) ? d.wall_agree : d.wall_disagree)++;
      if (sa == CellState::Occupied) (nearB.at<std::uint8_t>(y, x) ? d.wall_agree : d.wall_disagree)++;
    }
  const std::size_t wv = d.wall_agree + d.wall_disagree;
  d.wall_omega = wv ? static_cast<double>(d.wall_agree) / static_cast<double>(wv) : 0.0;
  const std::size_t ov = d.overlap_agree + d.overlap_disagree;
  d.overlap_omega = ov ? static_cast<double>(d.overlap_agree) / static_cast<double>(ov) : 0.0;
  d.region_mask.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      d.region_mask[static_cast<std::size_t>(y) * w + x] = kept.at<std::uint8_t>(y, x) ? 1 : 0;
  return d;
}

}  // namespace adit::merge
