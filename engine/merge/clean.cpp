#include "engine/merge/clean.hpp"

#include <opencv2/imgproc.hpp>

namespace adit::merge {

CleanStats cleanMap(core::GridMap& m, const CleanParams& p, const CellClassifier& cls) {
  CleanStats st;
  if (m.width <= 0 || m.height <= 0) return st;
  cv::Mat occ(m.height, m.width, CV_8U), known(m.height, m.width, CV_8U);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const CellState s = cls(m.at(x, y));
      occ.at<std::uint8_t>(y, x) = s == CellState::Occupied ? 255 : 0;
      known.at<std::uint8_t>(y, x) = s != CellState::Unknown ? 255 : 0;
    }
  if (p.close_size > 1) {
    cv::Mat closed;
    cv::morphologyEx(occ, closed, cv::MORPH_CLOSE, cv::Mat::ones(p.close_size, p.close_size, CV_8U), {-1, -1}, 1,
                     cv::BORDER_CONSTANT, 0);
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        if (closed.at<std::uint8_t>(y, x) && !occ.at<std::uint8_t>(y, x)) {
          m.at(x, y) = 100;
          ++st.closed;
        }
    occ = closed;
  }
  if (p.min_component > 1) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(occ, labels, stats, centroids, 8, CV_32S);
    std::vector<char> drop(static_cast<std::size_t>(n), 0);
    for (int l = 1; l < n; ++l)
      if (stats.at<int>(l, cv::CC_STAT_AREA) < p.min_component) {
        drop[static_cast<std::size_t>(l)] = 1;
        ++st.components_dropped;
      }
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const int l = labels.at<int>(y, x);
        if (l == 0 || !drop[static_cast<std::size_t>(l)]) continue;
        bool freeNear = false;
        for (int dy = -1; dy <= 1 && !freeNear; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (m.inside(nx, ny) && cls(m.at(nx, ny)) == CellState::Free) {
              freeNear = true;
              break;
            }
          }
        m.at(x, y) = freeNear ? 0 : core::GridMap::kUnknown;
        ++st.dropped;
      }
  }
  return st;
}

}  // namespace adit::merge
