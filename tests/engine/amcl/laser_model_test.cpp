#include "engine/amcl/laser_model.hpp"

#include <gtest/gtest.h>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/beam_set.hpp"
#include "engine/amcl/particle_set.hpp"
#include "tests/engine/amcl/test_world.hpp"

namespace adit::amcl {
namespace {

BeamSet beamsAt(const LikelihoodField& field, const core::Pose2& truth, bool maxReadings) {
  LaserParams p;
  BeamSet b;
  BeamCounts c;
  addScanBeams(test::renderScan(field, truth, 0.01, 3), core::Pose2(), core::Pose2(), core::Pose2(), p, maxReadings, b,
               c);
  return b;
}

// Weights of particles at the truth and 0.1, 0.3 m and 3 degrees off it.
std::vector<double> weights(const std::string& model, const std::string& combination) {
  const core::GridMap map = test::pillarMap();
  LaserParams p;
  p.model = model, p.combination = combination;
  const LikelihoodField field(map, p);
  const core::Pose2 truth(16, 15, 0.4);
  const BeamSet b = beamsAt(field, truth, model == "beam");
  std::vector<Particle> ps = {{truth.x, truth.y, truth.yaw, 1},
                              {truth.x + 0.1, truth.y, truth.yaw, 1},
                              {truth.x, truth.y - 0.3, truth.yaw, 1},
                              {truth.x, truth.y, truth.yaw + 3 * M_PI / 180, 1}};
  if (model == "beam")
    weighBeamModel(field, b, p, ps);
  else
    weighLikelihoodField(field, b, p, ps);
  std::vector<double> w;
  for (const auto& q : ps) w.push_back(q.w);
  return w;
}

}  // namespace

TEST(LaserModels, EveryModelAndCombinationPrefersTheTruePose) {
  for (const auto& [model, comb] : std::vector<std::pair<std::string, std::string>>{{"likelihood_field", "log_product"},
                                                                                    {"likelihood_field", "cubic_sum"},
                                                                                    {"beam", "log_product"},
                                                                                    {"beam", "cubic_sum"}}) {
    const auto w = weights(model, comb);
    EXPECT_GT(w[0], w[1]) << model << " " << comb;
    EXPECT_GT(w[1], w[2]) << model << " " << comb;
    EXPECT_GT(w[0], 1.5 * w[3]) << model << " " << comb;
  }
}

TEST(LaserModels, TheTemperedProductIsMorePeakedThanNav2sCubicSum) {
  const auto prod = weights("likelihood_field", "log_product"), cubic = weights("likelihood_field", "cubic_sum");
  EXPECT_LT(prod[2] / prod[0], cubic[2] / cubic[0]);
}

TEST(ThroughWallShare, IsZeroAtTheTruthAndLargeAtAWrongPose) {
  const core::GridMap map = test::pillarMap();
  const LikelihoodField field(map, LaserParams{});
  const core::Pose2 truth(16, 15, 0.4);
  const BeamSet b = beamsAt(field, truth, false);
  EXPECT_LT(throughWallShare(field, b, truth, 0.2), 0.02);
  EXPECT_GT(throughWallShare(field, b, core::Pose2(29, 4, 2.0), 0.2), 0.3);
  // Agreement: nearly all beams end on walls at the truth.
  EXPECT_GT(scanAgreement(field, b, truth, 0.2).share, 0.95);
}

// Unknown space only excuses a return the map has not surveyed: a wrong pose sends returns
// through walls into the unknown rock behind them, and those still count against it (leaving
// them out seeded a kidnapped vehicle on three look-alikes instead of one).
TEST(ScanAgreement, LeavesOutReturnsIntoUnsurveyedSpaceButNotThroughWallsIntoRock) {
  const core::GridMap world = test::pillarMap();
  const LikelihoodField worldField(world, LaserParams{});
  const core::Pose2 truth(16, 15, 0.4);
  const BeamSet b = beamsAt(worldField, truth, false);
  // Surveyed only within 10 m of the truth: 40 % of the returns end in unknown cells.
  const LikelihoodField near(test::surveyedWithin(world, {truth.x, truth.y}, 10.0), LaserParams{});
  ASSERT_GT(scanAgreement(near, b, truth, 0.1).off_map, 0.3);
  EXPECT_LT(scanAgreement(near, b, truth, 0.1).share, 0.7);
  EXPECT_GT(scanAgreement(near, b, truth, 0.1).judged, 0.95);
  // On the whole map, a pose 3 m south of the truth: its off-map returns cross walls into the
  // rock (of pillars, or behind the zone's edge), so every one of them is judged.
  const core::Pose2 wrong(truth.x, truth.y - 3.0, truth.yaw);
  ASSERT_GT(scanAgreement(worldField, b, wrong, 0.1).off_map, 0.15);
  EXPECT_NEAR(scanAgreement(worldField, b, wrong, 0.1).judged, scanAgreement(worldField, b, wrong, 0.1).share, 0.02);
  EXPECT_LT(scanAgreement(worldField, b, wrong, 0.1).judged, 0.6);
}

}  // namespace adit::amcl
