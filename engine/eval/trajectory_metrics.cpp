#include "engine/eval/trajectory_metrics.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/core/angles.hpp"

namespace adit::eval {
namespace {

/// The angle of a rotation via its quaternion (as scipy's rotvec norm): exact near 0 and pi.
double rotationAngleDeg(const Eigen::Matrix3d& R) {
  return std::abs(Eigen::AngleAxisd(Eigen::Quaterniond(R).normalized()).angle()) * core::kDegPerRad;
}

double errorOf(const core::Pose3& E, PoseRelation relation) {
  switch (relation) {
    case PoseRelation::TranslationPart: return E.translation().norm();
    case PoseRelation::RotationAngleDeg: return rotationAngleDeg(E.linear());
    case PoseRelation::FullTransformation: return (E.matrix() - Eigen::Matrix4d::Identity()).norm();
  }
  return 0;
}

}  // namespace

const char* toString(PoseRelation r) {
  switch (r) {
    case PoseRelation::TranslationPart: return "translation part";
    case PoseRelation::RotationAngleDeg: return "rotation angle";
    case PoseRelation::FullTransformation: return "full transformation";
  }
  return "";
}

const char* unitOf(PoseRelation r) {
  switch (r) {
    case PoseRelation::TranslationPart: return "m";
    case PoseRelation::RotationAngleDeg: return "deg";
    case PoseRelation::FullTransformation: return "";
  }
  return "";
}

MetricResult ape(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, PoseRelation relation) {
  if (ref.empty() || ref.size() != est.size())
    throw std::invalid_argument("ape: pose lists empty or of different size");
  MetricResult r;
  r.errors.reserve(ref.size());
  r.index.reserve(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (relation == PoseRelation::TranslationPart)
      r.errors.push_back((est[i].translation() - ref[i].translation()).norm());
    else if (relation == PoseRelation::RotationAngleDeg)
      r.errors.push_back(rotationAngleDeg(ref[i].linear().transpose() * est[i].linear()));
    else
      r.errors.push_back(errorOf(est[i].inverse(Eigen::Isometry) * ref[i], relation));  // evo's ape_base
    r.index.push_back(i);
  }
  r.stats = computeStatistics(r.errors);
  return r;
}

IdPairs rpePairs(const std::vector<core::Pose3>& poses, double delta, DeltaUnit unit) {
  std::vector<std::size_t> ids;
  if (unit == DeltaUnit::Frames) {
    if (!(delta >= 1) || std::floor(delta) != delta)
      throw std::invalid_argument("rpePairs: a delta in frames must be a whole number >= 1");
    const auto step = static_cast<std::size_t>(delta);
    for (std::size_t i = 0; i < poses.size(); i += step) ids.push_back(i);
  } else {
    if (!(delta > 0)) throw std::invalid_argument("rpePairs: a delta in metres must be positive");
    double path = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (i > 0) path += (poses[i].translation() - poses[i - 1].translation()).norm();
      if (path >= delta) {
        ids.push_back(i);
        path = 0;
      }
    }
  }
  IdPairs pairs;
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.emplace_back(ids[k - 1], ids[k]);
  return pairs;
}

MetricResult rpe(const std::vector<core::Pose3>& ref, const std::vector<core::Pose3>& est, const IdPairs& pairs,
                 PoseRelation relation) {
  if (ref.size() != est.size() || pairs.empty())
    throw std::invalid_argument("rpe: pose lists of different size or no pairs");
  MetricResult r;
  r.errors.reserve(pairs.size());
  r.index.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    const core::Pose3 Q = ref[i].inverse(Eigen::Isometry) * ref[j];
    const core::Pose3 P = est[i].inverse(Eigen::Isometry) * est[j];
    r.errors.push_back(errorOf(Q.inverse(Eigen::Isometry) * P, relation));
    r.index.push_back(j);
  }
  r.stats = computeStatistics(r.errors);
  return r;
}

}  // namespace adit::eval
