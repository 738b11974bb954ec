#include "engine/io/pgm.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <ostream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::io {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Reads the netpbm header and pixel tokens of one file, with errors naming the file.
class Parser {
 public:
  Parser(const std::string& path, const std::string& bytes) : path_(path), s_(bytes) {}

  // Skips whitespace and '#' comments (to the end of the line).
  void skipSpace() {
    while (pos_ < s_.size()) {
      if (isSpace(s_[pos_])) {
        ++pos_;
      } else if (s_[pos_] == '#') {
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  // An unsigned decimal (clamped to INT_MAX); false if there is none at pos_.
  bool number(long long& out) {
    skipSpace();
    if (pos_ >= s_.size() || !isDigit(s_[pos_])) return false;
    out = 0;
    while (pos_ < s_.size() && isDigit(s_[pos_])) {
      out = out * 10 + (s_[pos_++] - '0');
      if (out > std::numeric_limits<int>::max()) out = std::numeric_limits<int>::max();
    }
    return true;
  }

  int headerNumber(const char* what) {
    long long v = 0;
    if (!number(v)) {
      const std::string found = pos_ < s_.size() ? "'" + std::string(1, s_[pos_]) + "'" : "the end of the file";
      throw core::Error(path_, "header", std::string("expected the ") + what + ", found " + found);
    }
    if (pos_ < s_.size() && !isSpace(s_[pos_]) && s_[pos_] != '#')
      throw core::Error(path_, "header", std::string("the ") + what + " is not a whole number");
    return static_cast<int>(v);
  }

  std::string token() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !isSpace(s_[pos_])) ++pos_;
    return s_.substr(start, pos_ - start);
  }

  std::size_t pos_ = 0;

 private:
  const std::string& path_;
  const std::string& s_;
};

std::string printableMagic(const std::string& bytes) {
  std::string m;
  for (std::size_t i = 0; i < 2 && i < bytes.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (std::isprint(c)) {
      m += static_cast<char>(c);
    } else {
      m += fmt::format("\\x{:02x}", c);
    }
  }
  return m;
}

}  // namespace

GrayImage readPgm(const std::string& path) {
  const std::string bytes = core::readFile(path);
  const bool p5 = bytes.rfind("P5", 0) == 0, p2 = bytes.rfind("P2", 0) == 0;
  if ((!p5 && !p2) || (bytes.size() > 2 && !isSpace(bytes[2]) && bytes[2] != '#'))
    throw core::Error(path, "", "not a PGM file: magic '" + printableMagic(bytes) + "' (expected P5 or P2)");

  Parser in(path, bytes);
  in.pos_ = 2;
  GrayImage img;
  img.width = in.headerNumber("width");
  img.height = in.headerNumber("height");
  img.maxval = in.headerNumber("maxval");
  if (img.maxval == 0) throw core::Error(path, "header", "maxval 0 is not allowed (must be 1..255)");
  if (img.maxval > 255)
    throw core::Error(path, "header",
                      "maxval " + std::to_string(img.maxval) + " is not supported (only 8-bit PGM, maxval <= 255)");
  const std::size_t count = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);

  if (p5) {
    if (in.pos_ >= bytes.size())
      throw core::Error(path, "pixel data", "expected " + std::to_string(count) + " bytes of pixels, found 0");
    const std::size_t start = in.pos_ + 1;  // exactly one whitespace byte after maxval
    const std::size_t available = bytes.size() - start;
    if (available < count)
      throw core::Error(path, "pixel data",
                        "expected " + std::to_string(count) + " bytes of pixels, found " + std::to_string(available));
    img.pixels.assign(bytes.begin() + static_cast<std::ptrdiff_t>(start),
                      bytes.begin() + static_cast<std::ptrdiff_t>(start + count));
  } else {
    img.pixels.reserve(std::min(count, bytes.size() / 2 + 1));
    for (std::size_t i = 0; i < count; ++i) {
      long long v = 0;
      if (!in.number(v)) {
        const std::string t = in.token();
        if (t.empty())
          throw core::Error(path, "pixel data",
                            "expected " + std::to_string(count) + " pixel values, found " + std::to_string(i));
        throw core::Error(path, "pixel " + std::to_string(i), "'" + t + "' is not a pixel value");
      }
      if (v > img.maxval)
        throw core::Error(path, "pixel " + std::to_string(i),
                          "value " + std::to_string(v) + " exceeds maxval " + std::to_string(img.maxval));
      img.pixels.push_back(static_cast<std::uint8_t>(v));
    }
  }
  if (img.maxval < 255) {
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      if (img.pixels[i] > img.maxval)
        throw core::Error(path, "pixel " + std::to_string(i),
                          "value " + std::to_string(img.pixels[i]) + " exceeds maxval " + std::to_string(img.maxval));
  }
  return img;
}

void writePgm(const std::string& path, const GrayImage& img) {
  if (img.width < 0 || img.height < 0 ||
      img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height))
    throw core::Error(path, "",
                      "image of " + std::to_string(img.width) + " x " + std::to_string(img.height) + " pixels has " +
                          std::to_string(img.pixels.size()) + " pixel values");
  if (img.maxval < 1 || img.maxval > 255)
    throw core::Error(path, "", "maxval " + std::to_string(img.maxval) + " is outside 1..255");
  for (std::uint8_t p : img.pixels)
    if (p > img.maxval)
      throw core::Error(path, "", "pixel value " + std::to_string(p) + " exceeds maxval " + std::to_string(img.maxval));
  core::writeFileAtomic(path, [&](std::ostream& out) {
    out << "P5\n" + std::to_string(img.width) + ' ' + std::to_string(img.height) + '\n' + std::to_string(img.maxval) +
               '\n';
    out.write(reinterpret_cast<const char*>(img.pixels.data()), static_cast<std::streamsize>(img.pixels.size()));
  });
}

}  // namespace adit::io
