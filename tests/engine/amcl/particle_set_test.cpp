#include "engine/amcl/particle_set.hpp"

#include <gtest/gtest.h>

#include <map>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/kld_sampling.hpp"

namespace adit::amcl {

TEST(SystematicResampling, KeepsEachParticleInProportionToItsWeight) {
  ParticleSet s;
  s.particles() = {{0, 0, 0, 0.5}, {1, 0, 0, 0.25}, {2, 0, 0, 0.125}, {3, 0, 0, 0.125}};
  std::mt19937_64 rng(3);
  s.resample(1000, rng);
  std::map<double, int> n;
  for (const auto& q : s.particles()) ++n[q.x];
  // Low-variance resampling: each count is within one of N * w.
  EXPECT_NEAR(n[0], 500, 1);
  EXPECT_NEAR(n[1], 250, 1);
  EXPECT_NEAR(n[2], 125, 1);
  EXPECT_NEAR(n[3], 125, 1);
  EXPECT_NEAR(s.particles()[0].w, 1e-3, 1e-12);
}

TEST(EffectiveSampleSize, IsNForUniformAndOneForADegenerateSet) {
  ParticleSet s;
  s.particles().resize(200);
  s.setUniform();
  EXPECT_NEAR(s.effectiveSampleSize(), 200, 1e-9);
  for (auto& q : s.particles()) q.w = 0;
  s.particles()[7].w = 1;
  EXPECT_NEAR(s.effectiveSampleSize(), 1, 1e-12);
}

TEST(KldCount, GrowsWithTheSpreadOfTheParticles) {
  FilterParams p;
  const double z = kldZ(p.kld_z, p.kld_z_mode);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  ParticleSet tight, wide;
  for (int i = 0; i < 5000; ++i) {
    tight.particles().push_back({0.05 * g(rng), 0.05 * g(rng), 0.01 * g(rng), 1});
    wide.particles().push_back({5 * g(rng), 5 * g(rng), 3 * g(rng), 1});
  }
  tight.normalize(), wide.normalize();
  EXPECT_EQ(tight.kldCount(p, z), static_cast<std::size_t>(p.min_particles));
  EXPECT_EQ(wide.kldCount(p, z), static_cast<std::size_t>(p.max_particles));
}

TEST(PoseEstimate, IsTheMeanAndCovarianceOfTheHeaviestCluster) {
  FilterParams p;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0, 1);
  ParticleSet s;
  for (int i = 0; i < 3000; ++i) s.particles().push_back({10 + 0.1 * g(rng), 5 + 0.2 * g(rng), 3.1 + 0.02 * g(rng), 2});
  for (int i = 0; i < 3000; ++i) s.particles().push_back({-20 + 0.1 * g(rng), 0.1 * g(rng), 0, 1});
  s.normalize();
  const PoseEstimate e = s.estimate(p);
  EXPECT_EQ(e.clusters, 2);
  EXPECT_NEAR(e.cluster_weight, 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(e.pose.x, 10, 0.01);
  EXPECT_NEAR(e.pose.y, 5, 0.02);
  EXPECT_NEAR(std::abs(e.pose.yaw), 3.1, 0.01);  // near +-pi: the circular mean
  EXPECT_NEAR(std::sqrt(e.cov(0, 0)), 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(e.cov(1, 1)), 0.2, 0.02);
  EXPECT_NEAR(std::sqrt(e.cov(2, 2)), 0.02, 0.003);
}

}  // namespace adit::amcl
