#include "engine/grid/occupancy_mapper.hpp"

#include <algorithm>
#include <cmath>

namespace adit::grid {
namespace {

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

}  // namespace

OccupancyMapper::OccupancyMapper(const MappingParams& p)
    : res_(p.resolution),
      l_hit_(logit(p.p_hit)),
      l_miss_(logit(p.p_miss)),
      l_min_(logit(p.p_min)),
      l_max_(logit(p.p_max)) {}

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
  std::vector<float> l(static_cast<std::size_t>(nw) * nh, 0.f);
  std::vector<std::uint32_t> s(static_cast<std::size_t>(nw) * nh, 0u);
  for (int y = 0; y < h_; ++y) {
    const std::size_t src = static_cast<std::size_t>(y) * w_;
    const std::size_t dst = static_cast<std::size_t>(y + oy_ - ny0) * nw + static_cast<std::size_t>(ox_ - nx0);
    std::copy_n(log_odds_.begin() + static_cast<std::ptrdiff_t>(src), w_, l.begin() + static_cast<std::ptrdiff_t>(dst));
    std::copy_n(stamp_.begin() + static_cast<std::ptrdiff_t>(src), w_, s.begin() + static_cast<std::ptrdiff_t>(dst));
  }
  log_odds_.swap(l);
  stamp_.swap(s);
  ox_ = nx0, oy_ = ny0, w_ = nw, h_ = nh;
}

void OccupancyMapper::insert(const std::vector<Ray>& rays) {
  if (rays.empty()) return;
  ++scan_;
  // Bounds of this scan first, so that the traversal never checks them.
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (const Ray& r : rays)
    for (const Eigen::Vector2d& q : {r.origin, r.end}) {
      const Eigen::Vector2i c = cellOf(q);
      x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y()), x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
    }
  ensure(x0, y0, x1, y1);
  float* L = log_odds_.data();
  std::uint32_t* S = stamp_.data();
  const std::uint32_t id = scan_;
  for (const Ray& r : rays) {
    if (!r.hit) continue;
    const std::size_t i = index(cellOf(r.end).x(), cellOf(r.end).y());
    if (S[i] == id) continue;
    S[i] = id;
    L[i] = std::min(l_max_, L[i] + l_hit_);
    ++updates_;
  }
  const double inv = 1.0 / res_;
  for (const Ray& r : rays) {
    // Amanatides-Woo: visit every cell the segment crosses, in order; the end cell too when
    // the ray is clear-only.
    const double sx = r.origin.x() * inv, sy = r.origin.y() * inv;
    const double ex = r.end.x() * inv, ey = r.end.y() * inv;
    int cx = static_cast<int>(std::floor(sx)), cy = static_cast<int>(std::floor(sy));
    const int tx = static_cast<int>(std::floor(ex)), ty = static_cast<int>(std::floor(ey));
    const double dx = ex - sx, dy = ey - sy;
    const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    const double tdx = dx != 0 ? std::abs(1.0 / dx) : 1e300, tdy = dy != 0 ? std::abs(1.0 / dy) : 1e300;
    double tmx = dx != 0 ? (dx > 0 ? (cx + 1 - sx) : (sx - cx)) * tdx : 1e300;
    double tmy = dy != 0 ? (dy > 0 ? (cy + 1 - sy) : (sy - cy)) * tdy : 1e300;
    int n = std::abs(tx - cx) + std::abs(ty - cy);
    std::ptrdiff_t idx = static_cast<std::ptrdiff_t>(index(cx, cy));
    const std::ptrdiff_t rowStep = stepY * static_cast<std::ptrdiff_t>(w_);
    for (;;) {
      if (n == 0 && r.hit) break;  // the return's own cell is marked, not cleared
      if (S[idx] != id) {
        S[idx] = id;
        L[idx] = std::max(l_min_, L[idx] + l_miss_);
        ++updates_;
      }
      if (n-- == 0) break;
      if (tmx < tmy) {
        tmx += tdx;
        idx += stepX;
      } else {
        tmy += tdy;
        idx += rowStep;
      }
    }
  }
}

float OccupancyMapper::logOdds(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = cellOf(p);
  if (c.x() < ox_ || c.y() < oy_ || c.x() >= ox_ + w_ || c.y() >= oy_ + h_) return 0.f;
  return log_odds_[index(c.x(), c.y())];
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
      out[static_cast<std::size_t>(y) * box.width + x] = stamp_[i] != 0 && log_odds_[i] > threshold;
    }
  }
  return out;
}

core::GridMap OccupancyMapper::occupancy() const {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x)
      if (stamp_[static_cast<std::size_t>(y) * w_ + x]) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < x0) return core::GridMap(1, 1, res_, core::Pose2(0, 0, 0));
  const int m = 2;  // a margin of unknown cells
  x0 = std::max(0, x0 - m), y0 = std::max(0, y0 - m), x1 = std::min(w_ - 1, x1 + m), y1 = std::min(h_ - 1, y1 + m);
  core::GridMap map(x1 - x0 + 1, y1 - y0 + 1, res_, core::Pose2((ox_ + x0) * res_, (oy_ + y0) * res_, 0.0));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      if (!stamp_[i]) continue;
      const double p = 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(log_odds_[i])));
      map.at(x - x0, y - y0) = static_cast<std::int8_t>(std::lround(100.0 * p));
    }
  return map;
}

}  // namespace adit::grid
