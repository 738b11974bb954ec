#include "engine/correct/correction_worker.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/engine/correct/synthetic_roadway.hpp"

namespace adit::correct {
namespace {

using test::poseOf;

CorrectionJob jobAt(const core::PointCloud& world, const core::Pose3& truth, const core::Pose3& T_GM) {
  CorrectionJob job;
  job.stamp = core::Stamp::fromSeconds(12.5);
  job.T_lio = T_GM.inverse() * poseOf(30.3, 0.1, 1.6, 4);  // the prediction T_GM * T_lio is off
  job.T_GM = T_GM;
  job.points = test::scanAt(world, truth);
  return job;
}

}  // namespace

TEST(CorrectionWorker, ReturnsTheSameResultAsRegisteringInPlaceWithItsComputeTime) {
  const RegistrationParams p;
  const MapIndex map(test::roadway(true, 1), p, "map.pcd");
  const core::Pose3 truth = poseOf(30, 0.3, 1.5, 2), T_GM = poseOf(1, 2, 0, 10);
  CorrectionWorker worker(map, p);
  EXPECT_TRUE(worker.idle());
  CorrectionJob job = jobAt(test::roadway(true, 2), truth, T_GM);
  const RegistrationResult direct = registerScan(map, job.points, job.T_GM * job.T_lio, p);
  worker.submit(job);
  EXPECT_FALSE(worker.idle());
  EXPECT_THROW(worker.submit(job), std::logic_error);  // one at a time
  const auto done = worker.waitUntilStartedPlus(60);
  ASSERT_TRUE(done.has_value());
  EXPECT_TRUE(worker.idle());
  EXPECT_EQ(done->job.stamp, job.stamp);
  EXPECT_GT(done->compute_s, 0.0);
  ASSERT_TRUE(done->result.accepted) << done->result.reason;
  EXPECT_TRUE(done->result.pose.isApprox(direct.pose, 1e-12));
  EXPECT_LT((done->result.pose.translation() - truth.translation()).norm(), 0.02);
}

TEST(CorrectionWorker, HandsOutEachResultOnceAndThenTakesTheNextJob) {
  const RegistrationParams p;
  const MapIndex map(test::roadway(true, 1), p, "map.pcd");
  CorrectionWorker worker(map, p);
  EXPECT_FALSE(worker.poll().has_value());  // nothing submitted
  const CorrectionJob job = jobAt(test::roadway(true, 2), poseOf(30, 0.3, 1.5, 2), core::Pose3::Identity());
  for (int round = 0; round < 2; ++round) {
    worker.submit(job);
    ASSERT_TRUE(worker.waitUntilStartedPlus(60).has_value()) << round;
    EXPECT_FALSE(worker.poll().has_value()) << round;  // already collected
    EXPECT_TRUE(worker.idle()) << round;
  }
}

}  // namespace adit::correct
