#include "engine/grid/correlative_matcher.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/core/angles.hpp"

namespace adit::grid {
namespace {

struct Field {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  cv::Mat fine, coarse;  // CV_32F likelihood; coarse(x, y) = max of fine over [x, x+k) x [y, y+k)
};

Field likelihoodField(const OccupancyMapper& map, const core::Pose2& at, const MatchingParams& p, int k,
                      int* occupied) {
  const double res = map.resolution();
  const int r = static_cast<int>(std::ceil((p.local_radius + p.search_xy) / res));
  const Eigen::Vector2i c = map.cellOf(at.translation());
  Field f;
  f.x0 = c.x() - r, f.y0 = c.y() - r, f.w = 2 * r + 1, f.h = 2 * r + 1;
  std::vector<std::uint8_t> occ = map.occupiedMask({f.x0, f.y0, f.w, f.h}, 0.0f);
  cv::Mat free(f.h, f.w, CV_8U);
  *occupied = 0;
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const bool o = occ[static_cast<std::size_t>(y) * f.w + x];
      *occupied += o;
      free.at<std::uint8_t>(y, x) = o ? 0 : 255;
    }
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double s = p.sigma / res;
  cv::Mat arg = dist.mul(dist) * (-0.5 / (s * s));
  cv::exp(arg, f.fine);
  // Max over the k x k window starting at each cell (anchor at the top-left of the kernel).
  cv::dilate(f.fine, f.coarse, cv::Mat::ones(k, k, CV_8U), cv::Point(0, 0), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return f;
}

}  // namespace

MatchResult matchScan(const OccupancyMapper& map, const std::vector<Eigen::Vector2d>& points,
                      const core::Pose2& predicted, const MatchingParams& p) {
  MatchResult best;
  best.pose = predicted;
  if (points.size() < 20) return best;
  const double res = map.resolution();
  const int k = std::max(1, static_cast<int>(std::lround(p.coarse_resolution / res)));
  int occupied = 0;
  const Field f = likelihoodField(map, predicted, p, k, &occupied);
  if (occupied < 50) return best;
  const int win = static_cast<int>(std::ceil(p.search_xy / res));
  const double step = core::deg2rad(p.angle_step_deg);
  const int na = static_cast<int>(std::ceil(p.search_angle_deg / p.angle_step_deg));
  const double inv = 1.0 / res;
  const double priorXY = 1.0 / (0.5 * 0.5), priorA = 1.0 / std::pow(core::deg2rad(5.0), 2);
  std::vector<Eigen::Vector2i> cells(points.size());
  double bestScore = -1e300;
  for (int ia = -na; ia <= na; ++ia) {
    const double yaw = predicted.yaw + ia * step;
    const double c = std::cos(yaw), s = std::sin(yaw);
    // Cells of the points at the predicted translation, in the field's indices.
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double wx = predicted.x + c * points[i].x() - s * points[i].y();
      const double wy = predicted.y + s * points[i].x() + c * points[i].y();
      cells[i] = {static_cast<int>(std::floor(wx * inv)) - f.x0, static_cast<int>(std::floor(wy * inv)) - f.y0};
    }
    const auto score = [&](const cv::Mat& m, int dx, int dy) {
      double sum = 0;
      for (const auto& q : cells) {
        const int x = q.x() + dx, y = q.y() + dy;
        if (x >= 0 && y >= 0 && x < f.w && y < f.h) sum += m.at<float>(y, x);
      }
      return sum / static_cast<double>(cells.size());
    };
    // Coarse: translations on a k-cell lattice; each covers the k x k fine offsets at and after it.
    double coarseBest = -1;
    int cbx = 0, cby = 0;
    for (int dy = -win; dy <= win; dy += k)
      for (int dx = -win; dx <= win; dx += k) {
        const double sc = score(f.coarse, dx, dy);
        if (sc > coarseBest) coarseBest = sc, cbx = dx, cby = dy;
      }
    if (coarseBest <= bestScore) continue;  // an upper bound that cannot win
    for (int dy = cby; dy < cby + k; ++dy)
      for (int dx = cbx; dx < cbx + k; ++dx) {
        const double ddx = dx * res, ddy = dy * res, dA = ia * step;
        const double sc = score(f.fine, dx, dy) - 0.01 * (priorXY * (ddx * ddx + ddy * ddy) + priorA * dA * dA);
        if (sc > bestScore) {
          bestScore = sc;
          best.pose = core::Pose2(predicted.x + ddx, predicted.y + ddy, yaw);
          best.score = sc;
        }
      }
  }
  best.matched = true;
  return best;
}

}  // namespace adit::grid
