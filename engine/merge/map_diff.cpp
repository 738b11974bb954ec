#include "engine/merge/map_diff.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/merge/state_image.hpp"

namespace adit::merge {
namespace {

constexpr std::uint8_t kU = static_cast<std::uint8_t>(CellState::Unknown);
constexpr std::uint8_t kF = static_cast<std::uint8_t>(CellState::Free);
constexpr std::uint8_t kO = static_cast<std::uint8_t>(CellState::Occupied);

cv::Mat disc(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

}  // namespace

MapDiff diffMaps(const core::GridMap& a, const core::GridMap& b, const DiffParams& p, const CellClassifier& cls) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("diffMaps: the maps are not on the same frame");
  const int w = a.width, h = a.height;
  const double res = a.resolution;
  MapDiff d;
  const cv::Mat sa = stateImage(a, cls), sb = stateImage(b, cls);
  const cv::Mat knownA = sa != kU, knownB = sb != kU;
  const cv::Mat changed = knownB & (sa != sb);
  d.changed_cells = static_cast<std::size_t>(cv::countNonZero(changed));

  // Regions: grown back from the part of the change an opening keeps, within the change.
  cv::Mat core, grown, region;
  cv::morphologyEx(changed, core, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(p.open_size, p.open_size)));
  cv::dilate(core, grown, disc(p.open_size));
  region = (grown & changed) | core;
  cv::morphologyEx(region, region, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  region &= grown;

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(region, labels, stats, centroids, 8, CV_32S);
  const double minCells = p.min_area / (res * res);
  std::vector<int> index(static_cast<std::size_t>(n), -1);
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
  cv::Mat kept = cv::Mat::zeros(h, w, CV_8U), newGround = cv::Mat::zeros(h, w, CV_8U);
  for (int l = 1; l < n; ++l) {
    const int i = index[static_cast<std::size_t>(l)];
    if (i < 0) continue;
    ChangeRegion& r = d.regions[static_cast<std::size_t>(i)];
    const int x0 = stats.at<int>(l, cv::CC_STAT_LEFT), y0 = stats.at<int>(l, cv::CC_STAT_TOP);
    const int x1 = x0 + stats.at<int>(l, cv::CC_STAT_WIDTH), y1 = y0 + stats.at<int>(l, cv::CC_STAT_HEIGHT);
    for (int y = y0; y < y1; ++y) {
      const int* lr = labels.ptr<int>(y);
      const auto* ar = sa.ptr<std::uint8_t>(y);
      const auto* br = sb.ptr<std::uint8_t>(y);
      const auto* cr = changed.ptr<std::uint8_t>(y);
      auto* kr = kept.ptr<std::uint8_t>(y);
      auto* nr = newGround.ptr<std::uint8_t>(y);
      for (int x = x0; x < x1; ++x) {
        if (lr[x] != l) continue;
        kr[x] = 255;
        if (!cr[x]) continue;
        r.area += res * res;
        if (br[x] == kO)
          ++r.new_walls;
        else if (ar[x] == kO)
          ++r.opened;
        else
          ++r.new_free;
        if (ar[x] == kU && br[x] == kF) nr[x] = 255;
      }
    }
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
  cv::Mat excluded;
  const int m = static_cast<int>(std::ceil(p.omega_margin / res));
  if (m > 0)
    cv::dilate(newGround, excluded, disc(m));
  else
    excluded = newGround;
  const cv::Mat both = knownA & knownB & (excluded == 0);
  d.overlap_agree = static_cast<std::size_t>(cv::countNonZero(both & (sa == sb)));
  d.overlap_disagree = static_cast<std::size_t>(cv::countNonZero(both)) - d.overlap_agree;
  // The same index on the wall cells (either map occupied), a wall agreeing with a wall of the
  // other map within wall_tolerance cells: free cells dominate the plain omega of a
  // room-and-pillar map (0.99 even 1 m off), the walls do not.
  const cv::Mat occA = sa == kO, occB = sb == kO;
  cv::Mat nearA, nearB;  // (fresh buffers: a Mat copy would share occA's)
  const cv::Mat kt = cv::Mat::ones(2 * p.wall_tolerance + 1, 2 * p.wall_tolerance + 1, CV_8U);
  cv::dilate(occA, nearA, kt);
  cv::dilate(occB, nearB, kt);
  const cv::Mat wallsB = both & occB, wallsA = both & occA;
  const auto agreeB = static_cast<std::size_t>(cv::countNonZero(wallsB & nearA));
  const auto agreeA = static_cast<std::size_t>(cv::countNonZero(wallsA & nearB));
  d.wall_agree = agreeA + agreeB;
  d.wall_disagree = static_cast<std::size_t>(cv::countNonZero(wallsA) + cv::countNonZero(wallsB)) - d.wall_agree;
  const std::size_t wv = d.wall_agree + d.wall_disagree;
  d.wall_omega = wv ? static_cast<double>(d.wall_agree) / static_cast<double>(wv) : 0.0;
  const std::size_t ov = d.overlap_agree + d.overlap_disagree;
  d.overlap_omega = ov ? static_cast<double>(d.overlap_agree) / static_cast<double>(ov) : 0.0;
  d.region_mask.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    const auto* kr = kept.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) d.region_mask[static_cast<std::size_t>(y) * w + x] = kr[x] ? 1 : 0;
  }
  return d;
}

}  // namespace adit::merge
