#include "engine/io/point_cloud_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using adit::test::errorOf;
using adit::test::TempDir;
using adit::test::writeText;

namespace {

// Values whose float digits need all 9 significant digits to come back exactly.
core::PointCloud sampleCloud(bool withIntensity) {
  core::PointCloud c;
  for (int i = 0; i < 257; ++i) {
    c.points.emplace_back(1234.5678f + 0.001f * i, -0.1f * i + 1e-7f, 3.3333333f * i);
    if (withIntensity) c.intensity.push_back(0.1f * static_cast<float>(i % 17));
  }
  return c;
}

struct Case {
  const char* name;
  const char* ext;
  io::CloudEncoding enc;
  bool intensity;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class CloudRoundTrip : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(CloudRoundTrip, PointsAndIntensityComeBackExactly) {
  const Case c = GetParam();
  TempDir dir;
  const std::string p = dir.file(std::string("cloud") + c.ext);
  const core::PointCloud cloud = sampleCloud(c.intensity);
  io::writePointCloud(p, cloud, c.enc);
  std::size_t dropped = 99;
  const core::PointCloud back = io::readPointCloud(p, &dropped);
  EXPECT_EQ(dropped, 0u);
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) ASSERT_EQ(back.points[i], cloud.points[i]) << "point " << i;
  EXPECT_EQ(back.intensity, cloud.intensity);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // no temp file left
}

INSTANTIATE_TEST_SUITE_P(
    Formats, CloudRoundTrip,
    ::testing::Values(Case{"PcdAscii", ".pcd", io::CloudEncoding::Ascii, false},
                      Case{"PcdAsciiIntensity", ".pcd", io::CloudEncoding::Ascii, true},
                      Case{"PcdBinary", ".pcd", io::CloudEncoding::Binary, false},
                      Case{"PcdBinaryIntensity", ".pcd", io::CloudEncoding::Binary, true},
                      Case{"PcdBinaryCompressed", ".pcd", io::CloudEncoding::BinaryCompressed, false},
                      Case{"PcdBinaryCompressedIntensity", ".PCD", io::CloudEncoding::BinaryCompressed, true},
                      Case{"PlyAscii", ".ply", io::CloudEncoding::Ascii, false},
                      Case{"PlyAsciiIntensity", ".ply", io::CloudEncoding::Ascii, true},
                      Case{"PlyBinary", ".ply", io::CloudEncoding::Binary, false},
                      Case{"PlyBinaryIntensity", ".Ply", io::CloudEncoding::Binary, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(PointCloudFile, HeadersSayTheEncoding) {
  TempDir dir;
  const core::PointCloud cloud = sampleCloud(true);
  io::writePointCloud(dir.file("a.ply"), cloud, io::CloudEncoding::Binary);
  EXPECT_NE(core::readFile(dir.file("a.ply")).find("format binary_little_endian 1.0"), std::string::npos);
  io::writePointCloud(dir.file("b.pcd"), cloud, io::CloudEncoding::BinaryCompressed);
  EXPECT_NE(core::readFile(dir.file("b.pcd")).find("DATA binary_compressed"), std::string::npos);
  EXPECT_NE(core::readFile(dir.file("b.pcd")).find("FIELDS x y z intensity"), std::string::npos);
}

TEST(PointCloudFile, ReadsPlyScalarIntensityAndDoubleCoordinates) {
  TempDir dir;
  writeText(dir.file("cc.ply"),
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
            "property float scalar_intensity\nend_header\n1.5 2.5 -3.25 7\n0.1 0.2 0.3 8.5\n");
  const core::PointCloud c = io::readPointCloud(dir.file("cc.ply"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1.5f, 2.5f, -3.25f));
  EXPECT_EQ(c.points[1], Eigen::Vector3f(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(c.intensity, (std::vector<float>{7.0f, 8.5f}));
}

TEST(PointCloudFile, NonFinitePointsAreDroppedAndCounted) {
  TempDir dir;
  writeText(dir.file("n.pcd"),
            "VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 4\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n1 2 3 4\nnan nan nan 0\n5 inf 6 1\n7 8 9 10\n");
  std::size_t dropped = 0;
  const core::PointCloud c = io::readPointCloud(dir.file("n.pcd"), &dropped);
  EXPECT_EQ(dropped, 2u);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(7, 8, 9));
  EXPECT_EQ(c.intensity, (std::vector<float>{4, 10}));
  EXPECT_EQ(io::readPointCloud(dir.file("n.pcd")).size(), 2u);  // the count is optional
}

TEST(PointCloudFile, BadInputIsRejectedNamingTheFile) {
  TempDir dir;
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("none.pcd")); }), dir.file("none.pcd") + ": no such file");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("cloud.xyz")); }),
            dir.file("cloud.xyz") + ": unknown point cloud extension '.xyz' (expected .pcd or .ply)");
  writeText(dir.file("garbage.pcd"), "this is not a point cloud\n\x01\x02\x03");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("garbage.pcd")); }),
            dir.file("garbage.pcd") + ": PCL cannot parse it as PCD (the header has no FIELDS)");
  writeText(dir.file("short.pcd"),
            "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA "
            "binary\nabcdefgh");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("short.pcd")); }),
            dir.file("short.pcd") +
                ": header: announces 3 points (36 bytes of binary data) but the file holds 8 bytes after its header "
                "(cut off?)");
  writeText(dir.file("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 2\nend_header\n1 2\n");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("garbage.ply")); }),
            dir.file("garbage.ply") + ": PCL cannot parse it as PLY (error -1)");
  writeText(dir.file("empty.pcd"), "");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("empty.pcd")); }), dir.file("empty.pcd") + ": the file is empty");
  writeText(dir.file("abc.pcd"),
            "VERSION .7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n"
            "1 2 3\n");
  EXPECT_EQ(errorOf([&] { io::readPointCloud(dir.file("abc.pcd")); }),
            dir.file("abc.pcd") + ": the cloud has no x / y / z fields");
}

// A header announcing more than the file or the machine can hold is refused, with the size,
// before anything is allocated.
TEST(PointCloudFile, AnnouncedSizesBeyondTheFileOrTheMemoryAreRefusedBeforeReading) {
  TempDir dir;
  const std::string head = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  writeText(dir.file("huge.pcd"),
            head + "WIDTH 2000000000\nHEIGHT 10\nPOINTS 20000000000\nDATA binary_compressed\nxxxx");
  const std::string e = errorOf([&] { io::readPointCloud(dir.file("huge.pcd")); });
  EXPECT_NE(e.find("huge.pcd: header: announces 20000000000 points (521.5 GiB to read)"), std::string::npos) << e;
  EXPECT_NE(e.find("GiB of memory"), std::string::npos) << e;
  writeText(dir.file("ascii.pcd"), head + "WIDTH 1000000\nHEIGHT 1\nPOINTS 1000000\nDATA ascii\n1 2 3\n");
  EXPECT_NE(errorOf([&] {
              io::readPointCloud(dir.file("ascii.pcd"));
            }).find("announces 1000000 points, more than an ASCII file of"),
            std::string::npos);
}

TEST(PointCloudFile, FailedWritesLeaveTheExistingFileAsItWas) {
  TempDir dir;
  const std::string p = dir.file("a.ply");
  io::writePointCloud(p, sampleCloud(false));
  const std::string before = core::readFile(p);
  EXPECT_EQ(errorOf([&] { io::writePointCloud(p, sampleCloud(true), io::CloudEncoding::BinaryCompressed); }),
            p + ": PLY has no binary_compressed encoding (use Binary or Ascii)");
  core::PointCloud bad = sampleCloud(true);
  bad.intensity.pop_back();
  EXPECT_EQ(errorOf([&] { io::writePointCloud(p, bad); }), p + ": the cloud has 257 points but 256 intensities");
  EXPECT_EQ(core::readFile(p), before);
  EXPECT_EQ(errorOf([&] { io::writePointCloud(dir.file("a.las"), bad); }),
            dir.file("a.las") + ": unknown point cloud extension '.las' (expected .pcd or .ply)");
  const std::string missing = dir.file("gone/a.pcd");
  EXPECT_EQ(errorOf([&] { io::writePointCloud(missing, sampleCloud(false)); }),
            missing + ": the folder does not exist");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(PointCloudFile, EmptyCloudRoundTripsInEveryEncoding) {
  TempDir dir;
  for (const auto& [ext, enc] :
       {std::pair{".pcd", io::CloudEncoding::Ascii}, std::pair{".pcd", io::CloudEncoding::Binary},
        std::pair{".pcd", io::CloudEncoding::BinaryCompressed}, std::pair{".ply", io::CloudEncoding::Ascii},
        std::pair{".ply", io::CloudEncoding::Binary}}) {
    const std::string p = dir.file(std::string("empty") + ext);
    EXPECT_EQ(errorOf([&] { io::writePointCloud(p, core::PointCloud{}, enc); }), "no error") << ext;
    EXPECT_EQ(errorOf([&] { EXPECT_TRUE(io::readPointCloud(p).empty()); }), "no error") << ext;
  }
}
