#include "engine/merge/sparse_ecc.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace adit::merge {
namespace {

// Bilinear sample of a CV_32F image at (x, y); false outside.
bool sample(const cv::Mat& img, double x, double y, float& v) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= img.cols || y0 + 1 >= img.rows) return false;
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0) + x0;
  const float* r1 = img.ptr<float>(y0 + 1) + x0;
  v = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
  return true;
}

}  // namespace

std::vector<cv::Point> signalPixels(const cv::Mat& tmpl, const cv::Mat& input, const cv::Mat& warp, float threshold,
                                    int radius) {
  cv::Mat back;
  cv::warpAffine(input, back, warp, tmpl.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
  cv::Mat sig = (tmpl > threshold) | (back > threshold);
  if (radius > 0)
    cv::dilate(sig, sig, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)));
  std::vector<cv::Point> px;
  cv::findNonZero(sig, px);
  return px;
}

SparseEccResult sparseEcc(const cv::Mat& tmpl, const cv::Mat& input, const cv::Mat& mask,
                          const std::vector<cv::Point>& pixels, cv::Mat& warp, int iterations, double epsilon) {
  SparseEccResult res;
  cv::Mat gx, gy;
  cv::Sobel(input, gx, CV_32F, 1, 0, 3, 1.0 / 8);  // scaled to the true derivative
  cv::Sobel(input, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  const std::size_t n = pixels.size();
  std::vector<double> t(n), iw(n), j0(n), j1(n), j2(n);
  std::vector<char> ok(n);
  double theta = std::atan2(warp.at<float>(1, 0), warp.at<float>(0, 0));
  double tx = warp.at<float>(0, 2), ty = warp.at<float>(1, 2);
  double lastRho = -2;
  bool failed = false;
  double bestRho = -2, bestTheta = theta, bestTx = tx, bestTy = ty;  // the best warp evaluated
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(theta), s = std::sin(theta);
    std::size_t m = 0;
    double st = 0, si = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = pixels[k].x, y = pixels[k].y;
      const double u = c * x - s * y + tx, v = s * x + c * y + ty;
      float iv, gxv, gyv;
      const int ui = static_cast<int>(std::lround(u)), vi = static_cast<int>(std::lround(v));
      ok[k] = ui >= 0 && vi >= 0 && ui < mask.cols && vi < mask.rows && mask.at<std::uint8_t>(vi, ui) &&
              sample(input, u, v, iv) && sample(gx, u, v, gxv) && sample(gy, u, v, gyv);
      if (!ok[k]) continue;
      t[k] = tmpl.at<float>(pixels[k].y, pixels[k].x);
      iw[k] = iv;
      // d(u, v)/d theta = (-s x - c y, c x - s y); d/dtx = (1, 0); d/dty = (0, 1).
      j0[k] = gxv * (-s * x - c * y) + gyv * (c * x - s * y);
      j1[k] = gxv;
      j2[k] = gyv;
      st += t[k], si += iw[k];
      ++m;
    }
    if (m < 10) {
      failed = true;
      break;
    }
    const double mt = st / m, mi = si / m;
    cv::Matx33d H = cv::Matx33d::zeros();
    cv::Vec3d ip(0, 0, 0), tp(0, 0, 0);
    double tt = 0, ii = 0, ti = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!ok[k]) continue;
      const double a = t[k] - mt, b = iw[k] - mi;
      const cv::Vec3d j(j0[k], j1[k], j2[k]);
      H += j * j.t();
      ip += j * b;
      tp += j * a;
      tt += a * a, ii += b * b, ti += a * b;
    }
    const double rho = ti / std::sqrt(tt * ii);
    if (!std::isfinite(rho)) {
      failed = true;
      break;
    }
    res.iterations = it + 1;
    if (rho > bestRho) {
      bestRho = rho, bestTheta = theta, bestTx = tx, bestTy = ty;
    } else if (rho < bestRho - 0.05) {
      break;  // diverging: keep the best
    }
    const cv::Matx33d Hi = H.inv(cv::DECOMP_CHOLESKY);
    const cv::Vec3d hip = Hi * ip;
    const double lambdaN = ii - ip.dot(hip), lambdaD = ti - tp.dot(hip);
    if (lambdaD <= 0) {
      failed = true;
      break;
    }
    const double lambda = lambdaN / lambdaD;
    // error = lambda * t - i; dp = H^-1 J^T error.
    const cv::Vec3d dp = Hi * (lambda * tp - ip);
    theta += dp[0], tx += dp[1], ty += dp[2];
    if (std::abs(rho - lastRho) < epsilon) break;
    lastRho = rho;
  }
  res.converged = !failed && res.iterations > 0;
  if (bestRho > -2) {
    res.correlation = bestRho;
    const double c = std::cos(bestTheta), s = std::sin(bestTheta);
    warp = (cv::Mat_<float>(2, 3) << c, -s, bestTx, s, c, bestTy);
  }
  return res;
}

}  // namespace adit::merge
