#include "engine/io/trajectory_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using adit::test::errorOf;
using adit::test::TempDir;
using adit::test::writeText;

namespace {

double poseDiff(const core::Pose3& a, const core::Pose3& b) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff(); }

// Stamps that a double cannot hold to the nanosecond (19 significant digits).
core::Trajectory sampleTrajectory() {
  std::vector<core::StampedPose> poses;
  for (int i = 0; i < 20; ++i) {
    const core::Stamp s = core::Stamp::fromNanoseconds(1700000000123456789LL + i * 100000001LL + (i % 3));
    const core::Pose3 T =
        core::makePose3(1000.0 + 0.123456789 * i, -2.5e-7 * i, 1.0 / 3.0 * i, 0.1 * i, -0.05 * i, 2.9 - 0.3 * i);
    poses.push_back({s, T});
  }
  return core::Trajectory(std::move(poses));
}

void expectSame(const core::Trajectory& a, const core::Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].stamp.ns, b[i].stamp.ns) << "pose " << i;
    EXPECT_LT(poseDiff(a[i].pose, b[i].pose), 1e-9) << "pose " << i;
  }
}

}  // namespace

TEST(TumFile, RoundTripKeepsStampsToTheNanosecondAndPosesTo1e9) {
  TempDir dir;
  const core::Trajectory t = sampleTrajectory();
  io::writeTum(dir.file("t.tum"), t);
  expectSame(io::readTum(dir.file("t.tum")), t);
}

TEST(TumFile, SkipsCommentsAndBlankLinesAndNormalisesANearlyUnitQuaternion) {
  TempDir dir;
  writeText(dir.file("t.txt"),
            "# timestamp tx ty tz qx qy qz qw\n\n"
            "1.5 1 2 3 0 0 0 1.0005\r\n"
            "  # indented comment\n"
            "2.000000001\t4 5 6 0 0 0.7071067811865476 0.7071067811865476\n");
  const core::Trajectory t = io::readTum(dir.file("t.txt"));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].stamp.ns, 1500000000);
  EXPECT_EQ(t[1].stamp.ns, 2000000001);
  EXPECT_LT((t[0].pose.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(core::yawOf(t[1].pose), M_PI / 2, 1e-12);
  EXPECT_EQ(t[1].pose.translation(), Eigen::Vector3d(4, 5, 6));
}

TEST(TumFile, RejectsBadLinesNamingTheLine) {
  TempDir dir;
  const std::string p = dir.file("bad.tum");
  const auto read = [&](const std::string& text) {
    writeText(p, "# header\n1 0 0 0 0 0 0 1\n" + text);
    return errorOf([&] { io::readTum(p); });
  };
  EXPECT_EQ(read("2 0 0 0 0 0 1\n"), p + ": line 3: expected 8 columns (timestamp tx ty tz qx qy qz qw), found 7");
  EXPECT_EQ(read("2 0 north 0 0 0 0 1\n"), p + ": line 3: ty: 'north' is not a number");
  EXPECT_EQ(read("two 0 0 0 0 0 0 1\n"), p + ": line 3: timestamp: 'two' is not a number");
  EXPECT_EQ(read("2 0 0 nan 0 0 0 1\n"), p + ": line 3: tz: non-finite value 'nan'");
  EXPECT_EQ(read("inf 0 0 0 0 0 0 1\n"), p + ": line 3: timestamp: non-finite value 'inf'");
  EXPECT_EQ(read("2 0 0 0 0 0 0 2\n"), p + ": line 3: quaternion (qx qy qz qw) has norm 2, not 1 (tolerance 1e-3)");
  EXPECT_EQ(read("2 0 0 0 0 0 0 1.002\n"),
            p + ": line 3: quaternion (qx qy qz qw) has norm 1.002, not 1 (tolerance 1e-3)");
  EXPECT_EQ(read("0.5 0 0 0 0 0 0 1\n"),
            p + ": line 3: timestamp 0.500000000 is not after the previous one (1.000000000); stamps must be "
                "strictly increasing");
  EXPECT_EQ(read("1.0 0 0 0 0 0 0 1\n"),
            p + ": line 3: timestamp 1.000000000 is not after the previous one (1.000000000); stamps must be "
                "strictly increasing");
}

TEST(TumFile, MissingFileIsNamed) {
  EXPECT_EQ(errorOf([] { io::readTum("/nonexistent/t.tum"); }), "/nonexistent/t.tum: no such file");
}

TEST(KittiFile, RoundTripWithTimesFileKeepsStampsAndPoses) {
  TempDir dir;
  const core::Trajectory t = sampleTrajectory();
  io::writeKitti(dir.file("poses.txt"), t, dir.file("times.txt"));
  expectSame(io::readKitti(dir.file("poses.txt"), dir.file("times.txt")), t);
}

TEST(KittiFile, WithoutTimesFileStampsArePeriodMultiples) {
  TempDir dir;
  const core::Trajectory t = sampleTrajectory();
  io::writeKitti(dir.file("poses.kitti"), t);
  const core::Trajectory back = io::readKitti(dir.file("poses.kitti"));
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back[i].stamp.ns, static_cast<std::int64_t>(i) * 100000000LL);
    EXPECT_LT(poseDiff(back[i].pose, t[i].pose), 1e-9);
  }
  EXPECT_EQ(io::readKitti(dir.file("poses.kitti"), "", 0.05)[3].stamp.ns, 150000000);
  EXPECT_EQ(errorOf([&] { io::readKitti(dir.file("poses.kitti"), "", 0.0); }),
            dir.file("poses.kitti") + ": the KITTI period must be a positive number of seconds, got 0");
}

TEST(KittiFile, ReadsKittiStyleTimesInExponentForm) {
  TempDir dir;
  writeText(dir.file("p.txt"), "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n");
  writeText(dir.file("times.txt"), "0.000000e+00\n1.036190e-01\n");
  const core::Trajectory t = io::readKitti(dir.file("p.txt"), dir.file("times.txt"));
  EXPECT_EQ(t[1].stamp.ns, 103619000);
  EXPECT_EQ(t[1].pose.translation(), Eigen::Vector3d(1, 0, 0));
}

TEST(KittiFile, RejectsBadRowsAndMismatchedTimes) {
  TempDir dir;
  const std::string p = dir.file("p.txt"), times = dir.file("times.txt");
  writeText(p, "1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p); }), p + ": line 1: expected 12 numbers (row-major 3x4 [R|t]), found 11");
  writeText(p, "1 0 0 0 0 1 0 0 0 0 1 zero\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p); }), p + ": line 1: column 12: 'zero' is not a number");
  writeText(p, "1 0 0 0 0 1 0 0 0.01 0 1 0\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p); }),
            p + ": line 1: rotation is not orthonormal (|R^T R - I| = 0.01, tolerance 1e-3)");
  writeText(p, "1 0 0 0 0 1 0 0 0 0 -1 0\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p); }), p + ": line 1: rotation is a reflection (determinant < 0)");

  writeText(p, "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n");
  writeText(times, "0.0\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p, times); }), times + ": has 1 times but " + p + " has 2 poses");
  writeText(times, "0.0\n0.1\n0.2\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p, times); }),
            times + ": line 3: more times than poses (" + p + " has 2 poses)");
  writeText(times, "0.1\n0.1\n");
  EXPECT_EQ(errorOf([&] { io::readKitti(p, times); }),
            times +
                ": line 2: timestamp 0.100000000 is not after the previous one (0.100000000); stamps must be "
                "strictly increasing");
}

TEST(TrajectoryFormat, ComesFromTheExtensionOrTheFirstDataLine) {
  TempDir dir;
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("a.tum")), io::TrajectoryFormat::Tum);
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("a.TUM")), io::TrajectoryFormat::Tum);
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("a.kitti")), io::TrajectoryFormat::Kitti);
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("new.txt")), io::TrajectoryFormat::Tum);  // not there yet
  writeText(dir.file("00.txt"), "1 0 0 0 0 1 0 0 0 0 1 0\n");                         // KITTI's own naming
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("00.txt")), io::TrajectoryFormat::Kitti);
  writeText(dir.file("a.log"), "# comment\n\n1 0 0 0 0 0 0 1\n");
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("a.log")), io::TrajectoryFormat::Tum);
  writeText(dir.file("b.log"), "1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_EQ(io::trajectoryFormatOf(dir.file("b.log")), io::TrajectoryFormat::Kitti);
  writeText(dir.file("c.log"), "1 2 3\n");
  EXPECT_EQ(errorOf([&] { io::trajectoryFormatOf(dir.file("c.log")); }),
            dir.file("c.log") +
                ": cannot tell the trajectory format: the first data line has 3 columns (TUM has 8, "
                "KITTI 12)");
  EXPECT_EQ(errorOf([&] { io::trajectoryFormatOf(dir.file("d.csv")); }),
            dir.file("d.csv") +
                ": cannot tell the trajectory format: extension '.csv' is neither .tum, .txt nor .kitti and there is "
                "no file to look into");
}

TEST(TrajectoryFile, ReadAndWriteDispatchByFormat) {
  TempDir dir;
  const core::Trajectory t = sampleTrajectory();
  io::writeTrajectory(dir.file("a.tum"), t, io::TrajectoryFormat::Tum);
  expectSame(io::readTrajectory(dir.file("a.tum")), t);
  io::writeTrajectory(dir.file("b.txt"), t, io::TrajectoryFormat::Kitti);
  const core::Trajectory k = io::readTrajectory(dir.file("b.txt"));  // sniffed as KITTI
  ASSERT_EQ(k.size(), t.size());
  EXPECT_EQ(k[1].stamp.ns, 100000000);
}

TEST(TrajectoryFile, WriteIntoMissingFolderFailsNamingThePath) {
  TempDir dir;
  const std::string p = dir.file("no/such/folder/t.tum");
  EXPECT_EQ(errorOf([&] { io::writeTum(p, sampleTrajectory()); }), p + ": the folder does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir.file("no")));
}

TEST(TrajectoryFile, FailedKittiWriteLeavesTheExistingPosesFileAsItWas) {
  TempDir dir;
  writeText(dir.file("p.txt"), "previous content\n");
  const std::string times = dir.file("missing/times.txt");
  EXPECT_EQ(errorOf([&] { io::writeKitti(dir.file("p.txt"), sampleTrajectory(), times); }),
            times + ": the folder does not exist");
  EXPECT_EQ(core::readFile(dir.file("p.txt")), "previous content\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // no temp file left
}
