#include "engine/grid/map_render.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::grid {
namespace {

void writePng(const std::string& path, const cv::Mat& img) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", img, bytes)) throw core::Error(path, "", "PNG encoding failed");
  core::writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

void renderMap(const std::string& pngPath, const core::GridMap& map, const std::vector<Eigen::Vector2d>& path) {
  cv::Mat img(map.height, map.width, CV_8UC3);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int v = map.at(x, y);
      const auto g = static_cast<std::uint8_t>(v < 0 ? 160 : 255 - v * 255 / 100);
      img.at<cv::Vec3b>(map.height - 1 - y, x) = {g, g, g};
    }
  std::vector<cv::Point> pts;
  for (const auto& p : path)
    pts.emplace_back(static_cast<int>(std::floor((p.x() - map.origin.x) / map.resolution)),
                     map.height - 1 - static_cast<int>(std::floor((p.y() - map.origin.y) / map.resolution)));
  if (pts.size() > 1) cv::polylines(img, pts, false, cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
  writePng(pngPath, img);
}

void renderComparison(const std::string& pngPath, const core::GridMap& map, const core::GridMap& truth) {
  const double res = truth.resolution;
  cv::Mat img(truth.height, truth.width, CV_8UC3, cv::Scalar(160, 160, 160));
  cv::Mat truthWall = cv::Mat::zeros(truth.height, truth.width, CV_8U);
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x)
      if (truth.at(x, y) >= 65) truthWall.at<std::uint8_t>(truth.height - 1 - y, x) = 255;
  cv::Mat near;
  cv::dilate(truthWall, near, cv::Mat::ones(3, 3, CV_8U));
  const int ox = static_cast<int>(std::lround((map.origin.x - truth.origin.x) / res));
  const int oy = static_cast<int>(std::lround((map.origin.y - truth.origin.y) / res));
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int tx = x + ox, ty = truth.height - 1 - (y + oy);
      if (tx < 0 || ty < 0 || tx >= truth.width || ty >= truth.height) continue;
      const int v = map.at(x, y);
      if (v < 0) continue;
      if (v >= 65)
        img.at<cv::Vec3b>(ty, tx) = near.at<std::uint8_t>(ty, tx) ? cv::Vec3b(0, 0, 0) : cv::Vec3b(0, 0, 230);
      else if (v <= 25)
        img.at<cv::Vec3b>(ty, tx) = {255, 255, 255};
    }
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x)
      if (truthWall.at<std::uint8_t>(y, x) && img.at<cv::Vec3b>(y, x) != cv::Vec3b(0, 0, 0))
        img.at<cv::Vec3b>(y, x) = {230, 120, 0};
  writePng(pngPath, img);
}

}  // namespace adit::grid
