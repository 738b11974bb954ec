#include "engine/merge/state_image.hpp"

namespace adit::merge {

cv::Mat stateImage(const core::GridMap& m, const CellClassifier& cls) {
  cv::Mat table(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i)
    table.at<std::uint8_t>(i) = static_cast<std::uint8_t>(cls(static_cast<std::int8_t>(static_cast<std::uint8_t>(i))));
  // The cells are int8; as bytes, -1 is 255 and 0..100 stay 0..100.
  const cv::Mat cells(m.height, m.width, CV_8U, const_cast<std::int8_t*>(m.cells.data()));
  cv::Mat out;
  cv::LUT(cells, table, out);
  return out;
}

}  // namespace adit::merge
