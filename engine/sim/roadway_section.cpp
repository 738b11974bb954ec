#include "engine/sim/roadway_section.hpp"

#include <algorithm>
#include <cmath>

namespace adit::sim {

RoadwaySection::RoadwaySection(bool arched, double width, double height)
    : arched_(arched), width_(width), height_(height), wall_height_(arched ? std::min(2.5, 0.72 * height) : height) {
  const double a = width / 2;
  // Lateral positions: uniform for a flat roof; for the arch uniform in the ellipse's
  // angle, which puts more points where the arch turns down into the walls.
  m_ = arched ? std::max(8, 2 * static_cast<int>(std::lround(width / 0.6)))
              : std::max(6, 2 * static_cast<int>(std::lround(width / 0.8)));
  nw_ = std::max(2, static_cast<int>(std::ceil(wall_height_ / 0.45)));
  lateral_.resize(static_cast<std::size_t>(m_ + 1));
  for (int i = 0; i <= m_; ++i) {
    const double t = static_cast<double>(i) / m_;
    lateral_[static_cast<std::size_t>(i)] = arched ? -a * std::cos(M_PI * t) : a * (2 * t - 1);
  }
  lateral_.front() = -a;
  lateral_.back() = a;
  lateral_[static_cast<std::size_t>(m_ / 2)] = 0;
  for (int i = 0; i < m_ / 2; ++i)  // exact symmetry
    lateral_[static_cast<std::size_t>(m_ - i)] = -lateral_[static_cast<std::size_t>(i)];

  const std::size_t n = static_cast<std::size_t>(2 * m_ + 2 * nw_);
  points_.resize(n);
  normals_.resize(n);
  for (int i = 0; i <= m_; ++i) {  // floor, right corner to left corner
    points_[floorIndex(i)] = {lateral_[static_cast<std::size_t>(i)], 0.0};
    normals_[floorIndex(i)] = {0.0, -1.0};
  }
  for (int side : {1, -1})
    for (int j = 0; j <= nw_; ++j) {
      points_[wallIndex(side, j)] = {side * a, wall_height_ * j / nw_};
      normals_[wallIndex(side, j)] = {static_cast<double>(side), 0.0};
    }
  const double rise = height - wall_height_;
  for (int i = 1; i < m_; ++i) {
    const double y = lateral_[static_cast<std::size_t>(i)];
    points_[roofIndex(i)] = {y, roofAt(y)};
    normals_[roofIndex(i)] = arched
                                 ? Eigen::Vector2d(y / (a * a), (roofAt(y) - wall_height_) / (rise * rise)).normalized()
                                 : Eigen::Vector2d(0.0, 1.0);
  }
  if (!arched)  // the roof corners point diagonally into the rock
    for (int side : {1, -1}) normals_[wallIndex(side, nw_)] = Eigen::Vector2d(side, 1.0).normalized();
}

double RoadwaySection::roofAt(double y) const {
  if (!arched_) return height_;
  const double a = width_ / 2, t = std::clamp(y / a, -1.0, 1.0);
  return wall_height_ + (height_ - wall_height_) * std::sqrt(1 - t * t);
}

std::size_t RoadwaySection::wallIndex(int side, int j) const {
  if (side > 0) return static_cast<std::size_t>(m_ + j);
  return static_cast<std::size_t>(2 * m_ + 2 * nw_ - j) % size();
}

bool RoadwaySection::wallSegment(int side, std::size_t k) const {
  if (side > 0) return k >= static_cast<std::size_t>(m_) && k < static_cast<std::size_t>(m_ + nw_);
  return k >= static_cast<std::size_t>(2 * m_ + nw_) && k < size();
}

bool RoadwaySection::roofSegment(std::size_t k) const {
  return k >= static_cast<std::size_t>(m_ + nw_) && k < static_cast<std::size_t>(2 * m_ + nw_);
}

}  // namespace adit::sim
