#include "engine/io/map_image.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/pgm.hpp"

namespace adit::io {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

template <class T>
void copySamples(const cv::Mat& m, MapPixels& out) {
  out.samples.reserve(static_cast<std::size_t>(m.total()) * static_cast<std::size_t>(m.channels()));
  for (int r = 0; r < m.rows; ++r) {
    const T* row = m.ptr<T>(r);
    for (int i = 0; i < m.cols * m.channels(); ++i) out.samples.push_back(static_cast<std::uint16_t>(row[i]));
  }
}

MapPixels decodeWithOpenCv(const std::string& path) {
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw core::Error(path, "", std::string("cannot be decoded as an image: ") + e.what());
  }
  if (m.empty()) throw core::Error(path, "", "cannot be decoded as an image (not a PGM, PNG, BMP, ... file)");
  MapPixels px;
  px.width = m.cols;
  px.height = m.rows;
  px.channels = m.channels();
  if (px.channels < 1 || px.channels > 4)
    throw core::Error(path, "", "has " + std::to_string(px.channels) + " channels (expected 1 to 4)");
  if (m.depth() == CV_8U) {
    px.maxval = 255;
    copySamples<std::uint8_t>(m, px);
  } else if (m.depth() == CV_16U) {
    px.maxval = 65535;
    copySamples<std::uint16_t>(m, px);
  } else {
    throw core::Error(path, "", "has a sample type other than 8 or 16 bit unsigned");
  }
  return px;
}

}  // namespace

double MapPixels::shade(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels;
  const int colours = channels >= 3 ? 3 : 1;
  double sum = 0;
  for (int c = 0; c < colours; ++c) sum += samples[i + c];
  return sum / colours / maxval;
}

double MapPixels::alpha(int x, int y) const {
  if (!hasAlpha()) return 1.0;
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels;
  return static_cast<double>(samples[i + channels - 1]) / maxval;
}

MapPixels loadMapPixels(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::Error(path, "", "no such image file");
  if (lowerExtension(path) != ".pgm") return decodeWithOpenCv(path);
  GrayImage img = readPgm(path);
  MapPixels px;
  px.width = img.width;
  px.height = img.height;
  px.channels = 1;
  px.maxval = img.maxval;
  px.samples.assign(img.pixels.begin(), img.pixels.end());
  return px;
}

void writeGrayAlphaPng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& gray,
                       const std::vector<std::uint8_t>& alpha) {
  cv::Mat bgra(height, width, CV_8UC4);
  for (int r = 0; r < height; ++r) {
    auto* row = bgra.ptr<cv::Vec4b>(r);
    for (int c = 0; c < width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * width + c;
      row[c] = cv::Vec4b(gray[i], gray[i], gray[i], alpha[i]);
    }
  }
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(".png", bgra, bytes)) throw core::Error(path, "", "PNG encoding failed");
  } catch (const cv::Exception& e) {
    throw core::Error(path, "", std::string("PNG encoding failed: ") + e.what());
  }
  core::writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace adit::io
