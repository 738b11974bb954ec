#pragma once
// PGM (portable graymap) images, the pixel files of ROS map_server maps. Reads binary P5
// (maxval <= 255, one byte per pixel) and plain-text P2; writes P5 atomically. Errors name
// the file and what is wrong: wrong magic, bad header, maxval over 255, short pixel data,
// pixels above maxval.

#include <cstdint>
#include <string>
#include <vector>

namespace adit::io {

struct GrayImage {
  int width = 0, height = 0;
  int maxval = 255;                  ///< white; pixels are 0..maxval
  std::vector<std::uint8_t> pixels;  ///< row-major, row 0 = top; width * height
};

GrayImage readPgm(const std::string& path);
/// P5; throws core::Error if the image is inconsistent (size, maxval 1..255, pixel > maxval).
void writePgm(const std::string& path, const GrayImage& img);

}  // namespace adit::io
