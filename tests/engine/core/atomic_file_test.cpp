#include "engine/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit::core;
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReplacesWholeFile) {
  adit::test::TempDir dir;
  const std::string path = dir.file("a.txt");
  writeFileAtomic(path, "first");
  writeFileAtomic(path, "second version");
  EXPECT_EQ(readFile(path), "second version");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, FailedWriteLeavesOldContentAndNoTempFile) {
  adit::test::TempDir dir;
  const std::string path = dir.file("a.txt");
  writeFileAtomic(path, "keep me");
  EXPECT_THROW(writeFileAtomic(path,
                               [](std::ostream& out) {
                                 out << "partial";
                                 throw Error("", "", "writer failed");
                               }),
               Error);
  EXPECT_EQ(readFile(path), "keep me");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicFile, MissingFolderAndMissingFileAreNamed) {
  try {
    writeFileAtomic("/nonexistent-adit-dir/x.txt", "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent-adit-dir/x.txt");
    EXPECT_EQ(e.reason(), "the folder does not exist");
  }
  try {
    readFile("/nonexistent-adit-file");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "no such file");
  }
}

TEST(AtomicFile, TempPathKeepsTheExtension) {
  adit::test::TempDir dir;
  std::string seen;
  writeViaTempPath(dir.file("cloud.pcd"), [&](const std::string& tmp) {
    seen = tmp;
    writeFileAtomic(tmp, "x");
  });
  EXPECT_EQ(fs::path(seen).extension(), ".pcd");
  EXPECT_TRUE(fs::exists(dir.file("cloud.pcd")));
}
