// The findings that compare the map with something else: the 3D map's wall band at the 2D
// LiDARs' height, and the previous map version outside the region an update changed.
#include <fmt/format.h>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/review/detectors.hpp"

namespace adit::review {
namespace {

// Cells within `radius` cells of a set cell.
cv::Mat near(const cv::Mat& mask, int radius) {
  cv::Mat out;
  cv::dilate(mask, out, disc(std::max(0, radius)));
  return out;
}

void addRuns(std::vector<Finding>& out, const cv::Mat& cells, const core::GridMap& map, const ReviewParams& p,
             const std::string& severity, const std::string& what, double minLength) {
  cv::Mat labels, stats, centroids;
  // Runs a little apart are one mismatch.
  cv::Mat joined;
  cv::dilate(cells, joined, disc(2));
  const int n = cv::connectedComponentsWithStats(joined, labels, stats, centroids, 8, CV_32S);
  for (int l = 1; l < n; ++l) {
    const cv::Mat run = (labels == l) & cells;
    const int count = cv::countNonZero(run);
    const double length =
        std::hypot(stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT)) * map.resolution;
    if (count == 0 || length < minLength) continue;
    Finding f;
    f.kind = "mismatch_3d";
    f.severity = severity;
    outline(f, labels == l, map);
    f.evidence = {{"length_m", length}, {"cells", count}, {"tolerance_m", p.mismatch_tolerance}};
    f.summary = fmt::format("{} over {:.1f} m", what, length);
    out.push_back(std::move(f));
  }
}

}  // namespace

std::vector<Finding> findMismatch3d(const core::GridMap& map, const CellMasks& m, const WallBand& band,
                                    const cv::Mat& excluded, const ReviewParams& p) {
  // The 3D map's wall band as cells of the grid.
  cv::Mat counts = cv::Mat::zeros(map.height, map.width, CV_32S);
  const double c = std::cos(band.cloud_to_map.yaw), s = std::sin(band.cloud_to_map.yaw);
  for (const Eigen::Vector3f& q : band.cloud->points) {
    if (!std::isfinite(q.z()) || std::abs(q.z() - band.height) > p.band_half_height) continue;
    const double x = band.cloud_to_map.x + c * q.x() - s * q.y(), y = band.cloud_to_map.y + s * q.x() + c * q.y();
    const int cx = static_cast<int>(std::floor((x - map.origin.x) / map.resolution));
    const int cy = static_cast<int>(std::floor((y - map.origin.y) / map.resolution));
    if (map.inside(cx, cy)) ++counts.at<int>(cy, cx);
  }
  const cv::Mat wall3d = counts >= p.band_min_points;
  if (cv::countNonZero(wall3d) == 0) return {};
  const int tol = static_cast<int>(std::ceil(p.mismatch_tolerance / map.resolution));
  const cv::Mat covered = near(wall3d, static_cast<int>(std::lround(p.coverage_radius / map.resolution)));
  std::vector<Finding> out;
  // A wall the 3D map has where the grid says free: a vehicle would drive into rock.
  const cv::Mat missing = wall3d & ~near(m.occupied, tol) & near(m.free, 1) & ~m.occupied & ~excluded;
  addRuns(out, missing, map, p, "blocking", "the 3D map has a wall where the grid is free", p.mismatch_min_length);
  // A grid wall the 3D map does not have (where it covers): a phantom or a misplaced wall.
  const cv::Mat phantom = m.occupied & ~near(wall3d, tol) & covered & ~excluded;
  addRuns(out, phantom, map, p, "warning", "a grid wall the 3D map does not have", p.mismatch_min_length);
  return out;
}

std::vector<Finding> findVersionDisagreement(const core::GridMap& map, const CellMasks& m,
                                             const core::GridMap& previous, const cv::Mat& excluded,
                                             const ReviewParams& p) {
  // The previous version on this map's cells (same resolution; cell offsets only).
  if (std::abs(previous.resolution - map.resolution) > 1e-9) return {};
  const CellMasks prev = cellMasks(previous, p);
  const int dx = static_cast<int>(std::lround((previous.origin.x - map.origin.x) / map.resolution));
  const int dy = static_cast<int>(std::lround((previous.origin.y - map.origin.y) / map.resolution));
  cv::Mat prevOcc = cv::Mat::zeros(m.occupied.size(), CV_8U), prevFree = prevOcc.clone();
  const cv::Rect inMap = cv::Rect(dx, dy, previous.width, previous.height) & cv::Rect(0, 0, map.width, map.height);
  if (inMap.empty()) return {};
  const cv::Rect inPrev(inMap.x - dx, inMap.y - dy, inMap.width, inMap.height);
  prev.occupied(inPrev).copyTo(prevOcc(inMap));
  prev.free(inPrev).copyTo(prevFree(inMap));
  const cv::Mat bothKnow = (m.occupied | m.free) & (prevOcc | prevFree) & ~excluded;
  const cv::Mat agree = bothKnow & ((m.occupied & prevOcc) | (m.free & prevFree));
  const int t = std::max(1, static_cast<int>(std::lround(p.tile_size / map.resolution)));
  std::vector<Finding> out;
  for (int y = 0; y < map.height; y += t)
    for (int x = 0; x < map.width; x += t) {
      const cv::Rect tile = cv::Rect(x, y, t, t) & cv::Rect(0, 0, map.width, map.height);
      const int known = cv::countNonZero(bothKnow(tile));
      if (known < p.tile_min_cells) continue;
      const double omega = static_cast<double>(cv::countNonZero(agree(tile))) / known;
      if (omega >= p.tile_min_omega) continue;
      Finding f;
      f.kind = "version_disagreement";
      f.severity = "warning";
      cv::Mat mask = cv::Mat::zeros(m.occupied.size(), CV_8U);
      mask(tile).setTo(255);
      outline(f, mask, map);
      f.evidence = {{"omega", omega}, {"cells", known}};
      f.summary = fmt::format("disagrees with the previous version outside the update (omega {:.3f})", omega);
      out.push_back(std::move(f));
    }
  return out;
}

}  // namespace adit::review
