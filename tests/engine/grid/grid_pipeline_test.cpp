// The grid pipeline on the simulated flat loop (rp_flat_loop): the pose chain against the
// simulator's truth, maps from the true trajectory and from 2D scan matching checked
// against the true map, and the bad-input messages.
#include "engine/grid/grid_pipeline.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/grid/map_metrics.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

const std::string& flatLog() {
  static const std::string dir = test::sampleLog("rp_flat_loop");
  return dir;
}

grid::MapMetrics check(const std::string& mapYaml) {
  return grid::compareMaps(io::readGridMap(mapYaml).map, io::readGridMap(flatLog() + "/truth_map.yaml").map, {});
}

}  // namespace

TEST(PoseChain, WithoutA3DLidarTheDefaultFrameIsStillTheFrontBodyOfTheImu) {
  const io::LogReader log(test::sampleLog("rp_kidnap") + "/log.bag");
  ASSERT_TRUE(log.topicsOfKind(io::MessageKind::PointCloud2).empty());
  EXPECT_EQ(grid::defaultBaseFrame(log, io::chooseTopics(log, "", io::MessageKind::LaserScan, "sensor_msgs/LaserScan")),
            "front_body");
}

TEST(PoseChain, RearLaserPoseFromTheFrontBodyTrajectoryMatchesTheRearBodyTruth) {
  const io::LogReader log(flatLog() + "/log.bag");
  const auto topics = io::chooseTopics(log, "", io::MessageKind::LaserScan, "sensor_msgs/LaserScan");
  EXPECT_EQ(grid::defaultBaseFrame(log, topics), "front_body");
  const grid::PoseChain chain(log, io::readTum(flatLog() + "/truth_front_body.tum"), "front_body", topics, {});
  ASSERT_TRUE(chain.usesJoint());
  const core::Trajectory rear = io::readTum(flatLog() + "/truth_rear_body.tum");
  const core::Pose2 mount = core::toPose2(log.staticTransforms().lookup("rear_body", "laser_rear"));
  // In the plane (the bodies pitch independently on the floor's bumps, which the chain
  // cannot know and the flattening drops): through the four turns of the loop.
  double worst = 0, worstYaw = 0, largestJoint = 0;
  for (std::size_t i = 10; i + 10 < rear.size(); i += 7) {
    const core::Stamp t = rear[i].stamp + core::Duration::fromSeconds(0.013);
    const core::Pose2 expect = core::toPose2(*rear.at(t)) * mount;
    const core::Pose2 got = *chain.laserPose2("laser_rear", t);
    worst = std::max(worst, (expect.translation() - got.translation()).norm());
    worstYaw = std::max(worstYaw, std::abs(core::wrapAngle(expect.yaw - got.yaw)));
    largestJoint = std::max(largestJoint, std::abs(chain.jointAngle(t)));
  }
  EXPECT_GT(largestJoint, 10 * M_PI / 180);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(worstYaw, 0.2 * M_PI / 180);
}

TEST(PoseChain, AJointThatIsNotAFrameOfTheTrajectoryBodyIsNamed) {
  const io::LogReader log(flatLog() + "/log.bag");
  grid::PoseChainParams p;
  p.joint_name = "hinge";
  try {
    grid::PoseChain(log, io::readTum(flatLog() + "/truth_front_body.tum"), "front_body",
                    io::chooseTopics(log, "", io::MessageKind::LaserScan, "sensor_msgs/LaserScan"), p);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'hinge'"), std::string::npos) << e.what();
  }
}

TEST(GridPipeline, TheTrueTrajectoryOnAFlatFloorGivesWallsWithinACell) {
  test::TempDir tmp;
  core::Progress progress;
  const grid::GridInput in{flatLog() + "/log.bag", flatLog() + "/truth_front_body.tum", "", grid::GridParams{}};
  const grid::GridResult r = grid::runGrid(in, progress);
  grid::writeGridOutputs(r, in, tmp.path() + "/grid");
  const grid::GridSummary& s = r.summary;
  EXPECT_EQ(s.scans_mapped, s.scans_total);
  EXPECT_GT(s.beams.non_finite, 0u);  // the simulator drops 0.2 % of the returns as NaN
  for (const char* f :
       {"map.yaml", "map.pgm", "map_prob.yaml", "map_prob.png", "map.png", "trajectory.tum", "grid.json"})
    EXPECT_TRUE(std::filesystem::exists(tmp.path() + "/grid/" + f)) << f;
  const grid::MapMetrics m = check(tmp.path() + "/grid/map.yaml");
  EXPECT_GT(m.precision, 0.85);
  EXPECT_GT(m.recall, 0.8);
  EXPECT_LT(m.wall_mean, 0.05);
  EXPECT_LE(m.wall_p95, 0.1 + 1e-6);
  EXPECT_TRUE(m.double_walls.empty());
  EXPECT_GT(m.omega, 0.99);
}

// rp_loop_60s drives over the room-and-pillar zone's sloping floor: flattened, the pitched 2D
// LiDARs' far returns land off the walls; projected through the full pose they land on them
// (today: mean 0.046 / p95 0.200 m flattened, 0.025 / 0.100 m projected).
TEST(GridPipeline, OnASlopingFloorTheProjectedMethodDrawsTheWallsNearerTheTruthThanTheFlattened) {
  const std::string loop = test::sampleLog("rp_loop_60s");
  const core::GridMap truth = io::readGridMap(loop + "/truth_map.yaml").map;
  core::Progress progress;
  grid::MapMetrics m[2];
  const char* methods[2] = {"flattened", "projected"};
  for (int i = 0; i < 2; ++i) {
    grid::GridParams p;
    p.method = methods[i];
    const grid::GridResult r = grid::runGrid({loop + "/log.bag", loop + "/truth_front_body.tum", "", p}, progress);
    EXPECT_EQ(r.summary.method, methods[i]);
    m[i] = grid::compareMaps(r.map, truth, {});
  }
  EXPECT_LT(m[1].wall_mean, m[0].wall_mean);
  EXPECT_LT(m[1].wall_p95, m[0].wall_p95);
  EXPECT_LE(m[1].wall_p95, 0.1 + 1e-6);
  EXPECT_TRUE(m[1].double_walls.empty());
}

TEST(GridPipeline, ScanMatchingFromWheelOdometryAlignedToTheTruthMapsTheFlatLoop) {
  test::TempDir tmp;
  core::Progress progress;
  grid::GridParams p;
  p.method = "scan-matching";
  const grid::GridInput in{flatLog() + "/log.bag", "", flatLog(), p};
  const grid::GridResult r = grid::runGrid(in, progress);
  grid::writeGridOutputs(r, in, tmp.path() + "/sm");
  const grid::GridSummary& s = r.summary;
  EXPECT_EQ(s.base_frame, "rear_body");
  EXPECT_LT(s.align_rmse, 0.3);
  const grid::MapMetrics m = check(tmp.path() + "/sm/map.yaml");
  EXPECT_LT(m.wall_mean, 0.1);
  EXPECT_GT(m.omega, 0.98);
}

TEST(GridPipeline, ATrajectoryCoveringPartOfTheLogIsRefusedSayingHowMuchUnlessPartialIsAsked) {
  test::TempDir tmp;
  const core::Trajectory truth = io::readTum(flatLog() + "/truth_front_body.tum");
  std::vector<core::StampedPose> half(truth.poses().begin(), truth.poses().begin() + truth.size() / 2);
  io::writeTum(tmp.path() + "/half.tum", core::Trajectory(half));
  core::Progress progress;
  grid::GridParams p;
  try {
    grid::runGrid({flatLog() + "/log.bag", tmp.path() + "/half.tum", "", p}, progress);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), tmp.path() + "/half.tum");
    EXPECT_NE(std::string(e.what()).find("(50 %"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--partial"), std::string::npos) << e.what();
  }
  p.chain.min_coverage = 0;
  const grid::GridSummary s =
      grid::runGrid({flatLog() + "/log.bag", tmp.path() + "/half.tum", "", p}, progress).summary;
  EXPECT_NEAR(static_cast<double>(s.scans_mapped) / static_cast<double>(s.scans_total), 0.5, 0.02);
  EXPECT_GT(s.scans_uncovered, 0u);
}

TEST(GridPipeline, ATrajectoryFrameMissingFromTheExtrinsicsIsNamed) {
  test::TempDir tmp;
  core::Progress progress;
  grid::GridParams p;
  p.chain.trajectory_frame = "base_link";
  try {
    grid::runGrid({flatLog() + "/log.bag", flatLog() + "/truth_front_body.tum", "", p}, progress);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'base_link'"), std::string::npos) << e.what();
  }
}
