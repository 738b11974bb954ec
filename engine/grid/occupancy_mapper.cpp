#include "engine/grid/occupancy_mapper.hpp"

#include <algorithm>
#include <cmath>

namespace adit::grid {
namespace {

std::int16_t logit(double p, float scale) {
  return static_cast<std::int16_t>(std::lround(std::log(p / (1.0 - p)) * scale));
}

}  // namespace

OccupancyMapper::OccupancyMapper(const MappingParams& p)
    : res_(p.resolution),
      l_hit_(logit(p.p_hit, kScale)),
      l_miss_(logit(p.p_miss, kScale)),
      l_min_(logit(p.p_min, kScale)),
      l_max_(logit(p.p_max, kScale)) {}

void OccupancyMapper::nextScan() {
  if (scan_ == UINT16_MAX) {  // renumber: every observed cell to 1, the next scan is 2
    for (Cell& c : cells_) c.s = c.s ? 1 : 0;
    scan_ = 1;
  }
  ++scan_;
}

Eigen::Vector2i OccupancyMapper::cellOf(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor(p.x() / res_)), static_cast<int>(std::floor(p.y() / res_))};
}

void OccupancyMapper::ensure(int x0, int y0, int x1, int y1) {
  if (w_ > 0 && x0 >= ox_ && y0 >= oy_ && x1 < ox_ + w_ && y1 < oy_ + h_) return;
  // Grow with a margin of half the current size (at least 128 cells) so that growth is rare.
  const int mx = std::max(128, w_ / 2), my = std::max(128, h_ / 2);
  const int nx0 = w_ > 0 ? std::min(ox_, x0 - mx) : x0 - mx, ny0 = h_ > 0 ? std::min(oy_, y0 - my) : y0 - my;
  const int nx1 = w_ > 0 ? std::max(ox_ + w_ - 1, x1 + mx) : x1 + mx;
  const int ny1 = h_ > 0 ? std::max(oy_ + h_ - 1, y1 + my) : y1 + my;
  const int nw = nx1 - nx0 + 1, nh = ny1 - ny0 + 1;
  std::vector<Cell> c(static_cast<std::size_t>(nw) * nh);
  for (int y = 0; y < h_; ++y) {
    const std::size_t src = static_cast<std::size_t>(y) * w_;
    const std::size_t dst = static_cast<std::size_t>(y + oy_ - ny0) * nw + static_cast<std::size_t>(ox_ - nx0);
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(src), w_, c.begin() + static_cast<std::ptrdiff_t>(dst));
  }
  cells_.swap(c);
  ox_ = nx0, oy_ = ny0, w_ = nw, h_ = nh;
}

void OccupancyMapper::insert(const std::vector<Ray>& rays) {
  if (rays.empty()) return;
  nextScan();
  // Bounds of this scan first, so that the traversal never checks them.
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (const Ray& r : rays)
    for (const Eigen::Vector2d& q : {r.origin, r.end}) {
      const Eigen::Vector2i c = cellOf(q);
      x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y()), x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
    }
  ensure(x0, y0, x1, y1);
  Cell* C = cells_.data();
  const std::uint16_t id = scan_;
  for (const Ray& r : rays) {
    if (!r.hit) continue;
    const Eigen::Vector2i e = cellOf(r.end);
    Cell& c = C[index(e.x(), e.y())];
    if (c.s == id) continue;
    c.s = id;
    c.l = static_cast<std::int16_t>(std::min<int>(l_max_, c.l + l_hit_));
    ++updates_;
  }
  const double inv = 1.0 / res_;
  const int lMiss = l_miss_, lMin = l_min_;
  std::size_t updates = 0;
  for (const Ray& r : rays) {
    // Amanatides-Woo: visit every cell the segment crosses, in order (4-connected); the
    // end cell too when the ray is clear-only. Branch-free inner loop.
    const double sx = r.origin.x() * inv, sy = r.origin.y() * inv;
    const double ex = r.end.x() * inv, ey = r.end.y() * inv;
    const int cx = static_cast<int>(std::floor(sx)), cy = static_cast<int>(std::floor(sy));
    const int tx = static_cast<int>(std::floor(ex)), ty = static_cast<int>(std::floor(ey));
    const double dx = ex - sx, dy = ey - sy;
    const std::ptrdiff_t stepX = dx > 0 ? 1 : -1;
    const std::ptrdiff_t stepY = (dy > 0 ? 1 : -1) * static_cast<std::ptrdiff_t>(w_);
    const double tdx = dx != 0 ? std::abs(1.0 / dx) : 1e300, tdy = dy != 0 ? std::abs(1.0 / dy) : 1e300;
    double tmx = dx != 0 ? (dx > 0 ? (cx + 1 - sx) : (sx - cx)) * tdx : 1e300;
    double tmy = dy != 0 ? (dy > 0 ? (cy + 1 - sy) : (sy - cy)) * tdy : 1e300;
    const int steps = std::abs(tx - cx) + std::abs(ty - cy) + (r.hit ? 0 : 1);
    std::ptrdiff_t idx = static_cast<std::ptrdiff_t>(index(cx, cy));
    for (int k = 0; k < steps; ++k) {
      Cell& c = C[idx];
      const bool fresh = c.s != id;
      const int l = std::max(lMin, c.l + lMiss);
      c.l = static_cast<std::int16_t>(fresh ? l : c.l);
      c.s = id;
      updates += fresh;
      const bool alongX = tmx < tmy;
      idx += alongX ? stepX : stepY;
      tmx += alongX ? tdx : 0.0;
      tmy += alongX ? 0.0 : tdy;
    }
  }
  updates_ += updates;
}

float OccupancyMapper::logOdds(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = cellOf(p);
  if (c.x() < ox_ || c.y() < oy_ || c.x() >= ox_ + w_ || c.y() >= oy_ + h_) return 0.f;
  return static_cast<float>(cells_[index(c.x(), c.y())].l) / kScale;
}

std::vector<std::uint8_t> OccupancyMapper::occupiedMask(const CellBox& box, float threshold) const {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(box.width) * box.height, 0);
  for (int y = 0; y < box.height; ++y) {
    const int gy = box.y0 + y;
    if (gy < oy_ || gy >= oy_ + h_) continue;
    for (int x = 0; x < box.width; ++x) {
      const int gx = box.x0 + x;
      if (gx < ox_ || gx >= ox_ + w_) continue;
      const std::size_t i = index(gx, gy);
      out[static_cast<std::size_t>(y) * box.width + x] = cells_[i].s != 0 && cells_[i].l > threshold * kScale;
    }
  }
  return out;
}

core::GridMap OccupancyMapper::occupancy() const {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x)
      if (cells_[static_cast<std::size_t>(y) * w_ + x].s) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < x0) return core::GridMap(1, 1, res_, core::Pose2(0, 0, 0));
  const int m = 2;  // a margin of unknown cells
  x0 = std::max(0, x0 - m), y0 = std::max(0, y0 - m), x1 = std::min(w_ - 1, x1 + m), y1 = std::min(h_ - 1, y1 + m);
  core::GridMap map(x1 - x0 + 1, y1 - y0 + 1, res_, core::Pose2((ox_ + x0) * res_, (oy_ + y0) * res_, 0.0));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      if (!cells_[i].s) continue;
      const double p = 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(cells_[i].l) / kScale));
      map.at(x - x0, y - y0) = static_cast<std::int8_t>(std::lround(100.0 * p));
    }
  return map;
}

}  // namespace adit::grid
