#include "engine/lio/pose_graph.hpp"

#include <ceres/ceres.h>

namespace adit::lio {
namespace {

// Residual of a relative pose: rotation as 2 * vec(q_meas^-1 q_est), translation in the
// from-frame, each divided by its sigma.
struct RelativePoseError {
  RelativePoseError(const core::Pose3& m, double st, double sr)
      : q_meas(Eigen::Quaterniond(m.linear()).normalized()), t_meas(m.translation()), inv_st(1 / st), inv_sr(1 / sr) {}

  template <class T>
  bool operator()(const T* qa, const T* ta, const T* qb, const T* tb, T* r) const {
    const Eigen::Map<const Eigen::Quaternion<T>> qA(qa), qB(qb);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tA(ta), tB(tb);
    const Eigen::Quaternion<T> qRel = qA.conjugate() * qB;
    const Eigen::Matrix<T, 3, 1> tRel = qA.conjugate() * (tB - tA);
    const Eigen::Quaternion<T> dq = q_meas.template cast<T>().conjugate() * qRel;
    Eigen::Map<Eigen::Matrix<T, 6, 1>> res(r);
    res.template head<3>() = (tRel - t_meas.template cast<T>()) * T(inv_st);
    res.template tail<3>() = T(2.0) * dq.vec() * T(inv_sr);
    return true;
  }

  Eigen::Quaterniond q_meas;
  Eigen::Vector3d t_meas;
  double inv_st, inv_sr;
};

}  // namespace

PoseGraphReport optimisePoseGraph(std::vector<core::Pose3>& poses, const std::vector<PoseEdge>& edges) {
  PoseGraphReport report;
  if (poses.size() < 2) return report;
  std::vector<Eigen::Quaterniond> q(poses.size());
  std::vector<Eigen::Vector3d> t(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    q[i] = Eigen::Quaterniond(poses[i].linear()).normalized();
    t[i] = poses[i].translation();
  }
  ceres::Problem problem;
  for (const auto& e : edges) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(
        new RelativePoseError(e.relative, e.sigma_translation, e.sigma_rotation));
    problem.AddResidualBlock(cost, e.robust ? new ceres::CauchyLoss(1.0) : nullptr, q[e.from].coeffs().data(),
                             t[e.from].data(), q[e.to].coeffs().data(), t[e.to].data());
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (problem.HasParameterBlock(q[i].coeffs().data()))
      problem.SetManifold(q[i].coeffs().data(), new ceres::EigenQuaternionManifold);
  problem.SetParameterBlockConstant(q[0].coeffs().data());
  problem.SetParameterBlockConstant(t[0].data());

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 100;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  report.iterations = static_cast<int>(summary.iterations.size());
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  report.converged = summary.termination_type == ceres::CONVERGENCE;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = core::Pose3::Identity();
    poses[i].linear() = q[i].normalized().toRotationMatrix();
    poses[i].translation() = t[i];
  }
  return report;
}

}  // namespace adit::lio
