#include "engine/io/ply_write.hpp"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>

namespace adit::io {
namespace {

void appendLittleEndian(std::string& buf, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 4; ++i) buf.push_back(static_cast<char>((bits >> (8 * i)) & 0xffu));
}

void appendText(std::string& buf, float v) {
  char tmp[32];
  const auto [end, ec] = std::to_chars(tmp, tmp + sizeof tmp, v);
  (void)ec;  // 32 characters always suffice for a float
  buf.append(tmp, end);
}

}  // namespace

void writePly(std::ostream& out, const core::PointCloud& cloud, bool binary) {
  const bool withI = cloud.hasIntensity();
  std::string buf = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                    " 1.0\ncomment written by Adit\nelement vertex " + std::to_string(cloud.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n" +
                    (withI ? "property float intensity\n" : "") + "end_header\n";
  constexpr std::size_t kChunk = 1 << 20;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float v[4] = {cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z(), withI ? cloud.intensity[i] : 0};
    for (int k = 0; k < (withI ? 4 : 3); ++k) {
      if (binary) {
        appendLittleEndian(buf, v[k]);
      } else {
        if (k) buf.push_back(' ');
        appendText(buf, v[k]);
      }
    }
    if (!binary) buf.push_back('\n');
    if (buf.size() > kChunk) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

}  // namespace adit::io
