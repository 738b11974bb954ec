// A full disk (a write past the file-size limit fails as on a full disk) gives a clear message
// naming the file, keeps the previous file as it was and leaves no temporary file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/core/atomic_file.hpp"
#include "tests/support/fault_injection.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
namespace fs = std::filesystem;

TEST(DiskFull, AnAtomicWriteThatDoesNotFitKeepsThePreviousFileAndSaysSo) {
  test::TempDir dir;
  const std::string file = dir.file("map.yaml");
  core::writeFileAtomic(file, std::string("the version before\n"));
  const test::ChildOutcome o =
      test::withFileSizeLimit(64 * 1024, [&] { core::writeFileAtomic(file, std::string(1 << 20, 'x')); });
  ASSERT_TRUE(o.threw_error) << o.message;
  EXPECT_EQ(o.message.rfind(file + ": write failed: File too large (is the disk full?)", 0), 0u) << o.message;
  EXPECT_NE(o.message.find("the previous file is kept"), std::string::npos) << o.message;
  EXPECT_EQ(core::readFile(file), "the version before\n");
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "map.yaml") << e.path();
}

TEST(DiskFull, AWriteThatFitsUnderTheLimitStillSucceeds) {
  test::TempDir dir;
  const std::string file = dir.file("small.txt");
  const test::ChildOutcome o =
      test::withFileSizeLimit(64 * 1024, [&] { core::writeFileAtomic(file, std::string(1000, 'y')); });
  EXPECT_FALSE(o.threw_error) << o.message;
  EXPECT_EQ(o.message, "no error");
  EXPECT_EQ(core::readFile(file), std::string(1000, 'y'));
}
