#include "engine/grid/frame_alignment.hpp"

#include <cmath>
#include <vector>

#include "engine/core/error.hpp"

namespace adit::grid {

PlanarAlignment alignPlanar(const core::Trajectory& est, const core::Trajectory& ref, const std::string& refName) {
  std::vector<Eigen::Vector2d> a, b;
  for (const auto& p : est.poses())
    if (const auto r = ref.at(p.stamp)) {
      a.push_back(p.pose.translation().head<2>());
      b.push_back(r->translation().head<2>());
    }
  if (a.size() < 3)
    throw core::Error(refName, "",
                      "overlaps the trajectory at " + std::to_string(a.size()) +
                          " stamps; at least 3 are needed to align the map to it");
  Eigen::Vector2d ma = Eigen::Vector2d::Zero(), mb = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size()), mb /= static_cast<double>(a.size());
  double sxx = 0, sxy = 0;  // sum of dot and cross products of the centred pairs
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d p = a[i] - ma, q = b[i] - mb;
    sxx += p.dot(q);
    sxy += p.x() * q.y() - p.y() * q.x();
  }
  const double th = std::atan2(sxy, sxx);
  const Eigen::Rotation2Dd R(th);
  const Eigen::Vector2d t = mb - R * ma;
  PlanarAlignment out;
  out.ref_from_est = core::Pose2(t.x(), t.y(), th);
  out.pairs = a.size();
  double se = 0;
  for (std::size_t i = 0; i < a.size(); ++i) se += (R * a[i] + t - b[i]).squaredNorm();
  out.rmse = std::sqrt(se / static_cast<double>(a.size()));
  return out;
}

core::Trajectory transformed(const core::Trajectory& t, const core::Pose2& A) {
  const core::Pose3 T = core::toPose3(A);
  std::vector<core::StampedPose> out;
  out.reserve(t.size());
  for (const auto& p : t.poses()) out.push_back({p.stamp, T * p.pose});
  return core::Trajectory(std::move(out));
}

}  // namespace adit::grid
