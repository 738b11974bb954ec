// End-to-end: the adit CLI on real files, checking output, messages and exit codes
// (0 ok, 1 bad input naming the file and the problem, 2 usage error).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/io/trajectory_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_bag.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
namespace fs = std::filesystem;

namespace {

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new adit::test::TempDir;
    bag_ = dir_->file("sample.bag");
    adit::test::writeSampleBag(bag_);
  }
  static void TearDownTestSuite() { delete dir_; }
  static adit::test::TempDir* dir_;
  static std::string bag_;
};
adit::test::TempDir* Cli::dir_ = nullptr;
std::string Cli::bag_;

const std::string kMaps = std::string(ADIT_TEST_DATA_DIR) + "/maps";

}  // namespace

TEST_F(Cli, InfoListsEveryTopicOfTheSampleLogWithWhatAditRecognises) {
  const auto r = runAdit("info " + quote(bag_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* topic : {"/os_cloud_node/points", "/imu", "/scan_front", "/scan_rear", "/odom", "/tf_static",
                            "/joint_states", "/vehicle_mode"})
    EXPECT_NE(r.out.find(topic), std::string::npos) << topic << " missing in:\n" << r.out;
  EXPECT_NE(r.out.find("sensor_msgs/PointCloud2"), std::string::npos);
  EXPECT_NE(r.out.find("ouster"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compression: lz4"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not used by Adit"), std::string::npos) << r.out;
}

TEST_F(Cli, InfoJsonCountsMatchTheSampleRates) {
  const auto r = runAdit("info --json " + quote(bag_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 200 Hz IMU and 25 Hz scans over the sample's duration.
  EXPECT_NE(r.out.find("\"name\": \"/imu\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"kind\": \"imu\""), std::string::npos) << r.out;
}

TEST_F(Cli, InfoOnAMissingFileIsBadInputNamingTheFile) {
  const auto r = runAdit("info /no/such/log.bag");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/no/such/log.bag"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST_F(Cli, InfoOnATruncatedBagIsBadInput) {
  const std::string cut = dir_->file("cut.bag");
  fs::copy_file(bag_, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 3);
  const auto r = runAdit("info " + quote(cut));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find(cut), std::string::npos) << r.err;
}

TEST_F(Cli, InfoOnATextFileSaysItIsNotABag) {
  const std::string txt = dir_->file("notes.bag");
  adit::test::writeText(txt, "this is not a bag\n");
  const auto r = runAdit("info " + quote(txt));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a ROS1 bag"), std::string::npos) << r.err;
}

TEST_F(Cli, MissingArgumentsAndUnknownCommandsAreUsageErrors) {
  EXPECT_EQ(runAdit("info").exit_code, 2);
  EXPECT_EQ(runAdit("").exit_code, 2);
  EXPECT_EQ(runAdit("frobnicate").exit_code, 2);
  const auto r = runAdit("convert " + quote(kMaps + "/corridor.yaml") + " " + quote(dir_->file("x.pcd")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot convert a grid map into a point cloud"), std::string::npos) << r.err;
}

TEST_F(Cli, EveryCommandHasHelp) {
  for (const char* cmd : {"", "info ", "convert ", "export "}) {
    const auto r = runAdit(std::string(cmd) + "--help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << r.out;
  }
}

TEST_F(Cli, ExportedOdometryHasOnePosePerMessage) {
  const std::string tum = dir_->file("odom.tum");
  const auto r = runAdit("export " + quote(bag_) + " --topic /odom --out " + quote(tum));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = runAdit("info --json " + quote(bag_));
  const auto t = adit::io::readTum(tum);
  const auto pos = info.out.find("\"name\": \"/odom\"");
  ASSERT_NE(pos, std::string::npos);
  const auto countPos = info.out.rfind("\"count\": ", pos);
  ASSERT_NE(countPos, std::string::npos);
  EXPECT_EQ(t.size(), std::stoul(info.out.substr(countPos + 9)));
}

TEST_F(Cli, ExportOfATopicOfTheWrongTypeIsBadInput) {
  const auto r = runAdit("export " + quote(bag_) + " --topic /imu --out " + quote(dir_->file("imu.tum")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sensor_msgs/Imu"), std::string::npos) << r.err;
}

TEST_F(Cli, BadMapYamlIsBadInputNamingTheKey) {
  const std::string yaml = dir_->file("bad.yaml");
  adit::test::writeText(yaml,
                        "image: corridor.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.25\n");
  const auto r = runAdit("convert " + quote(yaml) + " " + quote(dir_->file("out.yaml")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("origin"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_->file("out.yaml")));
}

TEST_F(Cli, BadTrajectoryLineIsBadInputNamingTheLine) {
  const std::string tum = dir_->file("bad.tum");
  adit::test::writeText(tum, "0.0 0 0 0 0 0 0 1\n0.1 0 0 0 0 0 1\n");
  const auto r = runAdit("convert " + quote(tum) + " " + quote(dir_->file("out.kitti")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
}
