#include "engine/io/pgm.hpp"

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

TEST(Pgm, P5RoundTripKeepsSizeMaxvalAndPixels) {
  TempDir dir;
  io::GrayImage img{3, 2, 255, {0, 1, 127, 128, 254, 255}};
  io::writePgm(dir.file("a.pgm"), img);
  EXPECT_EQ(core::readFile(dir.file("a.pgm")), std::string("P5\n3 2\n255\n\x00\x01\x7f\x80\xfe\xff", 17));
  const io::GrayImage back = io::readPgm(dir.file("a.pgm"));
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.maxval, 255);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(Pgm, ReadsP2WithCommentsAndP5WithACommentAndSmallMaxval) {
  TempDir dir;
  writeText(dir.file("a.pgm"), "P2\n# made by hand\n3 # width\n2\n15\n0 1 2\n13 14   15\n");
  const io::GrayImage a = io::readPgm(dir.file("a.pgm"));
  EXPECT_EQ(a.width, 3);
  EXPECT_EQ(a.maxval, 15);
  EXPECT_EQ(a.pixels, (std::vector<std::uint8_t>{0, 1, 2, 13, 14, 15}));
  // A P5 pixel byte may look like whitespace or '#': only the single byte after maxval is skipped.
  writeText(dir.file("b.pgm"), std::string("P5 #c\n2 1 255\n\x0a\x23", 17));
  EXPECT_EQ(io::readPgm(dir.file("b.pgm")).pixels, (std::vector<std::uint8_t>{10, 35}));
}

TEST(Pgm, BadFilesAreRejectedWithWhatIsWrong) {
  TempDir dir;
  const std::string p = dir.file("x.pgm");
  const auto read = [&](const std::string& bytes) {
    writeText(p, bytes);
    return errorOf([&] { io::readPgm(p); });
  };
  EXPECT_EQ(read("P6\n1 1\n255\n\0\0\0"), p + ": not a PGM file: magic 'P6' (expected P5 or P2)");
  EXPECT_EQ(read("\x89PNG\r\n"), p + ": not a PGM file: magic '\\x89P' (expected P5 or P2)");
  EXPECT_EQ(read("P55\n"), p + ": not a PGM file: magic 'P5' (expected P5 or P2)");
  EXPECT_EQ(read(""), p + ": not a PGM file: magic '' (expected P5 or P2)");
  EXPECT_EQ(read("P5\n4 x\n255\n"), p + ": header: expected the height, found 'x'");
  EXPECT_EQ(read("P5\n4 3"), p + ": header: expected the maxval, found the end of the file");
  EXPECT_EQ(read("P5\n4.5 3\n255\n"), p + ": header: the width is not a whole number");
  EXPECT_EQ(read("P5\n4 3\n65535\n"), p + ": header: maxval 65535 is not supported (only 8-bit PGM, maxval <= 255)");
  EXPECT_EQ(read("P2\n4 3\n0\n"), p + ": header: maxval 0 is not allowed (must be 1..255)");
  EXPECT_EQ(read("P5\n400 300\n255\n" + std::string(1000, '\x01')),
            p + ": pixel data: expected 120000 bytes of pixels, found 1000");
  EXPECT_EQ(read("P5\n2 2\n255"), p + ": pixel data: expected 4 bytes of pixels, found 0");
  EXPECT_EQ(read("P5\n2 1\n100\n\x05\xc8"), p + ": pixel 1: value 200 exceeds maxval 100");
  EXPECT_EQ(read("P2\n6 4\n255\n" + std::string(20, '7').replace(1, 18, std::string(18, ' '))),
            p + ": pixel data: expected 24 pixel values, found 2");
  EXPECT_EQ(read("P2\n2 2\n255\n1 2 x 4\n"), p + ": pixel 2: 'x' is not a pixel value");
  EXPECT_EQ(read("P2\n2 1\n255\n1 256\n"), p + ": pixel 1: value 256 exceeds maxval 255");
  EXPECT_EQ(errorOf([&] { io::readPgm(dir.file("none.pgm")); }), dir.file("none.pgm") + ": no such file");
}

TEST(Pgm, InvalidOrFailedWritesLeaveTheExistingFileAsItWas) {
  TempDir dir;
  const std::string p = dir.file("a.pgm");
  io::writePgm(p, {1, 1, 255, {7}});
  EXPECT_EQ(errorOf([&] {
              io::writePgm(p, {2, 2, 255, {1, 2, 3}});
            }),
            p + ": image of 2 x 2 pixels has 3 pixel values");
  EXPECT_EQ(errorOf([&] { io::writePgm(p, {1, 1, 300, {1}}); }), p + ": maxval 300 is outside 1..255");
  EXPECT_EQ(errorOf([&] { io::writePgm(p, {1, 1, 10, {11}}); }), p + ": pixel value 11 exceeds maxval 10");
  EXPECT_EQ(io::readPgm(p).pixels, std::vector<std::uint8_t>{7});
  const std::string missing = dir.file("gone/a.pgm");
  EXPECT_EQ(errorOf([&] { io::writePgm(missing, {1, 1, 255, {7}}); }), missing + ": the folder does not exist");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}
