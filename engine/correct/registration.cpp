#include "engine/correct/registration.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "engine/lio/so3.hpp"
#include "engine/lio/voxel_key.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::correct {
namespace {

constexpr double kLever = 10.0;   // [m] a rotation of 1 rad counts as kLever metres of motion
constexpr int kAssociations = 5;  // of the knn planes, at most

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Centroid per cell of size `voxel`.
std::vector<Eigen::Vector3d> downsample(const std::vector<Eigen::Vector3d>& pts, double voxel) {
  struct Acc {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
  };
  std::unordered_map<lio::VoxelKey, Acc, lio::VoxelKeyHash> cells;
  const double inv = 1.0 / voxel;
  for (const auto& q : pts) {
    Acc& a = cells[lio::voxelKeyOf(q, inv)];
    a.sum += q, ++a.n;
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(cells.size());
  for (const auto& [k, a] : cells) out.push_back(a.sum / a.n);
  return out;
}

struct Normal {
  Mat6 H = Mat6::Zero();
  Vec6 b = Vec6::Zero();
  std::size_t inliers = 0;
  double sq = 0;  // sum of squared inlier residuals
};

// The plane each point is compared with: its cell's, or (knn) the one through the survey
// points nearest it where the planes were last associated (fitting them is most of a knn
// step's time, and between associations the pose moves millimetres).
struct PlaneSource {
  const lio::PlaneMap* cells = nullptr;
  const std::vector<lio::VoxelPlane>* associated = nullptr;  // points 0: no plane

  const lio::VoxelPlane* at(std::size_t i, const Eigen::Vector3d& q) const {
    if (!associated) return cells->planeAt(q);
    const lio::VoxelPlane& pl = (*associated)[i];
    return pl.points > 0 ? &pl : nullptr;
  }
};

std::vector<lio::VoxelPlane> associate(const SurveyPoints& survey, const std::vector<Eigen::Vector3d>& pts,
                                       const core::Pose3& T, const FineStepParams& f) {
  std::vector<lio::VoxelPlane> planes(pts.size());  // points 0 where planeNear finds none
  for (std::size_t i = 0; i < pts.size(); ++i)
    survey.planeNear(T * pts[i], f.plane_neighbours, f.plane_thickness, planes[i]);
  return planes;
}

Normal linearise(const PlaneSource& planes, const std::vector<Eigen::Vector3d>& pts, const core::Pose3& T,
                 const StepParams& s) {
  Normal n;
  const Eigen::Vector3d centre = T.translation();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d q = T * pts[i];
    const lio::VoxelPlane* pl = planes.at(i, q);
    if (!pl) continue;
    const double r = pl->normal.dot(q) + pl->offset;
    if (std::abs(r) > s.max_distance) continue;
    // Rotation about the body, not the map origin (hundreds of metres away, where a small
    // rotation is a large translation and the two could not be told apart per direction):
    // T' = (Exp(dtheta) R, t + dt), so dr/dt = n and dr/dtheta = (q - t) x n.
    Vec6 J;
    J.head<3>() = pl->normal;
    J.tail<3>() = (q - centre).cross(pl->normal);
    const double w = std::abs(r) <= s.huber ? 1.0 : s.huber / std::abs(r);
    n.H += w * J * J.transpose();
    n.b += w * J * r;
    ++n.inliers;
    n.sq += r * r;
  }
  return n;
}

// The directions a fine step may move: eigenvectors of the translation information (rotation
// marginalised, Schur complement) and of the rotation information (translation marginalised)
// that the scan determines to accept.min_information (rotations: over kLever metres) and that
// carry at least accept.min_conditioning of their block's largest information.
Eigen::Matrix<double, 6, Eigen::Dynamic> observedDirections(const Normal& n, const AcceptParams& a,
                                                            RegistrationResult& res) {
  const Eigen::Matrix3d Htt = n.H.topLeftCorner<3, 3>(), Hrr = n.H.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d Htr = n.H.topRightCorner<3, 3>();
  const double sigma = std::max(std::sqrt(n.sq / static_cast<double>(n.inliers)), 0.005);
  std::vector<Vec6> dirs;
  res.weakest_std = 0;
  res.unobserved = 0;
  res.unobserved_translations = 0;
  for (int block = 0; block < 2; ++block) {
    const Eigen::Matrix3d S = block == 0 ? Eigen::Matrix3d(Htt - Htr * Hrr.ldlt().solve(Htr.transpose()))
                                         : Eigen::Matrix3d(Hrr - Htr.transpose() * Htt.ldlt().solve(Htr));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
    const double lambdaMax = std::max(es.eigenvalues()(2), 1e-12);
    for (int k = 0; k < 3; ++k) {
      const double lambda = std::max(es.eigenvalues()(k), 1e-12);
      const double std = sigma / std::sqrt(lambda) * (block == 0 ? 1.0 : kLever);  // [m]
      if (std <= a.min_information && lambda >= a.min_conditioning * lambdaMax) {
        Vec6 d = Vec6::Zero();
        d.segment<3>(3 * block) = es.eigenvectors().col(k);
        dirs.push_back(d);
      } else {
        ++res.unobserved;
        res.unobserved_translations += block == 0;
      }
      if (block == 0 && std > res.weakest_std) res.weakest_std = std, res.weakest_direction = es.eigenvectors().col(k);
    }
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> V(6, static_cast<Eigen::Index>(dirs.size()));
  for (std::size_t i = 0; i < dirs.size(); ++i) V.col(static_cast<Eigen::Index>(i)) = dirs[i];
  return V;
}

// The Gauss-Newton step of n restricted to the directions V.
Vec6 stepIn(const Normal& n, const Eigen::Matrix<double, 6, Eigen::Dynamic>& V) {
  if (V.cols() == 0) return Vec6::Zero();
  return V * Eigen::VectorXd(-(V.transpose() * n.H * V).ldlt().solve(V.transpose() * n.b));
}

core::Pose3 applyIncrement(const core::Pose3& T, const Vec6& d) {
  core::Pose3 out = T;
  out.linear() = lio::expSO3(d.tail<3>()) * T.linear();
  out.translation() = T.translation() + d.head<3>();
  return out;
}

}  // namespace

RegistrationResult registerScan(const MapIndex& map, const std::vector<Eigen::Vector3d>& scan,
                                const core::Pose3& initial, const RegistrationParams& p) {
  RegistrationResult res;
  res.pose = initial;
  core::Pose3 T = initial;
  // Coarse: the prediction may be off by more than a fine cell, so every direction the scan
  // observes at all may move, whatever its information in metres, but (coarse.min_conditioning)
  // not the ill-conditioned ones: a slide of metres along a roadway would leak centimetres into
  // the directions the fine step keeps (their eigenvectors are tilted by a percent).
  AcceptParams coarseTest = p.accept;
  coarseTest.min_information = std::numeric_limits<double>::infinity();
  coarseTest.min_conditioning = p.coarse.min_conditioning;
  RegistrationResult scratch;
  const std::vector<Eigen::Vector3d> coarsePts = downsample(scan, 0.5 * p.coarse.voxel);
  for (int it = 0; it < p.coarse.iterations; ++it) {
    const Normal n = linearise({&map.coarse()}, coarsePts, T, p.coarse);
    if (n.inliers < 12) break;
    const Vec6 d = stepIn(n, observedDirections(n, coarseTest, scratch));
    if (!d.allFinite()) break;
    T = applyIncrement(T, d);
    if (d.head<3>().norm() < 1e-4 && d.tail<3>().norm() < 1e-5) break;
  }
  // Fine, in the observed subspace only, measured from the initial pose: a direction the
  // scan cannot see keeps the prediction even if the coarse step slid along it.
  // The cells' planes first, to convergence. Then, with knn planes (survey_points.hpp), the
  // planes through each scan point's nearest survey points, from there (they catch a point
  // only within their radius): they tell a steel set's face from the lagging beside it, so
  // they neither lift the pose nor leave the roadway's axis unobserved where sets stand every
  // metre; they decide the observed directions of the final steps. They use real scan points
  // (one per cell): a centroid of a set's face and the lagging beside it lies on neither.
  const SurveyPoints* survey = p.fine.planes == "knn" ? map.survey() : nullptr;
  const std::vector<Eigen::Vector3d> finePts = downsample(scan, 0.5 * p.fine.voxel);
  const std::vector<Eigen::Vector3d> knnPts =
      survey ? lio::voxelDownsample(scan, 0.5 * p.fine.voxel) : std::vector<Eigen::Vector3d>{};
  res.points = finePts.size();
  Normal n;  // the cells': the acceptance test's figures
  Eigen::Matrix<double, 6, Eigen::Dynamic> observed;
  std::vector<lio::VoxelPlane> knnPlanes;
  int associations = 0;
  double roundMove = 0;  // [m] of the steps since the last association
  for (int it = 0; it < 2 * p.fine.iterations; ++it) {
    n = linearise({&map.fine()}, finePts, T, p.fine);
    if (n.inliers < 12) break;
    const Normal knn = associations > 0 ? linearise({nullptr, &knnPlanes}, knnPts, T, p.fine) : Normal{};
    const Normal& step = knn.inliers >= 12 ? knn : n;
    observed = observedDirections(step, p.accept, res);
    if (observed.cols() == 0) break;
    const Vec6 d = stepIn(step, observed);
    if (!d.allFinite()) break;
    T = applyIncrement(T, d);
    roundMove += d.head<3>().norm() + kLever * d.tail<3>().norm();
    const bool converged = d.head<3>().norm() < 1e-4 && d.tail<3>().norm() < 1e-5;
    if (converged || it + 1 == p.fine.iterations) {
      // Re-associate while that still moves the pose (at most kAssociations times).
      if (!survey || associations == kAssociations || (associations > 0 && roundMove < 1e-3)) break;
      knnPlanes = associate(*survey, knnPts, T, p.fine);
      ++associations, roundMove = 0;
    }
  }
  // Whatever the coarse step did along unobserved directions is undone: take the refined pose
  // only along the observed ones, relative to the prediction.
  if (observed.cols() > 0 && observed.cols() < 6) {
    Vec6 delta;  // T = (Exp(dtheta) R0, t0 + dt)
    delta.head<3>() = T.translation() - initial.translation();
    delta.tail<3>() = lio::logSO3(T.linear() * initial.linear().transpose());
    // The observed directions are unit vectors of the translation or of the rotation part.
    const Vec6 kept = observed * (observed.transpose() * delta);
    T = applyIncrement(initial, kept);
  }
  res.inlier_share = finePts.empty() ? 0 : static_cast<double>(n.inliers) / static_cast<double>(finePts.size());
  res.rms_residual = n.inliers ? std::sqrt(n.sq / static_cast<double>(n.inliers)) : 0;
  res.jump = (T.translation() - initial.translation()).norm();
  if (res.unobserved == 6 || n.inliers < 12)
    res.test = "observability",
    res.reason =
        fmt::format("no direction is observed ({:.0f} % of the points matched a map plane, weakest std {:.2f} m)",
                    100 * res.inlier_share, res.weakest_std);
  else if (res.inlier_share < p.accept.min_inliers)
    res.test = "inliers", res.reason = fmt::format("only {:.0f} % of the points matched a map plane (need {:.0f} %)",
                                                   100 * res.inlier_share, 100 * p.accept.min_inliers);
  else if (res.rms_residual > p.accept.max_residual)
    res.test = "residual",
    res.reason = fmt::format("RMS residual {:.3f} m is above {:.3f} m", res.rms_residual, p.accept.max_residual);
  else if (res.jump > p.accept.max_jump)
    res.test = "jump", res.reason = fmt::format("the correction would move the pose {:.2f} m (more than {:.2f} m)",
                                                res.jump, p.accept.max_jump);
  res.accepted = res.reason.empty();
  res.proposed = T;
  if (res.accepted) res.pose = T;
  return res;
}

}  // namespace adit::correct
