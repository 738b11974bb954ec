#include "engine/lio/plane_update.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/core/angles.hpp"

namespace adit::lio {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Plane through neighbours by least squares of n.x = -1 (as FAST-LIO does); false when
// any neighbour lies farther than `threshold` from it, or when the neighbours lie nearly
// on a line (at a corner or an edge), where the plane's orientation about that line is
// arbitrary and would feed made-up information into the filter.
bool fitPlane(const std::array<Eigen::Vector3d, VoxelMap::kMaxNeighbours>& pts, int n, double threshold,
              Eigen::Vector4d& plane) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) mean += pts[static_cast<std::size_t>(i)];
  mean /= n;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = pts[static_cast<std::size_t>(i)] - mean;
    C += d * d.transpose();
  }
  // Sum of the 2x2 principal minors ~ a*b for eigenvalues a >= b >> c: needs b/a well above 0.
  const double minors = C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1) + C(0, 0) * C(2, 2) - C(0, 2) * C(0, 2) +
                        C(1, 1) * C(2, 2) - C(1, 2) * C(1, 2);
  const double trace = C.trace();
  if (minors < 0.02 * trace * trace) return false;
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    AtA += pts[static_cast<std::size_t>(i)] * pts[static_cast<std::size_t>(i)].transpose();
    Atb -= pts[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d normal = AtA.ldlt().solve(Atb);
  const double norm = normal.norm();
  if (!std::isfinite(norm) || norm < 1e-9) return false;
  plane << normal / norm, 1.0 / norm;
  for (int i = 0; i < n; ++i)
    if (std::abs(plane.head<3>().dot(pts[static_cast<std::size_t>(i)]) + plane[3]) > threshold) return false;
  return true;
}

// Directions of a 3x3 information block (of unit-weight residuals) along which a single
// scan determines the state worse than `maxStd`: sigma / sqrt(eigenvalue) > maxStd.
Eigen::Matrix3d weakDirections(const Eigen::Matrix3d& info, double sigma, double maxStd, int& count,
                               Eigen::Vector3d& weakest, double& weakestStd) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(info);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  weakest = es.eigenvectors().col(0);
  weakestStd = sigma / std::sqrt(std::max(ev[0], 1e-12));
  Eigen::Matrix3d proj = Eigen::Matrix3d::Zero();
  count = 0;
  for (int i = 0; i < 3; ++i)
    if (sigma / std::sqrt(std::max(ev[i], 1e-12)) > maxStd) {
      proj += es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose();
      ++count;
    }
  return proj;
}

}  // namespace

LioState planeUpdate(const LioState& prior, const std::vector<Eigen::Vector3d>& points, const VoxelMap& map,
                     const PlaneMap* planes, const OdometryParams& params, UpdateReport& report) {
  const double w = 1.0 / (params.measurement_sigma * params.measurement_sigma);
  const Matrix18 priorInfo = prior.P.inverse();
  LioState x = prior;
  std::array<Eigen::Vector3d, VoxelMap::kMaxNeighbours> nb;
  Matrix6 HtH;
  Vector6 Htr;
  report = UpdateReport{};
  for (int iter = 0; iter < params.max_iterations; ++iter) {
    HtH.setZero();
    Htr.setZero();
    double sse = 0;
    int matched = 0;
    for (const auto& pi : points) {
      const Eigen::Vector3d pw = x.R * pi + x.p;
      Eigen::Vector4d plane;
      if (planes) {
        const VoxelPlane* vp = planes->planeAt(pw);
        if (!vp) continue;
        plane << vp->normal, vp->offset;
      } else {
        const int n = map.nearest(pw, params.plane_neighbours, params.max_neighbour_distance, nb);
        if (n < params.plane_neighbours) continue;
        if (!fitPlane(nb, n, params.plane_threshold, plane)) continue;
      }
      const Eigen::Vector3d normal = plane.head<3>();
      const double r = normal.dot(pw) + plane[3];
      // Reject points far off their plane relative to their range (FAST-LIO's score test).
      if (1.0 - 0.9 * std::abs(r) / std::sqrt(std::max(pi.norm(), 1e-3)) < 0.9) continue;
      Vector6 h;
      h.head<3>() = -(normal.transpose() * x.R * skew(pi)).transpose();
      h.tail<3>() = normal;
      HtH.noalias() += h * h.transpose();
      Htr.noalias() += h * r;
      sse += r * r;
      ++matched;
    }
    report.matched = matched;
    report.rms_residual = matched ? std::sqrt(sse / matched) : 0.0;
    if (matched < 6) break;

    // Degeneracy: information about translation with rotation marginalised, and about
    // rotation with translation marginalised, each in its own units.
    const Eigen::Matrix3d Irr = HtH.topLeftCorner<3, 3>(), Itt = HtH.bottomRightCorner<3, 3>(),
                          Irt = HtH.topRightCorner<3, 3>();
    const Eigen::Matrix3d transInfo = Itt - Irt.transpose() * Irr.ldlt().solve(Irt);
    const Eigen::Matrix3d rotInfo = Irr - Irt * Itt.ldlt().solve(Irt.transpose());
    Eigen::Vector3d weakRot;
    const double sigma = params.measurement_sigma;
    const Eigen::Matrix3d pt =
        weakDirections(transInfo, sigma, params.degenerate_translation_std, report.degenerate_translation,
                       report.weakest_translation, report.translation_std);
    const Eigen::Matrix3d pr = weakDirections(rotInfo, sigma, core::deg2rad(params.degenerate_rotation_std),
                                              report.degenerate_rotation, weakRot, report.rotation_std);
    report.rotation_std *= core::kDegPerRad;
    report.degenerate = report.degenerate_translation + report.degenerate_rotation > 0;
    if (report.degenerate) {
      // Remove the measurement's information along the weak directions: there the
      // solution follows the prior (the IMU prediction).
      Matrix6 keep = Matrix6::Identity();
      keep.topLeftCorner<3, 3>() -= pr;
      keep.bottomRightCorner<3, 3>() -= pt;
      HtH = keep * HtH * keep;
      Htr = keep * Htr;
    }

    Matrix18 info = priorInfo;
    info.topLeftCorner<6, 6>() += w * HtH;
    Vector18 rhs = priorInfo * x.minus(prior);
    rhs.head<6>() += w * Htr;
    const Vector18 delta = -info.ldlt().solve(rhs);
    x = x.plus(delta);
    report.iterations = iter + 1;
    if (delta.head<6>().norm() < params.convergence || iter + 1 == params.max_iterations) {
      x.P = info.inverse();
      break;
    }
  }
  if (report.iterations == 0) x.P = prior.P;
  return x;
}

}  // namespace adit::lio
