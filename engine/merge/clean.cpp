#include "engine/merge/clean.hpp"

#include <opencv2/imgproc.hpp>

#include "engine/merge/state_image.hpp"

namespace adit::merge {

CleanStats cleanMap(core::GridMap& m, const CleanParams& p, const CellClassifier& cls) {
  CleanStats st;
  if (m.width <= 0 || m.height <= 0) return st;
  const cv::Mat state = stateImage(m, cls);
  cv::Mat occ = state == static_cast<std::uint8_t>(CellState::Occupied);
  const auto set = [&](const cv::Mat& mask, std::int8_t v) {
    std::vector<cv::Point> px;
    cv::findNonZero(mask, px);
    for (const auto& q : px) m.at(q.x, q.y) = v;
    return px.size();
  };
  if (p.close_size > 1) {
    cv::Mat closed;
    cv::morphologyEx(occ, closed, cv::MORPH_CLOSE, cv::Mat::ones(p.close_size, p.close_size, CV_8U), {-1, -1}, 1,
                     cv::BORDER_CONSTANT, 0);
    st.closed = set(closed & ~occ, 100);
    occ = closed;
  }
  if (p.min_component > 1) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(occ, labels, stats, centroids, 8, CV_32S);
    std::vector<std::uint8_t> drop(static_cast<std::size_t>(n), 0);
    for (int l = 1; l < n; ++l)
      if (stats.at<int>(l, cv::CC_STAT_AREA) < p.min_component) {
        drop[static_cast<std::size_t>(l)] = 255;
        ++st.components_dropped;
      }
    if (st.components_dropped == 0) return st;
    cv::Mat dropped(m.height, m.width, CV_8U);
    for (int y = 0; y < m.height; ++y) {
      const int* lr = labels.ptr<int>(y);
      auto* dr = dropped.ptr<std::uint8_t>(y);
      for (int x = 0; x < m.width; ++x) dr[x] = drop[static_cast<std::size_t>(lr[x])];
    }
    // Dropped speckle becomes free where free ground touches it, unknown elsewhere.
    cv::Mat freeNear;
    cv::dilate(state == static_cast<std::uint8_t>(CellState::Free), freeNear, cv::Mat::ones(3, 3, CV_8U));
    st.dropped = set(dropped & freeNear, 0);
    st.dropped += set(dropped & ~freeNear, core::GridMap::kUnknown);
  }
  return st;
}

}  // namespace adit::merge
