#include "engine/amcl/global_relocalizer.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/likelihood_field.hpp"
#include "engine/core/angles.hpp"

namespace adit::amcl {
namespace {

// Sliding-window maximum of width `win` over `in` (n values), for start positions
// -(win - 1) .. n - 1: out[j] = max(in[j - (win - 1) .. j] clipped), i.e. a window that
// starts at j - offset. Monotone deque, O(n).
void windowMax(const std::uint8_t* in, int n, int stride, int win, std::uint8_t* out, int outStride) {
  std::deque<int> q;
  const int m = n + win - 1;
  for (int j = 0; j < m; ++j) {
    // Window covering input [j - win + 1, j].
    if (j < n) {
      while (!q.empty() && in[q.back() * stride] <= in[j * stride]) q.pop_back();
      q.push_back(j);
    }
    while (!q.empty() && q.front() < j - win + 1) q.pop_front();
    out[j * outStride] = q.empty() ? 0 : in[q.front() * stride];
  }
}

struct Node {
  int x, y, angle, level;
  double score;
};

}  // namespace

GlobalRelocalizer::GlobalRelocalizer(const LikelihoodField& field, const RelocalizerParams& p, double sigma)
    : p_(p), res_(p.resolution), origin_(field.origin()) {
  w_ = std::max(1, static_cast<int>(std::ceil(field.width() * field.resolution() / res_)));
  h_ = std::max(1, static_cast<int>(std::ceil(field.height() * field.resolution() / res_)));
  // Level 0: the best score of the fine cells inside each search cell, as 0..255.
  std::vector<std::uint8_t> base(static_cast<std::size_t>(w_) * h_, 0);
  free_.assign(base.size(), 0);
  const double denom = 2 * sigma * sigma;
  for (int fy = 0; fy < field.height(); ++fy)
    for (int fx = 0; fx < field.width(); ++fx) {
      const Eigen::Vector2d c = field.cellCentre(fx, fy);
      const int sx = std::min(w_ - 1, static_cast<int>((c.x() - origin_.x()) / res_));
      const int sy = std::min(h_ - 1, static_cast<int>((c.y() - origin_.y()) / res_));
      const double d = field.distance(c.x(), c.y());
      auto& b = base[static_cast<std::size_t>(sy) * w_ + sx];
      b = std::max(b, static_cast<std::uint8_t>(std::lround(255 * std::exp(-d * d / denom))));
    }
  for (int sy = 0; sy < h_; ++sy)
    for (int sx = 0; sx < w_; ++sx) {
      const Eigen::Vector2d c = origin_ + Eigen::Vector2d((sx + 0.5) * res_, (sy + 0.5) * res_);
      free_[static_cast<std::size_t>(sy) * w_ + sx] = field.state(c.x(), c.y()) == CellState::Free;
    }
  for (int l = 0; l < p.levels; ++l) {
    Level lv;
    const int win = 1 << l;
    lv.offset = win - 1, lv.w = w_ + win - 1, lv.h = h_ + win - 1;
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(lv.w) * h_);
    for (int y = 0; y < h_; ++y)
      windowMax(&base[static_cast<std::size_t>(y) * w_], w_, 1, win, &rows[static_cast<std::size_t>(y) * lv.w], 1);
    lv.score.assign(static_cast<std::size_t>(lv.w) * lv.h, 0);
    for (int x = 0; x < lv.w; ++x) windowMax(&rows[x], h_, lv.w, win, &lv.score[x], lv.w);
    levels_.push_back(std::move(lv));
  }
}

std::uint8_t GlobalRelocalizer::at(const Level& l, int x, int y) const {
  // The window starting at cell x sits at index x + (win - 1) of the stored row (see windowMax).
  const int ix = x + l.offset, iy = y + l.offset;
  if (ix < 0 || iy < 0 || ix >= l.w || iy >= l.h) return 0;
  return l.score[static_cast<std::size_t>(iy) * l.w + ix];
}

std::vector<Candidate> GlobalRelocalizer::search(const std::vector<Eigen::Vector2d>& points,
                                                 const Eigen::AlignedBox2d& region) const {
  // Up to max_points points within range, evenly spread over the scan.
  std::vector<Eigen::Vector2d> pts;
  for (const auto& q : points)
    if (q.norm() <= p_.max_point_range) pts.push_back(q);
  if (pts.size() > static_cast<std::size_t>(p_.max_points)) {
    std::vector<Eigen::Vector2d> thin;
    const double step = static_cast<double>(pts.size()) / p_.max_points;
    for (int i = 0; i < p_.max_points; ++i) thin.push_back(pts[static_cast<std::size_t>(i * step)]);
    pts.swap(thin);
  }
  std::vector<Candidate> out;
  if (pts.size() < 10) return out;
  const int nAngles = std::max(1, static_cast<int>(std::lround(360.0 / p_.angular_step_deg)));
  // Rotated point offsets in search cells, per angle.
  std::vector<std::vector<Eigen::Vector2i>> offsets(static_cast<std::size_t>(nAngles));
  for (int a = 0; a < nAngles; ++a) {
    const double yaw = 2 * M_PI * a / nAngles, c = std::cos(yaw), s = std::sin(yaw);
    for (const auto& q : pts)
      offsets[static_cast<std::size_t>(a)].emplace_back(
          static_cast<int>(std::floor((c * q.x() - s * q.y()) / res_ + 0.5)),
          static_cast<int>(std::floor((s * q.x() + c * q.y()) / res_ + 0.5)));
  }
  int x0 = 0, y0 = 0, x1 = w_, y1 = h_;
  if (!region.isEmpty()) {
    x0 = std::clamp(static_cast<int>((region.min().x() - origin_.x()) / res_), 0, w_);
    y0 = std::clamp(static_cast<int>((region.min().y() - origin_.y()) / res_), 0, h_);
    x1 = std::clamp(static_cast<int>(std::ceil((region.max().x() - origin_.x()) / res_)), 0, w_);
    y1 = std::clamp(static_cast<int>(std::ceil((region.max().y() - origin_.y()) / res_)), 0, h_);
  }
  const double norm = 1.0 / (255.0 * static_cast<double>(pts.size()));
  auto scoreOf = [&](const Node& n) {
    const Level& l = levels_[static_cast<std::size_t>(n.level)];
    int sum = 0;
    // A pose sits at its cell's centre, so a point's cell is the pose's cell plus its offset.
    for (const auto& o : offsets[static_cast<std::size_t>(n.angle)]) sum += at(l, n.x + o.x(), n.y + o.y());
    return sum * norm;
  };
  const int top = p_.levels - 1, rootStep = 1 << top;
  std::vector<Node> stack;
  for (int a = 0; a < nAngles; ++a)
    for (int y = y0; y < y1; y += rootStep)
      for (int x = x0; x < x1; x += rootStep) {
        Node n{x, y, a, top, 0};
        n.score = scoreOf(n);
        if (n.score >= p_.min_score) stack.push_back(n);
      }
  std::sort(stack.begin(), stack.end(), [](const Node& a, const Node& b) { return a.score < b.score; });
  const double minSep = 1.0, minSepYaw = core::deg2rad(15);
  auto threshold = [&]() {
    return out.size() < static_cast<std::size_t>(p_.candidates) ? p_.min_score : out.back().score;
  };
  while (!stack.empty()) {
    const Node n = stack.back();
    stack.pop_back();
    if (n.score < threshold()) continue;
    if (n.level == 0) {
      if (n.x < x0 || n.y < y0 || n.x >= x1 || n.y >= y1 || !free_[static_cast<std::size_t>(n.y) * w_ + n.x]) continue;
      const Candidate c{
          core::Pose2(origin_.x() + (n.x + 0.5) * res_, origin_.y() + (n.y + 0.5) * res_, 2 * M_PI * n.angle / nAngles),
          n.score};
      // Non-maximum suppression: a near twin of a kept candidate replaces it only if better.
      auto twin = std::find_if(out.begin(), out.end(), [&](const Candidate& k) {
        return (k.pose.translation() - c.pose.translation()).norm() < minSep &&
               std::abs(core::wrapAngle(k.pose.yaw - c.pose.yaw)) < minSepYaw;
      });
      if (twin != out.end()) {
        if (twin->score >= c.score) continue;
        out.erase(twin);
      }
      out.push_back(c);
      std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
      if (out.size() > static_cast<std::size_t>(p_.candidates)) out.pop_back();
      continue;
    }
    const int half = 1 << (n.level - 1);
    std::vector<Node> children;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        Node c{n.x + dx * half, n.y + dy * half, n.angle, n.level - 1, 0};
        if (c.x >= x1 || c.y >= y1) continue;
        c.score = scoreOf(c);
        if (c.score >= threshold()) children.push_back(c);
      }
    std::sort(children.begin(), children.end(), [](const Node& a, const Node& b) { return a.score < b.score; });
    stack.insert(stack.end(), children.begin(), children.end());
  }
  return out;
}

}  // namespace adit::amcl
