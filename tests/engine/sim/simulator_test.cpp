// The simulator end to end on a short scenario: what it writes, that Adit's own reader
// recognises every topic, and that the same seed gives the same log.
#include "engine/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
namespace fs = std::filesystem;

namespace {

const std::string kShort = R"(name: short
seed: 5
world:
  type: room_and_pillar
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    initial_dwell: 1
    legs:
      - waypoints: [[38, 5.5]]
sensors:
  lidar:
    columns: 128
    rings: 16
output:
  truth_cloud_density: 2
  survey_density: 1
  truth_map_resolution: 0.2
)";

struct SimRun {
  test::TempDir dir;
  sim::SimulationSummary summary;
  explicit SimRun(const std::string& yaml) {
    core::Progress p;
    summary = sim::simulate(sim::parseScenario(yaml, "short.yaml"), dir.file("out"), p);
  }
  std::string file(const std::string& name) const { return dir.file("out/" + name); }
};

const SimRun& shortRun() {
  static const SimRun run(kShort);
  return run;
}

}  // namespace

TEST(Simulator, WritesTheLogAndEveryGroundTruthProduct) {
  const SimRun& r = shortRun();
  for (const char* f : {"log.bag", "truth_front_body.tum", "truth_rear_body.tum", "world_truth.pcd", "world_survey.pcd",
                        "truth_map.yaml", "truth_map.pgm", "manifest.json"})
    EXPECT_TRUE(fs::exists(r.file(f))) << f;
  const auto manifest = nlohmann::json::parse(core::readFile(r.file("manifest.json")));
  EXPECT_EQ(manifest["simulator_version"], sim::kSimulatorVersion);
  EXPECT_EQ(manifest["scenario"]["seed"], 5);
  EXPECT_EQ(manifest["world"]["pillars"].size(), 20u);
  EXPECT_EQ(manifest["sensors"]["lasers_2d"].size(), 2u);
  const auto truth = io::readTum(r.file("truth_front_body.tum"));
  EXPECT_NEAR(truth.poses().back().pose.translation().x(), 38.0, 0.3);
  const auto map = io::readGridMap(r.file("truth_map.yaml"));
  EXPECT_DOUBLE_EQ(map.map.resolution, 0.2);
}

TEST(Simulator, AditRecognisesEveryTopicOfTheLog) {
  const io::LogReader log(shortRun().file("log.bag"));
  const auto kind = [&](const std::string& t) {
    const io::TopicInfo* i = log.topic(t);
    return i ? i->kind : io::MessageKind::Other;
  };
  EXPECT_EQ(kind("/os_cloud_node/points"), io::MessageKind::PointCloud2);
  EXPECT_EQ(kind("/imu"), io::MessageKind::Imu);
  EXPECT_EQ(kind("/scan_front"), io::MessageKind::LaserScan);
  EXPECT_EQ(kind("/scan_rear"), io::MessageKind::LaserScan);
  EXPECT_EQ(kind("/odom"), io::MessageKind::Odometry);
  EXPECT_EQ(kind("/tf_static"), io::MessageKind::Tf);
  EXPECT_EQ(kind("/joint_states"), io::MessageKind::JointState);
  EXPECT_EQ(kind("/vehicle_mode"), io::MessageKind::String);
  EXPECT_EQ(kind("/ground_truth/front_body"), io::MessageKind::Odometry);
  for (const auto& t : log.topics()) EXPECT_NE(t.kind, io::MessageKind::Other) << t.name;
  EXPECT_NEAR(log.topic("/imu")->rate_hz, 200.0, 1.0);
  EXPECT_NEAR(log.topic("/scan_front")->rate_hz, 25.0, 0.5);
  EXPECT_NEAR(log.topic("/os_cloud_node/points")->rate_hz, 10.0, 0.2);
  // The extrinsics connect the 2D LiDARs to the front body through the articulation.
  const core::TransformTree tree = log.staticTransforms();
  EXPECT_TRUE(tree.hasFrame("laser_front"));
  EXPECT_NO_THROW(tree.lookup("rear_body", "laser_rear"));
}

TEST(Simulator, SameSeedGivesTheSameLog) {
  const SimRun again(kShort);
  const io::LogReader a(shortRun().file("log.bag")), b(again.file("log.bag"));
  ASSERT_EQ(a.messageCount(), b.messageCount());
  io::LogStream sa = a.stream({"/os_cloud_node/points", "/imu", "/scan_front"});
  io::LogStream sb = b.stream({"/os_cloud_node/points", "/imu", "/scan_front"});
  std::size_t n = 0;
  while (auto ra = sa.next()) {
    auto rb = sb.next();
    ASSERT_TRUE(rb);
    ASSERT_EQ(ra->topic, rb->topic);
    ASSERT_EQ(ra->receive_time, rb->receive_time);
    if (const auto* ca = std::get_if<core::LidarScan>(&ra->message)) {
      const auto& cb = std::get<core::LidarScan>(rb->message);
      ASSERT_EQ(ca->points.size(), cb.points.size());
      for (std::size_t i = 0; i < ca->points.size(); ++i) ASSERT_EQ(ca->points[i].position, cb.points[i].position);
    } else if (const auto* ia = std::get_if<core::ImuSample>(&ra->message)) {
      ASSERT_EQ(ia->linear_acceleration, std::get<core::ImuSample>(rb->message).linear_acceleration);
    }
    ++n;
  }
  EXPECT_GT(n, 1000u);
  EXPECT_FALSE(sb.next());
}

TEST(Simulator, ADifferentSeedGivesADifferentLog) {
  std::string yaml = kShort;
  yaml.replace(yaml.find("seed: 5"), 7, "seed: 6");
  const SimRun other(yaml);
  const io::LogReader a(shortRun().file("log.bag")), b(other.file("log.bag"));
  auto ra = a.stream({"/imu"}).next(), rb = b.stream({"/imu"}).next();
  ASSERT_TRUE(ra && rb);
  EXPECT_NE(std::get<core::ImuSample>(ra->message).linear_acceleration,
            std::get<core::ImuSample>(rb->message).linear_acceleration);
}
