#include "engine/lio/loop_closure.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/lio/so3.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::lio {
namespace {

bool planeAt(const VoxelMap& map, const Eigen::Vector3d& q, double maxDist, Eigen::Vector4d& plane) {
  std::array<Eigen::Vector3d, VoxelMap::kMaxNeighbours> nb;
  const int n = map.nearest(q, 5, maxDist, nb);
  if (n < 5) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += nb[static_cast<std::size_t>(i)];
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = nb[static_cast<std::size_t>(i)] - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.eigenvalues()[0] > 0.1 * es.eigenvalues()[1]) return false;  // not planar
  const Eigen::Vector3d normal = es.eigenvectors().col(0);
  plane << normal, -normal.dot(mean);
  return true;
}

}  // namespace

IcpResult icpPointToPlane(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                          double spacing, int iterations) {
  VoxelMap map(spacing);
  map.insert(target);
  IcpResult best;
  core::Pose3 T = core::Pose3::Identity();
  const double inlierDist = 0.3;
  for (int it = 0; it < iterations; ++it) {
    const double maxDist = it < iterations / 2 ? 1.5 : 0.8;
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double sse = 0;
    std::size_t inliers = 0;
    for (const auto& s : source) {
      const Eigen::Vector3d p = T * s;
      Eigen::Vector4d plane;
      if (!planeAt(map, p, maxDist, plane)) continue;
      const double r = plane.head<3>().dot(p) + plane[3];
      if (std::abs(r) > inlierDist) continue;
      Eigen::Matrix<double, 6, 1> J;
      J.head<3>() = p.cross(plane.head<3>());  // left-perturbed rotation
      J.tail<3>() = plane.head<3>();
      const double w = 1.0 / (1.0 + (r / 0.1) * (r / 0.1));  // Cauchy-style weight
      A.noalias() += w * J * J.transpose();
      b.noalias() += w * J * r;
      sse += r * r;
      ++inliers;
    }
    if (inliers < 50) return best;
    const Eigen::Matrix<double, 6, 1> dx = -A.ldlt().solve(b);
    core::Pose3 step = core::Pose3::Identity();
    step.linear() = expSO3(dx.head<3>());
    step.translation() = dx.tail<3>();
    T = step * T;
    best.correction = T;
    best.fitness = std::sqrt(sse / static_cast<double>(inliers));
    best.inlier_ratio = static_cast<double>(inliers) / static_cast<double>(source.size());
    if (dx.norm() < 1e-5) break;
  }
  return best;
}

std::vector<LoopClosure> findLoops(const std::vector<Keyframe>& kf, const LoopClosureParams& params,
                                   LoopSearchReport& report, core::Progress* progress) {
  std::vector<LoopClosure> loops;
  std::size_t lastLoopAt = 0;
  if (progress) progress->begin("loop closure", static_cast<std::int64_t>(kf.size()), "keyframes");
  for (std::size_t i = 0; i < kf.size(); ++i) {
    if (progress) {
      progress->setDone(static_cast<std::int64_t>(i));
      progress->throwIfCancelled();
    }
    if (!loops.empty() && i < lastLoopAt + 5) continue;  // one verified loop per few keyframes is enough
    // The nearest old keyframe.
    std::size_t best = kf.size();
    double bestD = params.search_radius;
    for (std::size_t j = 0; j < i; ++j) {
      if (kf[i].path - kf[j].path < params.min_separation) break;
      const double d = (kf[i].pose.translation() - kf[j].pose.translation()).norm();
      if (d < bestD) {
        bestD = d;
        best = j;
      }
    }
    if (best == kf.size()) continue;
    ++report.candidates;
    std::vector<Eigen::Vector3d> target, source;
    const std::size_t lo =
        best > static_cast<std::size_t>(params.submap_keyframes) ? best - params.submap_keyframes : 0;
    const std::size_t hi = std::min(kf.size() - 1, best + static_cast<std::size_t>(params.submap_keyframes));
    for (std::size_t j = lo; j <= hi; ++j) {
      if (kf[i].path - kf[j].path < params.min_separation) continue;
      for (const auto& p : kf[j].points) target.push_back(kf[j].pose * p);
    }
    for (const auto& p : kf[i].points) source.push_back(kf[i].pose * p);
    const IcpResult icp = icpPointToPlane(source, target, 0.2, 20);
    if (icp.fitness > params.max_fitness || icp.inlier_ratio < params.min_inlier_ratio) {
      ++report.rejected;
      continue;
    }
    LoopClosure lc;
    lc.from = best;
    lc.to = i;
    lc.relative = kf[best].pose.inverse() * (icp.correction * kf[i].pose);
    lc.fitness = icp.fitness;
    lc.inlier_ratio = icp.inlier_ratio;
    loops.push_back(lc);
    ++report.accepted;
    lastLoopAt = i;
  }
  return loops;
}

}  // namespace adit::lio
