#include "engine/sim/plan_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adit::sim {
namespace {

// Felzenszwalb & Huttenlocher's exact 1D squared distance transform of f into d.
void distance1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    auto intersection = [&](int p) { return ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * q - 2.0 * p); };
    double s = intersection(v[k]);
    while (s <= z[k]) {  // terminates: z[0] is -inf
      --k;
      s = intersection(v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

PlanGrid::PlanGrid(const Eigen::Vector2d& origin, const Eigen::Vector2d& size, double resolution)
    : origin_(origin),
      resolution_(resolution),
      width_(static_cast<int>(std::ceil(size.x() / resolution))),
      height_(static_cast<int>(std::ceil(size.y() / resolution))),
      open_(static_cast<std::size_t>(width_) * height_, 0) {}

void PlanGrid::setRect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, bool isOpen) {
  // A cell belongs to the rectangle when its centre does.
  const int x0 = std::max(0, static_cast<int>(std::ceil((lo.x() - origin_.x()) / resolution_ - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil((lo.y() - origin_.y()) / resolution_ - 0.5)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor((hi.x() - origin_.x()) / resolution_ - 0.5)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor((hi.y() - origin_.y()) / resolution_ - 0.5)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) open_[static_cast<std::size_t>(y) * width_ + x] = isOpen ? 1 : 0;
}

bool PlanGrid::open(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return false;
  return open_[static_cast<std::size_t>(iy) * width_ + ix] != 0;
}

bool PlanGrid::openAt(double x, double y) const {
  return open(static_cast<int>(std::floor((x - origin_.x()) / resolution_)),
              static_cast<int>(std::floor((y - origin_.y()) / resolution_)));
}

void PlanGrid::computeDistances() {
  const double big = 1e12;
  std::vector<double> grid(static_cast<std::size_t>(width_) * height_);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = open_[i] ? big : 0.0;
  const int n = std::max(width_, height_);
  std::vector<double> f(static_cast<std::size_t>(n)), d(static_cast<std::size_t>(n)),
      z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int x = 0; x < width_; ++x) {  // columns
    f.resize(static_cast<std::size_t>(height_));
    d.resize(f.size());
    for (int y = 0; y < height_; ++y) f[y] = grid[static_cast<std::size_t>(y) * width_ + x];
    distance1d(f, d, v, z);
    for (int y = 0; y < height_; ++y) grid[static_cast<std::size_t>(y) * width_ + x] = d[y];
  }
  for (int y = 0; y < height_; ++y) {  // rows
    f.resize(static_cast<std::size_t>(width_));
    d.resize(f.size());
    for (int x = 0; x < width_; ++x) f[x] = grid[static_cast<std::size_t>(y) * width_ + x];
    distance1d(f, d, v, z);
    for (int x = 0; x < width_; ++x) grid[static_cast<std::size_t>(y) * width_ + x] = d[x];
  }
  distance_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
    distance_[i] = static_cast<float>(std::max(0.0, std::sqrt(grid[i]) - 0.5) * resolution_);
}

double PlanGrid::clearanceAt(double x, double y) const {
  const int ix = static_cast<int>(std::floor((x - origin_.x()) / resolution_));
  const int iy = static_cast<int>(std::floor((y - origin_.y()) / resolution_));
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_ || distance_.empty()) return 0.0;
  return distance_[static_cast<std::size_t>(iy) * width_ + ix];
}

}  // namespace adit::sim
