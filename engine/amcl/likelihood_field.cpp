#include "engine/amcl/likelihood_field.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/amcl/amcl_params.hpp"

namespace adit::amcl {

LikelihoodField::LikelihoodField(const core::GridMap& map, const LaserParams& p)
    : w_(map.width),
      h_(map.height),
      res_(map.resolution),
      inv_res_(1.0 / map.resolution),
      ox_(map.origin.x),
      oy_(map.origin.y),
      max_dist_(p.max_occ_dist) {
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  state_.resize(n);
  // OpenCV's distance transform measures the distance to the nearest zero pixel.
  cv::Mat notOccupied(h_, w_, CV_8U);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const std::int8_t v = map.at(x, y);
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      state_[i] = v >= 65 ? CellState::Occupied : (v >= 0 && v <= 25 ? CellState::Free : CellState::Unknown);
      notOccupied.at<std::uint8_t>(y, x) = state_[i] == CellState::Occupied ? 0 : 255;
      if (state_[i] == CellState::Free) free_.push_back(static_cast<std::uint32_t>(i));
    }
  cv::Mat dist;
  cv::distanceTransform(notOccupied, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  dist_.resize(n);
  code_.resize(n);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      const double d = std::min(static_cast<double>(dist.at<float>(y, x)) * res_, max_dist_);
      dist_[i] = static_cast<float>(d);
      code_[i] = static_cast<std::uint8_t>(std::lround(d / max_dist_ * 255.0));
    }
  // Code k stands for the distance k / 255 * max_occ_dist (2 m: 7.8 mm steps).
  const double denom = 2.0 * p.sigma_hit * p.sigma_hit, zRand = p.z_rand / p.max_range;
  for (int k = 0; k < 256; ++k) {
    const double d = k / 255.0 * max_dist_, pz = p.z_hit * std::exp(-d * d / denom) + zRand;
    pz3_table_[k] = static_cast<float>(pz * pz * pz);
    log_pz_table_[k] = static_cast<float>(std::log(pz));
  }
}

double LikelihoodField::castRay(double x, double y, double a, double maxRange) const {
  // Steps of half a cell: simple, and exact enough for the beam model's 0.1 m sigma.
  const double step = 0.5 * res_, c = std::cos(a) * step, s = std::sin(a) * step;
  const int n = static_cast<int>(maxRange / step);
  for (int i = 1; i <= n; ++i) {
    int cx, cy;
    if (!cellOf(x + c * i, y + s * i, cx, cy)) return maxRange;
    if (stateAt(cx, cy) == CellState::Occupied) return i * step;
  }
  return maxRange;
}

}  // namespace adit::amcl
