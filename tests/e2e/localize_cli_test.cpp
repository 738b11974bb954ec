// End-to-end: `adit localize` on the sample log's corridor with a map drawn for it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/amcl/replay_record.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_bag.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
namespace sb = adit::test::sample_bag;

namespace {

class LocalizeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new adit::test::TempDir;
    bag_ = dir_->file("sample.bag");
    adit::test::writeSampleBag(bag_);
    // The corridor of the sample log: walls at y = +-3 m, unknown rock behind them.
    adit::core::GridMap m(400, 160, 0.05, adit::core::Pose2(-5, -4, 0), -1);
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const double wy = -4 + (y + 0.5) * 0.05;
        if (std::abs(wy) < sb::kHalfWidth)
          m.at(x, y) = 0;
        else if (std::abs(wy) < sb::kHalfWidth + 0.1)
          m.at(x, y) = 100;
      }
    map_ = dir_->file("corridor.yaml");
    adit::io::writeGridMap(map_, m);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string read(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  static adit::test::TempDir* dir_;
  static std::string bag_, map_;
};
adit::test::TempDir* LocalizeCli::dir_ = nullptr;
std::string LocalizeCli::bag_, LocalizeCli::map_;

}  // namespace

TEST_F(LocalizeCli, TracksTheCorridorAndReportsTheLoadingMode) {
  const std::string out = dir_->file("loc");
  const auto r =
      runAdit("localize " + quote(bag_) + " --map " + quote(map_) + " --initial-pose 0,0,0 --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto poses = adit::io::readTum(out + "/poses.tum");
  ASSERT_GT(poses.size(), 100u);
  // The vehicle drives along the corridor's axis: the walls keep the estimate on it.
  for (const auto& p : poses.poses()) EXPECT_NEAR(p.pose.translation().y(), 0.0, 0.1);
  // Along the featureless corridor only odometry says how far: the estimate follows it within
  // the random walk of the motion noise (about 0.25 m, 1 sigma, over the 5 m).
  EXPECT_NEAR(poses.poses().back().pose.translation().x(), sb::kSpeed * sb::kDuration, 0.75);
  const std::string events = read(out + "/events.json");
  EXPECT_NE(events.find("\"loading_start\""), std::string::npos) << events;
  for (const char* f : {"covariance.csv", "localize.json", "localize.md"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
}

TEST_F(LocalizeCli, AnInitialPoseInRockIsBadInput) {
  const auto r = runAdit("localize " + quote(bag_) + " --map " + quote(map_) + " --initial-pose 0,3.05,0 --out " +
                         quote(dir_->file("rock")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("corridor.yaml: initial pose: (0.00, 3.05) is not in free space of the map (occupied)"),
            std::string::npos)
      << r.err;
}

TEST_F(LocalizeCli, ScansLandingOffTheMapGiveAWarningWithTheirShare) {
  // A map of only the first 6 m of the corridor, behind the start (as if it were made in
  // another frame): nearly all beams land beyond it.
  const auto map = adit::io::readGridMap(map_);
  adit::core::GridMap cut(120, map.map.height, map.map.resolution, map.map.origin);
  for (int y = 0; y < cut.height; ++y)
    for (int x = 0; x < cut.width; ++x) cut.at(x, y) = map.map.at(x, y);
  const std::string yaml = dir_->file("cut.yaml");
  adit::io::writeGridMap(yaml, cut);
  const auto r = runAdit("localize " + quote(bag_) + " --map " + quote(yaml) + " --initial-pose 0.5,0,0 --out " +
                         quote(dir_->file("cut")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of the beams land off the map or in unknown space"), std::string::npos) << r.err;
}

TEST_F(LocalizeCli, RecordsParticlesAndScansForTheReplayAtItsRate) {
  const std::string out = dir_->file("loc-replay");
  const auto r = runAdit("localize " + quote(bag_) + " --map " + quote(map_) + " --initial-pose 0,0,0 --out " +
                         quote(out) + " --set replay.rate_hz=4 --set replay.max_particles=50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frames = adit::amcl::readReplay(out + "/replay.bin");
  const auto poses = adit::io::readTum(out + "/poses.tum");
  const double span = (poses.endTime() - poses.startTime()).seconds();
  // A frame every 0.25 s of log, and one more at each event (the loading mode's two).
  EXPECT_GE(frames.size(), static_cast<std::size_t>(span * 4));
  EXPECT_LE(frames.size(), static_cast<std::size_t>(span * 4) + 2 + 4);
  for (const auto& f : frames) {
    ASSERT_EQ(f.particles.size(), 50u);
    ASSERT_FALSE(f.scan.empty());
    // The particles sit around the estimate, and the scan's points on the corridor's walls
    // once placed at it.
    double mean = 0;
    for (const auto& p : f.particles) mean += p.y() / 50.0;
    EXPECT_NEAR(mean, f.pose.y, 0.1);
    for (const auto& s : f.scan) {
      const adit::core::Pose2 at = f.pose;
      const double wy = at.y + std::sin(at.yaw) * s.x() + std::cos(at.yaw) * s.y();
      EXPECT_NEAR(std::abs(wy), sb::kHalfWidth, 0.15);
    }
  }
}
