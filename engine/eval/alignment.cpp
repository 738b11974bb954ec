#include "engine/eval/alignment.hpp"

#include <Eigen/SVD>
#include <stdexcept>

#include "engine/core/error.hpp"

namespace adit::eval {

AlignMode alignModeOf(const std::string& name) {
  if (name == "none") return AlignMode::None;
  if (name == "origin") return AlignMode::Origin;
  if (name == "se3") return AlignMode::SE3;
  if (name == "sim3") return AlignMode::Sim3;
  throw std::invalid_argument("unknown alignment '" + name + "' (none, origin, se3, sim3)");
}

const char* toString(AlignMode mode) {
  switch (mode) {
    case AlignMode::None: return "none";
    case AlignMode::Origin: return "origin";
    case AlignMode::SE3: return "se3";
    case AlignMode::Sim3: return "sim3";
  }
  return "none";
}

core::Pose3 Similarity::apply(const core::Pose3& pose) const {
  core::Pose3 out = core::Pose3::Identity();
  out.linear() = rotation * pose.linear();
  out.translation() = (*this) * Eigen::Vector3d(pose.translation());
  return out;
}

std::optional<Similarity> umeyama(const Eigen::Matrix3Xd& src, const Eigen::Matrix3Xd& dst, bool with_scale) {
  const Eigen::Index n = src.cols();
  if (n < 2 || dst.cols() != n) return std::nullopt;
  const Eigen::Vector3d mean_src = src.rowwise().mean(), mean_dst = dst.rowwise().mean();
  const Eigen::Matrix3Xd x = src.colwise() - mean_src, y = dst.colwise() - mean_dst;
  const double sigma_src = x.squaredNorm() / static_cast<double>(n);       // eq. 36
  const Eigen::Matrix3d cov = y * x.transpose() / static_cast<double>(n);  // eq. 38

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  // Rank < 2 (evo's check): coincident or collinear points leave a rotation free.
  if (!(d(0) > 0) || d(1) <= 1e-12 * d(0) || !(sigma_src > 0)) return std::nullopt;

  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();  // eq. 43
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;
  Similarity s;
  s.rotation = svd.matrixU() * S * svd.matrixV().transpose();             // eq. 40
  s.scale = with_scale ? (d.asDiagonal() * S).trace() / sigma_src : 1.0;  // eq. 42
  s.translation = mean_dst - s.scale * s.rotation * mean_src;             // eq. 41
  return s;
}

Similarity originAlignment(const core::Pose3& ref0, const core::Pose3& est0) {
  const core::Pose3 T = ref0 * est0.inverse(Eigen::Isometry);
  Similarity s;
  s.rotation = T.linear();
  s.translation = T.translation();
  return s;
}

Similarity alignmentOf(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, AlignMode mode,
                       const std::string& est_name) {
  if (ref.size() != est.size() || ref.empty())
    throw std::invalid_argument("alignmentOf: pose lists must be non-empty and of equal size");
  switch (mode) {
    case AlignMode::None: return Similarity{};
    case AlignMode::Origin: return originAlignment(ref.front(), est.front());
    case AlignMode::SE3:
    case AlignMode::Sim3: break;
  }
  const Eigen::Index n = static_cast<Eigen::Index>(ref.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    src.col(i) = est[static_cast<std::size_t>(i)].translation();
    dst.col(i) = ref[static_cast<std::size_t>(i)].translation();
  }
  const auto s = umeyama(src, dst, mode == AlignMode::Sim3);
  if (!s)
    throw core::Error(
        est_name, "",
        std::string("cannot align it to the reference with ") + toString(mode) + ": the " + std::to_string(n) +
            " associated positions are degenerate (all equal or on one line); use --align origin or none");
  return *s;
}

std::vector<core::Pose3> applyAlignment(const Similarity& s, const std::vector<core::Pose3>& poses) {
  std::vector<core::Pose3> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back(s.apply(p));
  return out;
}

}  // namespace adit::eval
