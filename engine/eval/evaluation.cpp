#include "engine/eval/evaluation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "engine/core/error.hpp"

namespace adit::eval {

TrajectoryMetrics evaluateTrajectories(const core::Trajectory& ref, const core::Trajectory& est,
                                       const EvalParams& params, const std::string& ref_name,
                                       const std::string& est_name) {
  TrajectoryMetrics m;
  try {
    m.align_mode = alignModeOf(params.align);
  } catch (const std::invalid_argument& e) {
    throw core::Error("", "align", e.what());
  }
  if (params.rpe_unit != "frames" && params.rpe_unit != "m")
    throw core::Error("", "rpe_unit", "unknown unit '" + params.rpe_unit + "' (frames, m)");
  const DeltaUnit unit = params.rpe_unit == "m" ? DeltaUnit::Meters : DeltaUnit::Frames;
  if (unit == DeltaUnit::Frames && (!(params.rpe_delta >= 1) || std::floor(params.rpe_delta) != params.rpe_delta))
    throw core::Error("", "rpe_delta", "a delta in frames must be a whole number >= 1");
  if (unit == DeltaUnit::Meters && !(params.rpe_delta > 0))
    throw core::Error("", "rpe_delta", "a delta in metres must be positive");

  m.ref_poses = ref.size();
  m.est_poses = est.size();
  m.association = associate(ref, est, params.association, ref_name, est_name);
  const std::size_t n = m.association.size();
  m.stamps.reserve(n);
  m.ref.reserve(n);
  std::vector<core::Pose3> est_raw;
  est_raw.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& r = ref[m.association.ref_index[k]];
    m.stamps.push_back(r.stamp);
    m.ref.push_back(r.pose);
    est_raw.push_back(est[m.association.est_index[k]].pose);
    if (k > 0) m.ref_length_m += (m.ref[k].translation() - m.ref[k - 1].translation()).norm();
  }
  m.alignment = alignmentOf(m.ref, est_raw, m.align_mode, est_name);
  m.est = applyAlignment(m.alignment, est_raw);

  m.ape_translation = ape(m.ref, m.est, PoseRelation::TranslationPart);
  m.ape_rotation = ape(m.ref, m.est, PoseRelation::RotationAngleDeg);
  m.ape_full = ape(m.ref, m.est, PoseRelation::FullTransformation);

  m.rpe_pairs = rpePairs(params.rpe_pairs_from_reference ? m.ref : m.est, params.rpe_delta, unit);
  if (m.rpe_pairs.empty()) {
    throw core::Error(
        est_name, "",
        fmt::format("an RPE delta of {:g} {} leaves no pose pair among its {} associated poses ({:.1f} m of reference "
                    "path); use a smaller delta",
                    params.rpe_delta, params.rpe_unit, n, m.ref_length_m));
  }
  m.rpe_translation = rpe(m.ref, m.est, m.rpe_pairs, PoseRelation::TranslationPart);
  m.rpe_rotation = rpe(m.ref, m.est, m.rpe_pairs, PoseRelation::RotationAngleDeg);
  return m;
}

}  // namespace adit::eval
