#include "engine/merge/sparse_ecc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

using namespace adit;

// Walls of a room-and-pillar plan, blurred, and the same plan moved by a known Euclidean warp:
// the sparse iteration on the pixels near walls finds the warp to a tenth of a pixel.
TEST(SparseEcc, RecoversAKnownWarpOnThePixelsNearWalls) {
  cv::Mat walls = cv::Mat::zeros(400, 500, CV_32F);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) cv::rectangle(walls, cv::Rect(40 + i * 110, 40 + j * 120, 70, 80), 1.0, 1);
  cv::Mat tmpl, moved, input;
  cv::GaussianBlur(walls, tmpl, cv::Size(0, 0), 2.0);
  const double theta = 1.0 * M_PI / 180, tx = 1.3, ty = -0.7;
  const cv::Mat truth =
      (cv::Mat_<float>(2, 3) << std::cos(theta), -std::sin(theta), tx, std::sin(theta), std::cos(theta), ty);
  // input(W x) = tmpl(x): input = tmpl warped forward by W.
  cv::warpAffine(tmpl, input, truth, tmpl.size(), cv::INTER_LINEAR);
  const cv::Mat mask(tmpl.size(), CV_8U, cv::Scalar(255));
  cv::Mat warp = cv::Mat::eye(2, 3, CV_32F);
  const auto px = merge::signalPixels(tmpl, input, warp, 0.005f, 3);
  EXPECT_LT(px.size(), tmpl.total() / 2);  // sparse
  const merge::SparseEccResult r = merge::sparseEcc(tmpl, input, mask, px, warp, 50, 1e-7);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.correlation, 0.95);
  EXPECT_NEAR(warp.at<float>(0, 2), tx, 0.1);
  EXPECT_NEAR(warp.at<float>(1, 2), ty, 0.1);
  EXPECT_NEAR(std::atan2(warp.at<float>(1, 0), warp.at<float>(0, 0)), theta, 0.05 * M_PI / 180);
  // One iteration only measures the correlation at the warp.
  cv::Mat same = warp.clone();
  const double rho = merge::sparseEcc(tmpl, input, mask, px, same, 1, 1e-7).correlation;
  EXPECT_GT(rho, 0.95);
  EXPECT_EQ(cv::norm(same, warp), 0.0);
}
