// Trajectory evaluation on a 100k-pose trajectory (about 2.8 h at 10 Hz, or 17 min at
// 100 Hz): the whole step (association, SE(3) alignment, APE and RPE) and its parts.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/eval/evaluation.hpp"

using namespace adit;

namespace {

constexpr int kPoses = 100000;

const core::Trajectory& reference() {
  static const core::Trajectory t = [] {
    std::vector<core::StampedPose> p;
    p.reserve(kPoses);
    for (int i = 0; i < kPoses; ++i) {
      const double s = 0.15 * i, yaw = 0.14 * std::sin(s / 300);
      p.push_back({core::Stamp::fromSeconds(1e9 + 0.1 * i),
                   core::makePose3(s, 40 * std::sin(s / 400), 1.5 + 0.02 * s / 100, 0, 0.01, yaw)});
    }
    return core::Trajectory(std::move(p));
  }();
  return t;
}

/// Drifting, rotated, with 3 ms of stamp jitter.
const core::Trajectory& estimate() {
  static const core::Trajectory t = [] {
    const core::Pose3 T = core::makePose3(5, -2, 0.3, 0, 0, 0.4);
    std::vector<core::StampedPose> p;
    p.reserve(kPoses);
    for (int i = 0; i < kPoses; ++i) {
      core::Pose3 q = reference()[static_cast<std::size_t>(i)].pose;
      q.translation() *= 1.001;
      p.push_back({core::Stamp::fromSeconds(1e9 + 0.1 * i + ((i % 3) - 1) * 0.003), T * q});
    }
    return core::Trajectory(std::move(p));
  }();
  return t;
}

void BM_EvaluateApeRpe100k(benchmark::State& state) {
  eval::EvalParams p;
  p.align = "se3";
  p.rpe_unit = state.range(0) ? "m" : "frames";
  p.rpe_delta = state.range(0) ? 100 : 1;
  for (auto _ : state) benchmark::DoNotOptimize(eval::evaluateTrajectories(reference(), estimate(), p));
  state.SetItemsProcessed(state.iterations() * kPoses);
}
BENCHMARK(BM_EvaluateApeRpe100k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Associate100k(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(eval::associate(reference(), estimate(), eval::AssociationParams{}));
  state.SetItemsProcessed(state.iterations() * kPoses);
}
BENCHMARK(BM_Associate100k)->Unit(benchmark::kMillisecond);

void BM_Umeyama100k(benchmark::State& state) {
  Eigen::Matrix3Xd src(3, kPoses), dst(3, kPoses);
  for (int i = 0; i < kPoses; ++i) {
    src.col(i) = estimate()[static_cast<std::size_t>(i)].pose.translation();
    dst.col(i) = reference()[static_cast<std::size_t>(i)].pose.translation();
  }
  for (auto _ : state) benchmark::DoNotOptimize(eval::umeyama(src, dst, true));
  state.SetItemsProcessed(state.iterations() * kPoses);
}
BENCHMARK(BM_Umeyama100k)->Unit(benchmark::kMillisecond);

void BM_ApeRpeOnAssociatedPoses100k(benchmark::State& state) {
  std::vector<core::Pose3> ref, est;
  for (int i = 0; i < kPoses; ++i) {
    ref.push_back(reference()[static_cast<std::size_t>(i)].pose);
    est.push_back(estimate()[static_cast<std::size_t>(i)].pose);
  }
  const auto pairs = eval::rpePairs(ref, 1, eval::DeltaUnit::Frames);
  for (auto _ : state) {
    benchmark::DoNotOptimize(eval::ape(ref, est, eval::PoseRelation::TranslationPart));
    benchmark::DoNotOptimize(eval::ape(ref, est, eval::PoseRelation::RotationAngleDeg));
    benchmark::DoNotOptimize(eval::rpe(ref, est, pairs, eval::PoseRelation::TranslationPart));
    benchmark::DoNotOptimize(eval::rpe(ref, est, pairs, eval::PoseRelation::RotationAngleDeg));
  }
  state.SetItemsProcessed(state.iterations() * kPoses);
}
BENCHMARK(BM_ApeRpeOnAssociatedPoses100k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
