// The layout check of bag files (engine/io/bag_format.cpp) before rosbag reads them; the
// inputs are what the fuzz target adit_fuzz_bag found (tests/fuzz).
#include <gtest/gtest.h>

#include "engine/io/bag_reader.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

TEST(BagFormat, AVersion12BagWhoseFirstHeaderLengthExceedsTheFileIsRefusedNamingTheFile) {
  // The 1.2 magic line followed by the 2.0 one: rosbag read "#ROS" as a header length and
  // asked for 1.4 GB before noticing the file is 40 bytes long.
  test::TempDir dir;
  const std::string path = dir.file("old.bag");
  test::writeText(path, std::string("#ROSBAG V1.2\n#ROSBAG V2.0\nE\0\0\0\x10\0\0\0chunk", 40));
  EXPECT_EQ(test::errorOf([&] { io::LogReader log(path); }),
            path + ": truncated or corrupt bag (the file header has an implausible header length 1397707299)");
}

TEST(BagFormat, AVersion12BagCutInsideARecordIsRefusedNamingTheRecord) {
  test::TempDir dir;
  const std::string path = dir.file("cut.bag");
  // A file header record (op=3, no data) and a second record whose header says 64 bytes.
  std::string bytes = "#ROSBAG V1.2\n";
  bytes += std::string("\x08\0\0\0\x04\0\0\0op=\x03\0\0\0\0", 16);
  bytes += std::string("\x40\0\0\0", 4) + "op=";
  test::writeText(path, bytes);
  EXPECT_EQ(test::errorOf([&] { io::LogReader log(path); }),
            path + ": truncated or corrupt bag (the file ends inside record 1 (byte 29) at byte 33 of 36)");
}
