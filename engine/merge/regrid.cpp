#include "engine/merge/regrid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.hpp"

namespace adit::merge {
namespace {

constexpr int kMaxSide = 32767;

int rank(std::int8_t v, const CellClassifier& cls) {
  if (v < 0) return 0;
  switch (cls(v)) {
    case CellState::Occupied: return 3;
    case CellState::Free: return 2;
    default: return 1;  // uncertain
  }
}

// World corners of a map's cell area placed by T.
void placedCorners(const core::GridMap& m, const core::Pose2& T, double& xmin, double& ymin, double& xmax, double& ymax,
                   int i0, int j0, int i1, int j1) {
  xmin = ymin = 1e300, xmax = ymax = -1e300;
  const core::Pose2 P = T * m.origin;
  for (int cx : {i0, i1})
    for (int cy : {j0, j1}) {
      const Eigen::Vector2d w = P * Eigen::Vector2d(cx * m.resolution, cy * m.resolution);
      xmin = std::min(xmin, w.x()), ymin = std::min(ymin, w.y());
      xmax = std::max(xmax, w.x()), ymax = std::max(ymax, w.y());
    }
}

}  // namespace

bool knownBounds(const core::GridMap& m, const core::Pose2& T, const CellClassifier& cls, double& xmin, double& ymin,
                 double& xmax, double& ymax) {
  int i0 = m.width, j0 = m.height, i1 = -1, j1 = -1;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (cls(m.at(x, y)) != CellState::Unknown) {
        i0 = std::min(i0, x), i1 = std::max(i1, x);
        j0 = std::min(j0, y), j1 = std::max(j1, y);
      }
  if (i1 < 0) return false;
  placedCorners(m, T, xmin, ymin, xmax, ymax, i0, j0, i1 + 1, j1 + 1);
  return true;
}

Frame unionFrame(const core::GridMap& a, const core::GridMap& b, const core::Pose2& aFromB, const std::string& aName) {
  if (std::abs(a.origin.yaw) > 1e-9)
    throw core::Error(aName, "origin",
                      "has a yaw of " + std::to_string(a.origin.yaw) +
                          " rad; nav2 ignores it and so cannot a merge (re-save the map with yaw 0)");
  Frame f;
  f.resolution = a.resolution;
  double xmin, ymin, xmax, ymax;
  placedCorners(b, aFromB, xmin, ymin, xmax, ymax, 0, 0, b.width, b.height);
  const double r = a.resolution;
  const auto lo = [&](double v, double o) { return static_cast<long>(std::floor((v - o) / r + 1e-6)); };
  const auto hi = [&](double v, double o) { return static_cast<long>(std::ceil((v - o) / r - 1e-6)); };
  const long i0 = std::min(0L, lo(xmin, a.origin.x)), j0 = std::min(0L, lo(ymin, a.origin.y));
  const long i1 = std::max(static_cast<long>(a.width), hi(xmax, a.origin.x));
  const long j1 = std::max(static_cast<long>(a.height), hi(ymax, a.origin.y));
  if (i1 - i0 > kMaxSide || j1 - j0 > kMaxSide)
    throw core::Error(aName, "",
                      "the merged map would be " + std::to_string(i1 - i0) + " x " + std::to_string(j1 - j0) +
                          " cells (over 32767 a side): B is placed far outside A");
  f.x0 = a.origin.x + static_cast<double>(i0) * r;
  f.y0 = a.origin.y + static_cast<double>(j0) * r;
  f.width = static_cast<int>(i1 - i0);
  f.height = static_cast<int>(j1 - j0);
  return f;
}

core::GridMap placeOnFrame(const core::GridMap& a, const Frame& f) {
  core::GridMap out(f.width, f.height, f.resolution, core::Pose2(f.x0, f.y0, 0));
  const int ox = static_cast<int>(std::lround((a.origin.x - f.x0) / f.resolution));
  const int oy = static_cast<int>(std::lround((a.origin.y - f.y0) / f.resolution));
  for (int y = 0; y < a.height; ++y) {
    const int ty = y + oy;
    if (ty < 0 || ty >= f.height) continue;
    for (int x = 0; x < a.width; ++x) {
      const int tx = x + ox;
      if (tx >= 0 && tx < f.width) out.at(tx, ty) = a.at(x, y);
    }
  }
  return out;
}

core::GridMap resample(const core::GridMap& b, const core::Pose2& fFromB, const Frame& f, const CellClassifier& cls) {
  core::GridMap out(f.width, f.height, f.resolution, core::Pose2(f.x0, f.y0, 0));
  // Same cells, shifted by whole cells: a copy.
  const core::Pose2 placed = fFromB * b.origin;
  const double ox = (placed.x - f.x0) / f.resolution, oy = (placed.y - f.y0) / f.resolution;
  if (std::abs(placed.yaw) < 1e-12 && std::abs(b.resolution - f.resolution) < 1e-12 * f.resolution &&
      std::abs(ox - std::round(ox)) < 1e-6 && std::abs(oy - std::round(oy)) < 1e-6) {
    const int dx = static_cast<int>(std::lround(ox)), dy = static_cast<int>(std::lround(oy));
    for (int y = std::max(0, -dy); y < b.height && y + dy < f.height; ++y) {
      const int x0 = std::max(0, -dx), x1 = std::min(b.width, f.width - dx);
      if (x1 > x0)
        std::copy(&b.cells[static_cast<std::size_t>(y) * b.width + x0],
                  &b.cells[static_cast<std::size_t>(y) * b.width + x1],
                  &out.cells[static_cast<std::size_t>(y + dy) * f.width + x0 + dx]);
    }
    return out;
  }
  // Target cell -> B cell coordinates: q = (fFromB * b.origin)^-1 * p / b.res.
  const core::Pose2 cellFromWorld = (fFromB * b.origin).inverse();
  const int k = std::max(1, static_cast<int>(std::ceil(f.resolution / b.resolution - 1e-6)));
  double xmin, ymin, xmax, ymax;
  placedCorners(b, fFromB, xmin, ymin, xmax, ymax, 0, 0, b.width, b.height);
  const int tx0 = std::max(0, static_cast<int>(std::floor((xmin - f.x0) / f.resolution)) - 1);
  const int ty0 = std::max(0, static_cast<int>(std::floor((ymin - f.y0) / f.resolution)) - 1);
  const int tx1 = std::min(f.width, static_cast<int>(std::ceil((xmax - f.x0) / f.resolution)) + 1);
  const int ty1 = std::min(f.height, static_cast<int>(std::ceil((ymax - f.y0) / f.resolution)) + 1);
  const double c = std::cos(cellFromWorld.yaw), s = std::sin(cellFromWorld.yaw), inv = 1.0 / b.resolution;
  if (k == 1 && tx1 > tx0 && ty1 > ty0) {
    // One sample per target cell (B as fine or coarser): nearest B cell at the cell centre,
    // which is OpenCV's nearest-neighbour warp (B pixel i has its centre at (i + 0.5) res_B).
    const double r = f.resolution;
    const double ox = f.x0 + (tx0 + 0.5) * r, oy = f.y0 + (ty0 + 0.5) * r;
    const cv::Mat M =
        (cv::Mat_<double>(2, 3) << c * r * inv, -s * r * inv, (c * ox - s * oy + cellFromWorld.x) * inv - 0.5,
         s * r * inv, c * r * inv, (s * ox + c * oy + cellFromWorld.y) * inv - 0.5);
    const cv::Mat src(b.height, b.width, CV_8U, const_cast<std::int8_t*>(b.cells.data()));
    cv::Mat dst(f.height, f.width, CV_8U, out.cells.data());
    cv::Mat roi = dst(cv::Rect(tx0, ty0, tx1 - tx0, ty1 - ty0));
    cv::warpAffine(src, roi, M, roi.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                   cv::Scalar(255));  // 255 is -1 (unknown) as a byte
    return out;
  }
  const double step = f.resolution / k;
  for (int ty = ty0; ty < ty1; ++ty)
    for (int tx = tx0; tx < tx1; ++tx) {
      int best = -1;
      std::int8_t value = core::GridMap::kUnknown;
      for (int sy = 0; sy < k; ++sy)
        for (int sx = 0; sx < k; ++sx) {
          const double wx = f.x0 + tx * f.resolution + (sx + 0.5) * step;
          const double wy = f.y0 + ty * f.resolution + (sy + 0.5) * step;
          const double bx = (c * wx - s * wy + cellFromWorld.x) * inv, by = (s * wx + c * wy + cellFromWorld.y) * inv;
          const int ix = static_cast<int>(std::floor(bx)), iy = static_cast<int>(std::floor(by));
          if (ix < 0 || iy < 0 || ix >= b.width || iy >= b.height) continue;
          const std::int8_t v = b.at(ix, iy);
          const int r = rank(v, cls);
          if (r > best) best = r, value = v;
        }
      out.at(tx, ty) = value;
    }
  return out;
}

std::string resolutionNote(double aRes, double bRes) {
  const double ratio = aRes > bRes ? aRes / bRes : bRes / aRes;
  if (std::abs(ratio - std::round(ratio)) < 1e-6) return "";
  return fmt::format(
      "B's {:.4g} m cells do not divide A's {:.4g} m cells: B was re-gridded onto A's cells (each cell takes "
      "the most informative B cell under it; walls may move by up to half a cell)",
      bRes, aRes);
}

}  // namespace adit::merge
