// Sizes at the edge of what a log holds: a bag of a million tiny messages is indexed and
// streamed whole, and a LaserScan of a million beams decodes whole (both end; ctest's timeout
// would catch a hang). How long they take belongs in a benchmark, not here.
#include <gtest/gtest.h>

#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

TEST(BagLimits, AMillionTinyMessagesAreIndexedAndStreamedWhole) {
  test::TempDir dir;
  constexpr std::size_t kMessages = 1000000;
  {
    io::LogWriter w(dir.file("tiny.bag"), io::BagCompression::None);
    for (std::size_t i = 0; i < kMessages; ++i) {
      const core::Stamp t = core::Stamp::fromSeconds(1.0 + 1e-3 * static_cast<double>(i));
      w.write("/mode", t, core::ModeSample{t, "A"});
    }
    w.close();
  }
  io::LogReader r(dir.file("tiny.bag"));
  EXPECT_EQ(r.messageCount(), kMessages);
  ASSERT_NE(r.topic("/mode"), nullptr);
  EXPECT_EQ(r.topic("/mode")->count, kMessages);
  EXPECT_NEAR(r.topic("/mode")->rate_hz, 1000.0, 0.01);
  io::LogStream s = r.stream({"/mode"});
  std::size_t n = 0;
  while (const auto rec = s.next()) ++n;
  EXPECT_EQ(n, kMessages);
}

TEST(BagLimits, ALaserScanOfAMillionBeamsDecodesWhole) {
  test::TempDir dir;
  core::LaserScan2D scan;
  scan.stamp = core::Stamp::fromSeconds(5);
  scan.frame_id = "laser";
  scan.ranges.assign(1000000, 4.0f);
  scan.angle_min = -3.14159f, scan.angle_increment = 6.28318f / 1000000.0f;
  scan.angle_max = scan.angle_min + scan.angle_increment * 999999.0f;
  scan.range_min = 0.1f, scan.range_max = 30.0f;
  {
    io::LogWriter w(dir.file("wide.bag"));
    w.write("/scan", scan.stamp, scan);
    w.close();
  }
  io::LogReader r(dir.file("wide.bag"));
  io::LogStream s = r.stream({"/scan"});
  const auto rec = s.next();
  ASSERT_TRUE(rec.has_value());
  const auto* got = std::get_if<core::LaserScan2D>(&rec->message);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->ranges.size(), 1000000u);
  EXPECT_FLOAT_EQ(got->ranges[999999], 4.0f);
  EXPECT_FALSE(s.next().has_value());
}
