// The worked examples: closed-form cases whose errors and statistics are computed here by
// hand, independently of the implementation, and checked to 1e-9.
#include "engine/eval/trajectory_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/eval/evaluation.hpp"

using namespace adit;
using eval::PoseRelation;

namespace {

core::Trajectory fromPoses(const std::vector<core::Pose3>& poses, double t0 = 1000, double dt = 0.1) {
  core::Trajectory t;
  for (std::size_t i = 0; i < poses.size(); ++i)
    t.push_back({core::Stamp::fromSeconds(t0 + dt * static_cast<double>(i)), poses[i]});
  return t;
}

/// A climbing, turning path (non-degenerate for Umeyama) with the heading along it.
std::vector<core::Pose3> helixPoses(int n) {
  std::vector<core::Pose3> p;
  for (int i = 0; i < n; ++i) {
    const double a = 0.1 * i;
    p.push_back(core::makePose3(20 * std::cos(a), 20 * std::sin(a), 0.2 * i, 0.01 * i, 0, a + M_PI / 2));
  }
  return p;
}

}  // namespace

TEST(WorkedExample, ApeOfAnEstimateOffsetByATenthPerPoseMatchesHandComputedStatistics) {
  // ref on the x axis, est offset by (0, 0.1 i): APE_i = 0.1 i for i = 0..n-1, n = 6.
  const int n = 6;
  std::vector<core::Pose3> ref, est;
  for (int i = 0; i < n; ++i) {
    ref.push_back(core::makePose3(i, 0, 0, 0, 0, 0));
    est.push_back(core::makePose3(i, 0.1 * i, 0, 0, 0, 0));
  }
  // By hand: e = 0, .1, .2, .3, .4, .5; sum e^2 = .01 (0+1+4+9+16+25) = .55;
  // mean = .25; median = (.2 + .3) / 2 = .25; rmse = sqrt(.55 / 6);
  // population variance = .55 / 6 - .25^2 = .0291666...; std = sqrt of it.
  const double mean = 0.25, sse = 0.55, rmse = std::sqrt(0.55 / 6), stdev = std::sqrt(0.55 / 6 - 0.0625);

  for (const auto& m : {eval::ape(ref, est, PoseRelation::TranslationPart), [&] {
                          eval::EvalParams p;
                          p.align = "none";
                          return eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p).ape_translation;
                        }()}) {
    ASSERT_EQ(m.errors.size(), 6u);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(m.errors[static_cast<std::size_t>(i)], 0.1 * i, 1e-9);
    EXPECT_NEAR(m.stats.rmse, rmse, 1e-9);
    EXPECT_NEAR(m.stats.mean, mean, 1e-9);
    EXPECT_NEAR(m.stats.median, 0.25, 1e-9);
    EXPECT_NEAR(m.stats.std, stdev, 1e-9);
    EXPECT_NEAR(m.stats.min, 0.0, 1e-9);
    EXPECT_NEAR(m.stats.max, 0.5, 1e-9);
    EXPECT_NEAR(m.stats.sse, sse, 1e-9);
    EXPECT_EQ(m.stats.count, 6u);
  }
}

TEST(WorkedExample, Se3AlignmentOfARotatedAndShiftedEstimateGivesZeroApe) {
  // est = T^-1 ref, T = 90 deg about z and a shift: SE(3) alignment undoes T exactly.
  const auto ref = helixPoses(50);
  const core::Pose3 T = core::makePose3(7, -3, 2, 0, 0, M_PI / 2);
  std::vector<core::Pose3> est;
  for (const auto& p : ref) est.push_back(T.inverse() * p);
  eval::EvalParams p;
  p.align = "se3";
  const auto m = eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p);
  EXPECT_LT((m.alignment.rotation - T.linear()).norm(), 1e-9);
  EXPECT_LT((m.alignment.translation - T.translation()).norm(), 1e-9);
  EXPECT_LT(m.ape_translation.stats.max, 1e-9);
  EXPECT_LT(m.ape_rotation.stats.max, 1e-6);
  EXPECT_LT(m.ape_full.stats.max, 1e-9);
  EXPECT_LT(m.rpe_translation.stats.max, 1e-9);
  // Unaligned, every pose is off; RPE does not care about a rigid offset.
  p.align = "none";
  const auto raw = eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p);
  EXPECT_GT(raw.ape_translation.stats.min, 1.0);
  EXPECT_NEAR(raw.ape_rotation.stats.mean, 90.0, 1e-9);
  EXPECT_LT(raw.rpe_translation.stats.max, 1e-9);
}

TEST(WorkedExample, Sim3AlignmentRecoversAScaleOfTwo) {
  // est = half-size copy of ref in another frame: Sim(3) finds scale 2 and APE 0.
  const auto ref = helixPoses(40);
  const core::Pose3 T = core::makePose3(-4, 9, 0.5, 0.1, 0, -1.0);
  std::vector<core::Pose3> est;
  for (const auto& q : ref) {
    core::Pose3 e = T.inverse() * q;
    e.translation() *= 0.5;
    est.push_back(e);
  }
  eval::EvalParams p;
  p.align = "sim3";
  const auto m = eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p);
  EXPECT_NEAR(m.alignment.scale, 2.0, 1e-9);
  EXPECT_LT(m.ape_translation.stats.rmse, 1e-9);
  EXPECT_LT(m.ape_rotation.stats.rmse, 1e-6);
}

TEST(WorkedExample, OriginAlignmentMatchesTheFirstPoseAndKeepsTheDrift) {
  // est starts at identity (a LIO frame) and drifts by 1 % along x: after origin alignment
  // the error at pose i is 0.01 * (distance travelled).
  std::vector<core::Pose3> ref, est;
  for (int i = 0; i < 11; ++i) {
    ref.push_back(core::makePose3(200 + i, 5, 1.5, 0, 0, 0));
    est.push_back(core::makePose3(1.01 * i, 0, 0, 0, 0, 0));
  }
  eval::EvalParams p;
  p.align = "origin";
  const auto m = eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p);
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(m.ape_translation.errors[static_cast<std::size_t>(i)], 0.01 * i, 1e-9);
}

TEST(Ape, RotationPartIsTheAngleOfRrefTransposeRestInDegrees) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const core::Pose3 ref = core::makePose3(1, 2, 3, 0.2, -0.1, 1.0);
  core::Pose3 est = ref;
  est.linear() = ref.linear() * Eigen::AngleAxisd(0.3, axis).toRotationMatrix();
  const auto m = eval::ape({ref}, {est}, PoseRelation::RotationAngleDeg);
  EXPECT_NEAR(m.errors[0], 0.3 * 180 / M_PI, 1e-9);
  // Full transformation: |E - I|_F with E = est^-1 ref = (R^T, 0): sqrt(4 (1 - cos 0.3)).
  EXPECT_NEAR(eval::ape({ref}, {est}, PoseRelation::FullTransformation).errors[0], std::sqrt(4 * (1 - std::cos(0.3))),
              1e-9);
}

TEST(Rpe, FramesPairEveryDeltaFramesAndMeasureTheRelativeDrift) {
  // ref x = i, est x = 1.1 i: over delta frames the relative error is 0.1 * delta.
  std::vector<core::Pose3> ref, est;
  for (int i = 0; i <= 10; ++i) {
    ref.push_back(core::makePose3(i, 0, 0, 0, 0, 0));
    est.push_back(core::makePose3(1.1 * i, 0, 0, 0, 0, 0.01 * i));  // and 0.01 rad of extra yaw per frame
  }
  const auto pairs2 = eval::rpePairs(ref, 2, eval::DeltaUnit::Frames);
  ASSERT_EQ(pairs2.size(), 5u);
  EXPECT_EQ(pairs2.front(), std::make_pair(std::size_t{0}, std::size_t{2}));
  EXPECT_EQ(pairs2.back(), std::make_pair(std::size_t{8}, std::size_t{10}));
  const auto pairs3 = eval::rpePairs(ref, 3, eval::DeltaUnit::Frames);
  ASSERT_EQ(pairs3.size(), 3u);  // (0,3) (3,6) (6,9), as numpy.arange(0, 11, 3)
  EXPECT_EQ(pairs3.back(), std::make_pair(std::size_t{6}, std::size_t{9}));

  const auto rot = eval::rpe(ref, est, pairs2, PoseRelation::RotationAngleDeg);
  for (double e : rot.errors) EXPECT_NEAR(e, 0.02 * 180 / M_PI, 1e-9);
  // Translation: E = Q^-1 P with Q = (2, 0, 0) and P = Rz(0.01 i)^T (2.2 cos, 2.2 sin ...)
  // expressed at pose i; its translation is P's minus Q's in Q's frame (Q has no rotation).
  const auto tr = eval::rpe(ref, est, pairs2, PoseRelation::TranslationPart);
  ASSERT_EQ(tr.errors.size(), 5u);
  for (std::size_t k = 0; k < pairs2.size(); ++k) {
    const double yaw_i = 0.01 * static_cast<double>(pairs2[k].first);
    const Eigen::Vector3d p_rel = Eigen::AngleAxisd(-yaw_i, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(2.2, 0, 0);
    EXPECT_NEAR(tr.errors[k], (p_rel - Eigen::Vector3d(2, 0, 0)).norm(), 1e-9);
    EXPECT_EQ(tr.index[k], pairs2[k].second);
  }
}

TEST(Rpe, MetresPairPosesByPathLengthAsEvoDoes) {
  // ref x = 0.5 i: with delta 2 m evo keeps the poses at 2, 4, 6, ... m of path (pose 4
  // first, not pose 0) and pairs consecutive ones.
  std::vector<core::Pose3> ref, est;
  for (int i = 0; i <= 21; ++i) {
    ref.push_back(core::makePose3(0.5 * i, 0, 0, 0, 0, 0));
    est.push_back(core::makePose3(0.55 * i, 0, 0, 0, 0, 0));
  }
  const auto pairs = eval::rpePairs(ref, 2.0, eval::DeltaUnit::Meters);
  const eval::IdPairs expected = {{4, 8}, {8, 12}, {12, 16}, {16, 20}};
  EXPECT_EQ(pairs, expected);
  const auto m = eval::rpe(ref, est, pairs, PoseRelation::TranslationPart);
  for (double e : m.errors) EXPECT_NEAR(e, 0.2, 1e-9);

  eval::EvalParams p;
  p.align = "none";
  p.rpe_unit = "m";
  p.rpe_delta = 2;
  const auto all = eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p);
  EXPECT_EQ(all.rpe_pairs, expected);
  EXPECT_NEAR(all.rpe_translation.stats.rmse, 0.2, 1e-9);
  // Pairs along the estimate (evo's default) see 0.55 m steps: 4 (2.2 m), 8, 12, 16, 20.
  p.rpe_pairs_from_reference = false;
  EXPECT_EQ(eval::evaluateTrajectories(fromPoses(ref), fromPoses(est), p).rpe_pairs, expected);
}

TEST(Rpe, ADeltaThatLeavesNoPairIsAnErrorNamingTheEstimate) {
  std::vector<core::Pose3> ref;
  for (int i = 0; i < 10; ++i) ref.push_back(core::makePose3(i, 0, 0, 0, 0, 0));
  eval::EvalParams p;
  p.align = "none";
  p.rpe_unit = "m";
  p.rpe_delta = 100;
  try {
    eval::evaluateTrajectories(fromPoses(ref), fromPoses(ref), p, "ref.tum", "est.tum");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), "est.tum");
    EXPECT_NE(std::string(e.what()).find("100 m leaves no pose pair"), std::string::npos) << e.what();
  }
  p.rpe_unit = "frames";
  p.rpe_delta = 1.5;
  EXPECT_THROW(eval::evaluateTrajectories(fromPoses(ref), fromPoses(ref), p), core::Error);
  p.rpe_delta = 1;
  p.align = "affine";
  EXPECT_THROW(eval::evaluateTrajectories(fromPoses(ref), fromPoses(ref), p), core::Error);
}

TEST(Evaluation, AssociatesJitteredStampsBeforeComparing) {
  // The estimate at 10 Hz with +-5 ms jitter against a 100 Hz reference.
  std::vector<core::Pose3> refPoses = helixPoses(300);
  const core::Trajectory ref = fromPoses(refPoses, 50, 0.01);
  core::Trajectory est;
  for (int i = 0; i < 30; ++i) {
    const double t = 50 + 0.1 * i + (i % 2 ? 0.004 : -0.003);
    const std::size_t k = static_cast<std::size_t>(std::lround((t - 50) / 0.01));
    if (t < 50) continue;
    est.push_back({core::Stamp::fromSeconds(t), refPoses[k]});
  }
  eval::EvalParams p;
  p.align = "none";
  const auto m = eval::evaluateTrajectories(ref, est, p);
  EXPECT_EQ(m.association.size(), est.size());
  EXPECT_LT(m.ape_translation.stats.max, 1e-12);  // each pose met its own reference stamp
}
