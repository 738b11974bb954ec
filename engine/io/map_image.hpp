#pragma once
// The pixel files of map_server maps, decoded to plain samples: PGM through our own parser
// (precise errors), PNG, BMP and anything else OpenCV's imread decodes. Also encodes the
// gray + alpha PNG that scale-mode maps are written as. Internal to engine/io; keeps
// OpenCV out of every other header.

#include <cstdint>
#include <string>
#include <vector>

namespace adit::io {

struct MapPixels {
  int width = 0, height = 0;
  int channels = 1;                    ///< 1 gray, 2 gray + alpha, 3 colour, 4 colour + alpha (alpha last)
  int maxval = 255;                    ///< white / opaque sample value (PGM maxval, 255 or 65535)
  std::vector<std::uint16_t> samples;  ///< row-major, row 0 = top, channels interleaved

  bool hasAlpha() const { return channels == 2 || channels == 4; }
  /// Mean of the colour channels of pixel (x, y), 0 = black .. 1 = white.
  double shade(int x, int y) const;
  /// Opacity of pixel (x, y), 0 = transparent .. 1 = opaque; 1 without an alpha channel.
  double alpha(int x, int y) const;
};

/// ".pgm" (any case) -> readPgm; otherwise OpenCV imread. core::Error naming `path` if the
/// file is missing or cannot be decoded.
MapPixels loadMapPixels(const std::string& path);

/// Writes an 8-bit PNG (atomically) whose colour is `gray` and whose alpha is `alpha`
/// (255 = opaque); both row-major, row 0 = top, width * height.
void writeGrayAlphaPng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& gray,
                       const std::vector<std::uint8_t>& alpha);

}  // namespace adit::io
