// The layout check of bag files (engine/io/bag_format.cpp) before rosbag reads them; the
// inputs are what the fuzz target adit_fuzz_bag found (tests/fuzz).
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

// A bag of `n` joint states, one chunk in `compression`.
void writeJointBag(const std::string& path, io::BagCompression compression, int n = 3) {
  io::LogWriter w(path, compression);
  for (int i = 0; i < n; ++i) {
    core::JointStateSample j;
    j.names = {"articulation"};
    j.positions = {0.1 * i};
    w.write("/joint_states", core::Stamp::fromSeconds(100 + i), j);
  }
  w.close();
}

// Moves the first message offset of the first index data record (stored uncompressed, after
// its chunk) `by` bytes into the chunk, keeping the file's size.
void moveFirstIndexOffset(const std::string& path, std::uint32_t by) {
  std::string bytes = core::readFile(path);
  const std::string ver("ver=\x01\0\0\0", 8);  // the last field of the index data record's header
  const auto at = bytes.find(ver);
  ASSERT_NE(at, std::string::npos);
  const std::size_t entry = at + ver.size() + 4;  // after the data length: time (8), offset (4)
  std::uint32_t offset = 0;
  std::memcpy(&offset, bytes.data() + entry + 8, 4);
  offset += by;
  std::memcpy(bytes.data() + entry + 8, &offset, 4);
  test::writeText(path, bytes);
}

}  // namespace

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

TEST(BagFormat, AConnectionHeaderWhoseFieldRunsPastItsRecordIsRefused) {
  // What adit_fuzz_bag found: a field length inside a connection record's data (its connection
  // header) beyond the record made rosbag's header parser read past its buffer.
  test::TempDir dir;
  const std::string path = dir.file("conn.bag");
  {
    io::LogWriter w(path, io::BagCompression::None);
    core::JointStateSample j;
    j.names = {"articulation"};
    j.positions = {0.1};
    w.write("/joint_states", core::Stamp::fromSeconds(100), j);
    w.close();
  }
  std::string bytes = core::readFile(path);
  const auto at = bytes.rfind("type=sensor_msgs/JointState");  // in the index connection record's data
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t len = 4095;
  std::memcpy(bytes.data() + at - 4, &len, 4);
  test::writeText(path, bytes);
  EXPECT_EQ(
      test::errorOf([&] { io::LogReader log(path); }),
      path + ": truncated or corrupt bag (malformed header field in the connection header of a connection record)");
}

TEST(BagFormat, EveryCompressionOfAValidBagPassesTheCheck) {
  test::TempDir dir;
  for (const auto c : {io::BagCompression::None, io::BagCompression::LZ4, io::BagCompression::BZ2}) {
    const std::string path = dir.file(std::string(io::toString(c)) + ".bag");
    {
      io::LogWriter w(path, c);
      for (int i = 0; i < 50; ++i) {
        core::JointStateSample j;
        j.names = {"articulation"};
        j.positions = {0.01 * i};
        w.write("/joint_states", core::Stamp::fromSeconds(100 + 0.1 * i), j);
        w.write("/vehicle_mode", core::Stamp::fromSeconds(100 + 0.1 * i), core::ModeSample{{}, "loading"});
      }
      w.close();
    }
    EXPECT_EQ(test::errorOf([&] {
                const io::LogReader log(path);
                io::LogStream s = log.stream({"/joint_states", "/vehicle_mode"});
                while (s.next()) {
                }
              }),
              "no error")
        << path;
  }
}

TEST(BagFormat, AnIndexEntryPointingInsideARecordOfAnLz4ChunkIsRefused) {
  // What adit_fuzz_bag found in a 240 s run: an index offset (stored uncompressed, after the
  // chunk) moved into the middle of a record of an LZ4 chunk; rosbag parsed a header from there
  // and read past its chunk buffer.
  test::TempDir dir;
  const std::string path = dir.file("lz4.bag");
  writeJointBag(path, io::BagCompression::LZ4);
  moveFirstIndexOffset(path, 3);
  const std::string e = test::errorOf([&] { io::LogReader log(path); });
  EXPECT_NE(e.find(path + ": truncated or corrupt bag (the index data record at byte "), std::string::npos) << e;
  EXPECT_NE(e.find("where no message record starts)"), std::string::npos) << e;
}

// The same damage in a BZ2 chunk: the layout check decompresses BZ2 chunks too (docs/fuzzing.md's
// former known gap).
TEST(BagFormat, AnIndexEntryPointingInsideARecordOfABz2ChunkIsRefused) {
  test::TempDir dir;
  const std::string path = dir.file("bz2.bag");
  writeJointBag(path, io::BagCompression::BZ2);
  moveFirstIndexOffset(path, 3);
  const std::string e = test::errorOf([&] { io::LogReader log(path); });
  EXPECT_NE(e.find(path + ": truncated or corrupt bag (the index data record at byte "), std::string::npos) << e;
  EXPECT_NE(e.find("where no message record starts)"), std::string::npos) << e;
}

TEST(BagFormat, ABz2ChunkClaimingMoreThanAGibibyteIsRefusedBeforeItIsAllocated) {
  test::TempDir dir;
  const std::string path = dir.file("bz2.bag");
  writeJointBag(path, io::BagCompression::BZ2, 1);
  std::string bytes = core::readFile(path);
  // The chunk header's "size" field: name "size=" then 4 bytes, after "compression=bz2".
  const std::string compression("compression=bz2", 15);
  const auto c = bytes.find(compression);
  ASSERT_NE(c, std::string::npos);
  const auto sizeField = bytes.find("size=", c);
  ASSERT_NE(sizeField, std::string::npos);
  const std::uint32_t huge = 0xF0000000u;
  std::memcpy(bytes.data() + sizeField + 5, &huge, 4);
  test::writeText(path, bytes);
  const std::string e = test::errorOf([&] { io::LogReader log(path); });
  EXPECT_NE(e.find(path + ": truncated or corrupt bag (the BZ2 chunk at byte "), std::string::npos) << e;
  EXPECT_NE(e.find("claims 4026531840 bytes uncompressed, more than the 1073741824 a chunk may hold"),
            std::string::npos)
      << e;
}

// A reader checks the layout once; a stream of the same, unchanged file does not check it
// again (the check costs about a read of the bag), but a file replaced since is checked anew.
TEST(BagFormat, ABagReplacedByADamagedOneAfterItWasOpenedIsCheckedAgainWhenStreamed) {
  test::TempDir dir;
  const std::string path = dir.file("lz4.bag");
  writeJointBag(path, io::BagCompression::LZ4);
  const io::LogReader log(path);
  std::size_t n = 0;
  for (io::LogStream s = log.stream({"/joint_states"}); s.next();) ++n;
  EXPECT_EQ(n, 3u);
  moveFirstIndexOffset(path, 3);  // the same size
  std::filesystem::last_write_time(path, std::filesystem::last_write_time(path) + std::chrono::seconds(1));
  const std::string e = test::errorOf([&] { log.stream({"/joint_states"}); });
  EXPECT_NE(e.find(path + ": truncated or corrupt bag (the index data record at byte "), std::string::npos) << e;
}
