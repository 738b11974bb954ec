#include "engine/grid/map_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"

namespace adit::grid {
namespace {

enum : std::uint8_t { kUnknown = 0, kFree = 1, kOcc = 2 };

// Both maps painted onto one canvas that covers them both, in truth cells.
struct Canvas {
  int w = 0, h = 0;
  int tx = 0, ty = 0;  // truth cell (0, 0) on the canvas
  cv::Mat map, truth;  // CV_8U classes
};

std::uint8_t classOf(std::int8_t v, int occ, int fr) {
  if (v < 0) return kUnknown;
  if (v >= occ) return kOcc;
  if (v <= fr) return kFree;
  return kUnknown;
}

Canvas paint(const core::GridMap& map, const core::GridMap& truth, const MetricsParams& p, const std::string& name) {
  if (map.width <= 0 || map.height <= 0 || truth.width <= 0 || truth.height <= 0)
    throw core::Error(name, "", "empty map");
  const double res = truth.resolution;
  if (std::abs(map.resolution - res) > 1e-9 * res)
    throw core::Error(name, "resolution",
                      "is " + std::to_string(map.resolution) + " m, the truth's " + std::to_string(res) +
                          " m (resample one of them first)");
  const double fx = (map.origin.x - truth.origin.x) / res, fy = (map.origin.y - truth.origin.y) / res;
  const int ox = static_cast<int>(std::lround(fx)), oy = static_cast<int>(std::lround(fy));
  if (std::abs(fx - ox) > 0.01 || std::abs(fy - oy) > 0.01 || std::abs(map.origin.yaw) > 1e-9 ||
      std::abs(truth.origin.yaw) > 1e-9)
    throw core::Error(name, "origin", "is not on the truth map's cell grid (align the maps first)");
  const int x0 = std::min(0, ox), y0 = std::min(0, oy);
  const int x1 = std::max(truth.width, ox + map.width), y1 = std::max(truth.height, oy + map.height);
  Canvas c;
  c.w = x1 - x0 + 2, c.h = y1 - y0 + 2;  // one cell of border all round
  c.tx = 1 - x0, c.ty = 1 - y0;
  c.map = cv::Mat::zeros(c.h, c.w, CV_8U);
  c.truth = cv::Mat::zeros(c.h, c.w, CV_8U);
  const int occ = static_cast<int>(std::lround(100 * p.occupied_thresh));
  const int fr = static_cast<int>(std::lround(100 * p.free_thresh));
  for (int y = 0; y < truth.height; ++y) {
    auto* row = c.truth.ptr<std::uint8_t>(y + c.ty);
    for (int x = 0; x < truth.width; ++x) row[x + c.tx] = classOf(truth.at(x, y), occ, fr);
  }
  for (int y = 0; y < map.height; ++y) {
    auto* row = c.map.ptr<std::uint8_t>(y + oy + c.ty);
    for (int x = 0; x < map.width; ++x) row[x + ox + c.tx] = classOf(map.at(x, y), occ, fr);
  }
  return c;
}

cv::Mat dilated(const cv::Mat& mask, int r) {
  if (r <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out, cv::Mat::ones(2 * r + 1, 2 * r + 1, CV_8U));
  return out;
}

}  // namespace

MapMetrics compareMaps(const core::GridMap& map, const core::GridMap& truth, const MetricsParams& p,
                       const std::string& mapName) {
  const Canvas c = paint(map, truth, p, mapName);
  const double res = truth.resolution;
  MapMetrics m;
  m.region = p.region;
  m.resolution = res;
  const cv::Mat mapOcc = c.map == kOcc, truthOcc = c.truth == kOcc, mapKnown = c.map != kUnknown;
  const cv::Mat truthOccNear = dilated(truthOcc, p.tolerance), mapOccNear = dilated(mapOcc, p.tolerance);
  const cv::Mat region = p.region == "all" ? cv::Mat(c.h, c.w, CV_8U, cv::Scalar(255)) : dilated(mapKnown, 1);

  // Distance of every cell to the nearest truth wall, and which wall cell that is.
  cv::Mat notWall = truthOcc == 0, dist, labels;
  cv::distanceTransform(notWall, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Point> wallOf(static_cast<std::size_t>(cv::countNonZero(truthOcc)) + 1);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x)
      if (truthOcc.at<std::uint8_t>(y, x)) {
        const auto l = static_cast<std::size_t>(labels.at<int>(y, x));
        if (l < wallOf.size()) wallOf[l] = {x, y};
      }

  std::size_t tpMap = 0, tpTruth = 0;
  std::vector<float> d;
  for (int y = 0; y < c.h; ++y) {
    const auto* mo = mapOcc.ptr<std::uint8_t>(y);
    const auto* to = truthOcc.ptr<std::uint8_t>(y);
    const auto* tn = truthOccNear.ptr<std::uint8_t>(y);
    const auto* mn = mapOccNear.ptr<std::uint8_t>(y);
    const auto* rg = region.ptr<std::uint8_t>(y);
    const auto* mc = c.map.ptr<std::uint8_t>(y);
    const auto* tc = c.truth.ptr<std::uint8_t>(y);
    const auto* dr = dist.ptr<float>(y);
    for (int x = 0; x < c.w; ++x) {
      if (mo[x]) {
        ++m.map_occupied;
        tpMap += tn[x] != 0;
        d.push_back(dr[x] * static_cast<float>(res));
      } else if (mc[x] == kFree) {
        ++m.map_free;
      }
      if (to[x] && rg[x]) {
        ++m.truth_walls;
        tpTruth += mn[x] != 0;
      }
      if (mc[x] != kUnknown && tc[x] != kUnknown) (mc[x] == tc[x] ? m.agree : m.disagree)++;
    }
  }
  m.precision = m.map_occupied ? static_cast<double>(tpMap) / static_cast<double>(m.map_occupied) : 0.0;
  m.recall = m.truth_walls ? static_cast<double>(tpTruth) / static_cast<double>(m.truth_walls) : 0.0;
  m.omega = m.agree + m.disagree ? static_cast<double>(m.agree) / static_cast<double>(m.agree + m.disagree) : 0.0;
  if (!d.empty()) {
    double sum = 0;
    for (float v : d) sum += v;
    m.wall_mean = sum / static_cast<double>(d.size());
    m.wall_p95 = core::percentile(std::vector<double>(d.begin(), d.end()), 0.95);
    m.wall_max = *std::max_element(d.begin(), d.end());
  }

  // Double walls: runs of mapped wall at a near-constant distance beside a mapped truth wall.
  cv::Mat ghost = mapOcc & (dist >= p.double_wall_min / res) & (dist <= p.double_wall_max / res);
  cv::Mat comp, stats, centroids;
  const int n = cv::connectedComponentsWithStats(ghost, comp, stats, centroids, 8, CV_32S);
  std::vector<double> sum(static_cast<std::size_t>(n), 0), sum2(static_cast<std::size_t>(n), 0);
  std::vector<std::size_t> cells(static_cast<std::size_t>(n), 0), seen(static_cast<std::size_t>(n), 0);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      const int l = comp.at<int>(y, x);
      if (l == 0) continue;
      const double v = dist.at<float>(y, x) * res;
      const auto k = static_cast<std::size_t>(l);
      sum[k] += v, sum2[k] += v * v, ++cells[k];
      const auto wl = static_cast<std::size_t>(labels.at<int>(y, x));
      if (wl < wallOf.size() && mapOccNear.at<std::uint8_t>(wallOf[wl])) ++seen[k];
    }
  for (int l = 1; l < n; ++l) {
    const auto k = static_cast<std::size_t>(l);
    const int bw = stats.at<int>(l, cv::CC_STAT_WIDTH), bh = stats.at<int>(l, cv::CC_STAT_HEIGHT);
    const double length = std::hypot(bw, bh) * res;
    const double mean = sum[k] / static_cast<double>(cells[k]);
    const double sd = std::sqrt(std::max(0.0, sum2[k] / static_cast<double>(cells[k]) - mean * mean));
    if (length < p.double_wall_length || sd > p.parallel_tolerance || 2 * seen[k] < cells[k]) continue;
    const int bx = stats.at<int>(l, cv::CC_STAT_LEFT), by = stats.at<int>(l, cv::CC_STAT_TOP);
    DoubleWall w;
    w.x_min = truth.origin.x + (bx - c.tx) * res, w.y_min = truth.origin.y + (by - c.ty) * res;
    w.x_max = w.x_min + bw * res, w.y_max = w.y_min + bh * res;
    w.length = length, w.offset = mean;
    m.double_walls.push_back(w);
    m.double_wall_length += length;
  }
  return m;
}

}  // namespace adit::grid
