#include "engine/eval/map_accuracy.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"

namespace adit::eval {
namespace {

// A hash grid over the reference points; cells of the cap size, so the 27 cells around a
// query hold every point within the cap.
class Grid {
 public:
  Grid(const std::vector<Eigen::Vector3f>& pts, double cell) : pts_(pts), inv_(1.0 / cell) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      cells_[key(pts[i].cast<double>())].push_back(static_cast<std::uint32_t>(i));
  }

  /// Up to k nearest within `cap`, nearest first; returns how many.
  int nearest(const Eigen::Vector3d& q, int k, double cap, std::vector<std::pair<double, std::uint32_t>>& out) const {
    out.clear();
    const auto c = cellOf(q);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) {
            const double d = (pts_[i].cast<double>() - q).norm();
            if (d <= cap) out.emplace_back(d, i);
          }
        }
    const int n = std::min<int>(k, static_cast<int>(out.size()));
    std::partial_sort(out.begin(), out.begin() + n, out.end());
    out.resize(static_cast<std::size_t>(n));
    return n;
  }

 private:
  std::array<std::int64_t, 3> cellOf(const Eigen::Vector3d& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() * inv_)), static_cast<std::int64_t>(std::floor(p.y() * inv_)),
            static_cast<std::int64_t>(std::floor(p.z() * inv_))};
  }
  static std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
  }
  std::int64_t key(const Eigen::Vector3d& p) const {
    const auto c = cellOf(p);
    return pack(c[0], c[1], c[2]);
  }
  const std::vector<Eigen::Vector3f>& pts_;
  double inv_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace

MapAccuracy mapAccuracy(const core::PointCloud& map, const core::PointCloud& reference, const Similarity& alignment,
                        double maxDistance) {
  if (map.empty()) throw core::Error("", "map", "the map cloud has no points");
  if (reference.empty()) throw core::Error("", "reference cloud", "the reference cloud has no points");
  const Grid grid(reference.points, maxDistance);
  std::vector<double> d;
  d.reserve(map.size());
  std::vector<std::pair<double, std::uint32_t>> nb;
  for (const auto& p : map.points) {
    const Eigen::Vector3d q = alignment * p.cast<double>();
    const int n = grid.nearest(q, 5, maxDistance, nb);
    if (n == 0) {
      d.push_back(maxDistance);
      continue;
    }
    double dist = nb[0].first;
    if (n == 5) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& [_, i] : nb) mean += reference.points[i].cast<double>();
      mean /= 5.0;
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (const auto& [_, i] : nb) {
        const Eigen::Vector3d v = reference.points[i].cast<double>() - mean;
        C += v * v.transpose();
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      if (es.eigenvalues()[0] < 0.05 * es.eigenvalues()[1])  // planar neighbourhood
        dist = std::min(dist, std::abs(es.eigenvectors().col(0).dot(q - mean)));
    }
    d.push_back(dist);
  }
  MapAccuracy a;
  a.distance = computeStatistics(d);
  a.p95 = core::percentile(d, 0.95);
  a.within_10cm = static_cast<double>(std::count_if(d.begin(), d.end(), [](double x) { return x <= 0.10; })) /
                  static_cast<double>(d.size());
  a.max_distance = maxDistance;
  a.map_points = map.size();
  a.reference_points = reference.size();
  return a;
}

}  // namespace adit::eval
