#pragma once
// The ECC iteration of Evangelidis and Psarakis (PAMI 2008), as OpenCV's findTransformECC
// runs it for a Euclidean warp (forward additive, with the photometric scale lambda), but
// over a given subset of the template's pixels: on a map, only the pixels near a wall carry
// signal, so the finest pyramid level of a 2400 x 1800 map costs a tenth of the dense
// iteration. The correlation is the zero-mean normalised cross-correlation over the pixels
// used (those whose warped position falls inside the input and its mask).

#include <opencv2/core.hpp>
#include <vector>

namespace adit::merge {

struct SparseEccResult {
  double correlation = 0;
  int iterations = 0;
  bool converged = false;  ///< false: lambda's denominator went non-positive or too few pixels (the
                           ///< warp keeps the updates made until then)
};

/// tmpl, input: CV_32F of the same size; mask: CV_8U on the input (0: not observed); warp:
/// 2x3 CV_32F (template pixel -> input pixel), updated in place to the best warp evaluated
/// (the iteration stops when the correlation falls 0.05 below the best). With iterations = 1
/// it only measures the correlation at `warp`.
SparseEccResult sparseEcc(const cv::Mat& tmpl, const cv::Mat& input, const cv::Mat& mask,
                          const std::vector<cv::Point>& pixels, cv::Mat& warp, int iterations, double epsilon);

/// Template pixels within `radius` of signal (> threshold) in the template or in the input
/// brought back through `warp`: the pixels sparseEcc needs.
std::vector<cv::Point> signalPixels(const cv::Mat& tmpl, const cv::Mat& input, const cv::Mat& warp, float threshold,
                                    int radius);

}  // namespace adit::merge
