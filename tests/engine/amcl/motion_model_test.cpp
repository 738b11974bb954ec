#include "engine/amcl/motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/particle_set.hpp"

namespace adit::amcl {
namespace {

std::vector<Particle> cloud(int n, const core::Pose2& at) {
  return std::vector<Particle>(static_cast<std::size_t>(n), Particle{at.x, at.y, at.yaw, 1});
}

double stdOf(const std::vector<Particle>& ps, double Particle::*f) {
  double m = 0, s = 0;
  for (const auto& q : ps) m += q.*f;
  m /= static_cast<double>(ps.size());
  for (const auto& q : ps) s += (q.*f - m) * (q.*f - m);
  return std::sqrt(s / static_cast<double>(ps.size()));
}

}  // namespace

TEST(DiffMotion, WithoutNoiseMovesEveryParticleByTheOdometryStepInItsOwnFrame) {
  std::mt19937_64 rng(1);
  auto ps = cloud(3, core::Pose2(5, 5, M_PI / 2));
  // Odometry: 1 m forward and a 0.1 rad turn, in a frame rotated against the map.
  applyMotion("diff", Alphas{}, core::Pose2(0, 0, 0), core::Pose2(1, 0, 0.1), ps, rng);
  EXPECT_NEAR(ps[0].x, 5, 1e-12);
  EXPECT_NEAR(ps[0].y, 6, 1e-12);
  EXPECT_NEAR(ps[0].yaw, M_PI / 2 + 0.1, 1e-12);
}

TEST(DiffMotion, ReversingStraightIsNotTakenForAHalfTurn) {
  std::mt19937_64 rng(2);
  MotionParams p;
  p.alpha2 = p.alpha3 = p.alpha4 = 0;  // rotation noise from rotation only
  auto ps = cloud(2000, core::Pose2(0, 0, 0));
  applyMotion("diff", alphasOf(p, p.alpha3, 1), core::Pose2(0, 0, 0), core::Pose2(-1, 0, 0), ps, rng);
  EXPECT_LT(stdOf(ps, &Particle::yaw), 1e-9);
  EXPECT_NEAR(ps[0].x, -1, 1e-9);
}

TEST(DiffMotion, TranslationNoiseGrowsWithAlpha3AsLoadingModeNeeds) {
  MotionParams p;
  std::mt19937_64 rng(3);
  auto normal = cloud(4000, core::Pose2(0, 0, 0)), loading = normal;
  applyMotion("diff", alphasOf(p, p.alpha3, 1), core::Pose2(0, 0, 0), core::Pose2(1, 0, 0), normal, rng);
  applyMotion("diff", alphasOf(p, 0.09, 1), core::Pose2(0, 0, 0), core::Pose2(1, 0, 0), loading, rng);
  // Along-track spread is sqrt(alpha3) * 1 m.
  EXPECT_NEAR(stdOf(normal, &Particle::x), std::sqrt(0.05), 0.015);
  EXPECT_NEAR(stdOf(loading, &Particle::x), std::sqrt(0.09), 0.015);
}

TEST(OmniMotion, StrafeNoiseComesFromAlpha5) {
  MotionParams p;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0;
  p.alpha5 = 0.04;
  std::mt19937_64 rng(4);
  auto ps = cloud(4000, core::Pose2(0, 0, 0));
  applyMotion("omni", alphasOf(p, p.alpha3, 1), core::Pose2(0, 0, 0), core::Pose2(2, 0, 0), ps, rng);
  EXPECT_NEAR(stdOf(ps, &Particle::y), std::sqrt(0.04) * 2, 0.02);
  EXPECT_LT(stdOf(ps, &Particle::x), 1e-9);
}

}  // namespace adit::amcl
