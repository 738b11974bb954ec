#include "engine/lio/plane_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace adit::lio {

PlaneMap::PlaneMap(double voxel, int maxPoints, double maxThickness)
    : inv_(1.0 / voxel), max_points_(maxPoints), max_thickness_(maxThickness) {
  cells_.reserve(1 << 15);
}

void PlaneMap::insert(const std::vector<Eigen::Vector3d>& points) {
  for (const auto& p : points) {
    Cell& c = cells_[keyOf(p)];
    if (c.n >= max_points_) continue;
    ++c.n;
    c.sum += p;
    c.outer.noalias() += p * p.transpose();
    c.fitted = false;
  }
}

bool planeFromMoments(int n, const Eigen::Vector3d& sum, const Eigen::Matrix3d& outer, int minPoints,
                      double maxThickness, VoxelPlane& plane) {
  if (n < minPoints) return false;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  const double thickness = std::sqrt(std::max(ev[0], 0.0));
  // Too thick (a corner, a steel set against the wall) or a line (one scan ring): no plane.
  if (thickness > maxThickness || ev[1] < 0.05 * ev[2]) return false;
  plane.normal = es.eigenvectors().col(0);
  plane.offset = -plane.normal.dot(mean);
  plane.thickness = thickness;
  plane.points = n;
  return true;
}

void PlaneMap::fit(const Cell& c) const {
  c.fitted = true;
  c.valid = planeFromMoments(c.n, c.sum, c.outer, kMinPoints, max_thickness_, c.plane);
}

const VoxelPlane* PlaneMap::planeAt(const Eigen::Vector3d& q) const {
  const auto it = cells_.find(keyOf(q));
  if (it == cells_.end()) return nullptr;
  if (!it->second.fitted) fit(it->second);
  return it->second.valid ? &it->second.plane : nullptr;
}

PlaneMap::Census PlaneMap::census() const {
  Census c;
  for (const auto& [key, cell] : cells_) {
    if (!cell.fitted) fit(cell);
    c.planes += cell.valid;
    c.sparse += cell.n < kMinPoints;
  }
  return c;
}

std::vector<PlaneMap::CellMoments> PlaneMap::moments() const {
  std::vector<CellMoments> out;
  out.reserve(cells_.size());
  for (const auto& [key, cell] : cells_) out.push_back({key, cell.n, cell.sum, cell.outer});
  std::sort(out.begin(), out.end(), [](const CellMoments& a, const CellMoments& b) {
    return std::tie(a.key.x, a.key.y, a.key.z) < std::tie(b.key.x, b.key.y, b.key.z);
  });
  return out;
}

void PlaneMap::restore(const CellMoments& m) {
  Cell& c = cells_[m.key];
  c = Cell{};
  c.n = m.n;
  c.sum = m.sum;
  c.outer = m.outer;
}

std::size_t PlaneMap::removeFarFrom(const Eigen::Vector3d& centre, double radius) {
  const double r2 = radius * radius;
  std::size_t removed = 0;
  for (auto it = cells_.begin(); it != cells_.end();) {
    if ((it->second.sum / std::max(it->second.n, 1) - centre).squaredNorm() > r2) {
      it = cells_.erase(it);
      ++removed;
    } else {
      ++it;
    }
  }
  return removed;
}

}  // namespace adit::lio
