// The findings one map shows on its own: speckle, unknown holes in free space, free space
// leaking behind walls, double walls.
#include <fmt/format.h>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/review/detectors.hpp"

namespace adit::review {
namespace {

struct Components {
  cv::Mat labels, stats, centroids;
  int n = 0;
  int area(int l) const { return stats.at<int>(l, cv::CC_STAT_AREA); }
  cv::Rect box(int l) const {
    return {stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP), stats.at<int>(l, cv::CC_STAT_WIDTH),
            stats.at<int>(l, cv::CC_STAT_HEIGHT)};
  }
  cv::Mat mask(int l) const { return labels == l; }
};

Components components(const cv::Mat& mask, int connectivity) {
  Components c;
  c.n = cv::connectedComponentsWithStats(mask, c.labels, c.stats, c.centroids, connectivity, CV_32S);
  return c;
}

int cellsOf(double metres, const core::GridMap& map) {
  return std::max(1, static_cast<int>(std::lround(metres / map.resolution)));
}

// Touches the map's edge: an unknown component there is the unexplored outside, not a hole.
bool touchesBorder(const cv::Rect& b, const cv::Mat& m) {
  return b.x == 0 || b.y == 0 || b.x + b.width == m.cols || b.y + b.height == m.rows;
}

}  // namespace

std::vector<Finding> findSpeckle(const core::GridMap& map, const CellMasks& m, const ReviewParams& p) {
  // Small occupied components with nothing but free space around them.
  const Components occ = components(m.occupied, 8);
  cv::Mat speckle = cv::Mat::zeros(m.occupied.size(), CV_8U);
  cv::Mat ring;
  for (int l = 1; l < occ.n; ++l) {
    if (occ.area(l) > p.speckle_max_cells) continue;
    const cv::Mat blob = occ.mask(l);
    cv::dilate(blob, ring, disc(1));
    ring &= ~blob;
    if (cv::countNonZero(ring & ~m.free) == 0) speckle |= blob;
  }
  // Speckle close together is one finding.
  cv::Mat grouped;
  cv::dilate(speckle, grouped, disc(std::max(0, cellsOf(p.speckle_cluster_m / 2, map))));
  const Components groups = components(grouped, 8);
  std::vector<Finding> out;
  for (int l = 1; l < groups.n; ++l) {
    const cv::Mat cells = groups.mask(l) & speckle;
    const int n = cv::countNonZero(cells);
    if (n == 0) continue;
    Finding f;
    f.kind = "speckle";
    f.severity = "warning";
    outline(f, groups.mask(l), map);
    f.evidence = {{"cells", n}};
    f.summary = fmt::format("{} isolated occupied cell(s): phantom obstacles a planner would stop for", n);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<Finding> findUnknownHoles(const core::GridMap& map, const CellMasks& m, const ReviewParams& p) {
  const Components holes = components(m.unknown, 4);
  std::vector<Finding> out;
  cv::Mat ring;
  for (int l = 1; l < holes.n; ++l) {
    const double area = areaOf(holes.area(l), map);
    if (area < p.hole_min_area || touchesBorder(holes.box(l), m.unknown)) continue;
    const cv::Mat hole = holes.mask(l);
    cv::dilate(hole, ring, disc(1));
    ring &= ~hole;
    const int border = cv::countNonZero(ring);
    const double freeShare = border ? static_cast<double>(cv::countNonZero(ring & m.free)) / border : 0.0;
    if (freeShare < p.hole_free_border) continue;
    Finding f;
    f.kind = "unknown_hole";
    f.severity = area >= p.hole_blocking_area ? "blocking" : "warning";
    outline(f, hole, map);
    f.evidence = {{"area_m2", area}, {"free_border_share", freeShare}};
    f.summary = fmt::format("{:.2f} m^2 never observed inside free space", area);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<Finding> findSeeThrough(const core::GridMap& map, const CellMasks& m, const ReviewParams& p) {
  // The open space is the largest free region; free patches cut off from it by a thin wall
  // are beams that passed through the wall (gaps, or a wall that is not there).
  const Components freeParts = components(m.free, 4);
  if (freeParts.n < 3) return {};
  int main = 1;
  for (int l = 2; l < freeParts.n; ++l)
    if (freeParts.area(l) > freeParts.area(main)) main = l;
  const cv::Mat open = freeParts.mask(main);
  std::vector<Finding> out;
  cv::Mat reach;
  const int wall = cellsOf(p.leak_wall_max, map) + 1;
  for (int l = 1; l < freeParts.n; ++l) {
    if (l == main) continue;
    const double area = areaOf(freeParts.area(l), map);
    if (area < p.leak_min_area) continue;
    const cv::Mat patch = freeParts.mask(l);
    cv::dilate(patch, reach, disc(wall));
    if (cv::countNonZero(reach & open) == 0) continue;  // a free area of its own, far behind rock
    Finding f;
    f.kind = "see_through";
    f.severity = "warning";
    outline(f, patch, map);
    f.evidence = {{"area_m2", area}, {"wall_max_m", p.leak_wall_max}};
    f.summary = fmt::format("{:.2f} m^2 of free space behind a wall at most {:.2f} m thick", area, p.leak_wall_max);
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<Finding> findDoubleWalls(const core::GridMap& map, const CellMasks& m, const ReviewParams& p) {
  // A wall seen twice leaves a thin sliver between two parallel walls: the cells a closing
  // of the walls fills that were free or unknown, where the sliver is long and narrow.
  // Padded with empty cells first: OpenCV's closing treats the image's edge as wall, which
  // would make a sliver of every wall near the map's border.
  const int r = cellsOf(p.double_wall_max / 2, map);
  cv::Mat padded, closed;
  cv::copyMakeBorder(m.occupied, padded, r + 1, r + 1, r + 1, r + 1, cv::BORDER_CONSTANT, 0);
  cv::morphologyEx(padded, closed, cv::MORPH_CLOSE, disc(r));
  const cv::Mat gap = closed(cv::Rect(r + 1, r + 1, m.occupied.cols, m.occupied.rows)) & ~m.occupied;
  const Components slivers = components(gap, 8);
  std::vector<Finding> out;
  cv::Mat ring;
  for (int l = 1; l < slivers.n; ++l) {
    const cv::Mat s = slivers.mask(l);
    std::vector<cv::Point> pts;
    cv::findNonZero(s, pts);
    if (pts.size() < 3) continue;
    const cv::RotatedRect r = cv::minAreaRect(pts);
    const double length = std::max(r.size.width, r.size.height) * map.resolution;
    const double width =
        static_cast<double>(slivers.area(l)) * map.resolution * map.resolution / std::max(length, 1e-9);
    if (length < p.double_wall_length || width < p.double_wall_min || width > p.double_wall_max ||
        length < p.double_wall_elongation * width)
      continue;
    // Walls on both long sides: most of the sliver's border is wall.
    cv::dilate(s, ring, disc(1));
    ring &= ~s;
    const int border = cv::countNonZero(ring);
    const double wallShare = border ? static_cast<double>(cv::countNonZero(ring & m.occupied)) / border : 0.0;
    if (wallShare < 0.6) continue;
    Finding f;
    f.kind = "double_wall";
    f.severity = "blocking";
    outline(f, s, map);
    f.evidence = {{"length_m", length}, {"gap_m", width}, {"wall_border_share", wallShare}};
    f.summary = fmt::format("a wall seen twice: {:.1f} m long, {:.2f} m apart", length, width);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace adit::review
