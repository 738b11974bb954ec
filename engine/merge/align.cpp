#include "engine/merge/align.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/merge/regrid.hpp"
#include "engine/merge/sparse_ecc.hpp"

namespace adit::merge {
namespace {

struct Images {
  cv::Mat wallsA, wallsB, knownA, knownB;  // CV_32F 0/1 walls, CV_8U 0/255 known, on the window at the finest cell
};

// The walls: occupied cells within `depth` cells of free ground. A map built from scans has
// walls a few cells thick with unknown rock behind; a drawn map one cell thick, or its rock
// painted solid: within a depth of the face they are alike, so how thick a wall is drawn and
// how rock is painted change little of what is compared.
cv::Mat wallMask(const core::GridMap& m, const CellClassifier& cls, int depth) {
  cv::Mat freeMask(m.height, m.width, CV_8U), occ(m.height, m.width, CV_8U);
  for (int y = 0; y < m.height; ++y) {
    auto* f = freeMask.ptr<std::uint8_t>(y);
    auto* o = occ.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.width; ++x) {
      const CellState c = cls(m.at(x, y));
      f[x] = c == CellState::Free ? 1 : 0;
      o[x] = c == CellState::Occupied ? 1 : 0;
    }
  }
  cv::Mat nearFree;
  cv::dilate(freeMask, nearFree, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * depth + 1, 2 * depth + 1)));
  return occ & nearFree;
}

// Walls as 0/1 floats, without specks smaller than minComponent cells (dust, people: nothing
// to align on, and each would be a blob of signal after the blur).
cv::Mat wallImage(const cv::Mat& walls, int minComponent) {
  cv::Mat occ = walls.clone();
  if (minComponent > 1) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(occ, labels, stats, centroids, 8, CV_32S);
    std::vector<std::uint8_t> keep(static_cast<std::size_t>(n), 1);
    keep[0] = 0;
    for (int l = 1; l < n; ++l) keep[static_cast<std::size_t>(l)] = stats.at<int>(l, cv::CC_STAT_AREA) >= minComponent;
    for (int y = 0; y < occ.rows; ++y) {
      const int* lr = labels.ptr<int>(y);
      auto* row = occ.ptr<std::uint8_t>(y);
      for (int x = 0; x < occ.cols; ++x) row[x] = keep[static_cast<std::size_t>(lr[x])];
    }
  }
  cv::Mat img;
  occ.convertTo(img, CV_32F);
  return img;
}

// What a map observed: free ground and its walls (rock painted solid behind them was not).
cv::Mat knownImage(const core::GridMap& m, const CellClassifier& cls, const cv::Mat& walls) {
  cv::Mat img = walls * 255;
  for (int y = 0; y < m.height; ++y) {
    auto* row = img.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.width; ++x)
      if (cls(m.at(x, y)) == CellState::Free) row[x] = 255;
  }
  return img;
}

cv::Mat blurred(const cv::Mat& img, double sigmaPx) {
  if (sigmaPx < 0.3) return img.clone();
  const int k = 2 * static_cast<int>(std::ceil(3 * sigmaPx)) + 1;
  cv::Mat out;
  cv::GaussianBlur(img, out, cv::Size(k, k), sigmaPx, sigmaPx, cv::BORDER_CONSTANT);
  return out;
}

cv::Mat shrink(const cv::Mat& img, int factor) {
  if (factor == 1) return img;
  cv::Mat out;
  cv::resize(img, out, cv::Size(img.cols / factor, img.rows / factor), 0, 0, cv::INTER_AREA);
  return out;
}

// Metric window warp (u_B = R u_A + t) <-> ECC's pixel warp at cell r (pixel centres at (i + 0.5) r).
cv::Mat toPixels(double yaw, double tx, double ty, double r) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  cv::Mat w = (cv::Mat_<float>(2, 3) << c, -s, tx / r + 0.5 * (c - s) - 0.5, s, c, ty / r + 0.5 * (s + c) - 0.5);
  return w;
}

// Smaller / larger eigenvalue of the structure tensor of `img` over `where`, and the direction
// of the smaller (what a shift along it changes least).
double structureConditioning(const cv::Mat& img, const cv::Mat& where, double& weakDirection) {
  cv::Mat gx, gy;
  cv::Sobel(img, gx, CV_32F, 1, 0);
  cv::Sobel(img, gy, CV_32F, 0, 1);
  double xx = 0, yy = 0, xy = 0;
  for (int y = 0; y < img.rows; ++y) {
    const float* a = gx.ptr<float>(y);
    const float* b = gy.ptr<float>(y);
    const std::uint8_t* m = where.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x)
      if (m[x]) xx += a[x] * a[x], yy += b[x] * b[x], xy += a[x] * b[x];
  }
  const double tr = xx + yy, det = xx * yy - xy * xy, disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double big = 0.5 * tr + disc, small = 0.5 * tr - disc;
  // Eigenvector of the smaller eigenvalue.
  weakDirection = std::abs(xy) > 1e-12 ? std::atan2(small - xx, xy) : (xx <= yy ? 0.0 : 0.5 * core::kPi);
  return big > 0 ? std::max(0.0, small) / big : 0.0;
}

// Share of `walls` (0/1 floats) where `where` is set that lie within tol pixels of `other`'s walls.
double agreement(const cv::Mat& walls, const cv::Mat& other, const cv::Mat& where, double tol) {
  cv::Mat notOther = other < 0.5, dist;
  cv::distanceTransform(notOther, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::size_t n = 0, near = 0;
  for (int y = 0; y < walls.rows; ++y) {
    const float* w = walls.ptr<float>(y);
    const float* d = dist.ptr<float>(y);
    const std::uint8_t* m = where.ptr<std::uint8_t>(y);
    for (int x = 0; x < walls.cols; ++x)
      if (w[x] > 0.5f && m[x]) ++n, near += d[x] <= tol;
  }
  return n ? static_cast<double>(near) / static_cast<double>(n) : 0.0;
}

void toMetric(const cv::Mat& w, double r, double& yaw, double& tx, double& ty) {
  const double c = w.at<float>(0, 0), s = w.at<float>(1, 0);
  yaw = std::atan2(s, c);
  const double cn = std::cos(yaw), sn = std::sin(yaw);
  tx = r * (w.at<float>(0, 2) - 0.5 * (cn - sn) + 0.5);
  ty = r * (w.at<float>(1, 2) - 0.5 * (sn + cn) + 0.5);
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

constexpr std::size_t kDensePixels = 1000000;  // OpenCV's dense ECC up to this image size

std::vector<cv::Point> nearWalls(const cv::Mat& tA, const cv::Mat& iB, const cv::Mat& warp) {
  double maxA = 0, maxB = 0;
  cv::minMaxLoc(tA, nullptr, &maxA);
  cv::minMaxLoc(iB, nullptr, &maxB);
  return signalPixels(tA, iB, warp, static_cast<float>(0.02 * std::max(maxA, maxB)), 3);
}

}  // namespace

Alignment alignMaps(const core::GridMap& a, const core::GridMap& b, const core::Pose2& initial, const AlignParams& p,
                    const CellClassifier& cls, const std::string& aName, const std::string& bName) {
  const auto t0 = std::chrono::steady_clock::now();
  Alignment out;
  out.initial = out.a_from_b = initial;
  std::size_t walls = 0;
  for (auto v : b.cells) walls += cls(v) == CellState::Occupied;
  if (walls < static_cast<std::size_t>(p.min_wall_cells))
    throw core::Error(bName, "",
                      "has " + std::to_string(walls) + " occupied cells, fewer than the " +
                          std::to_string(p.min_wall_cells) + " an alignment needs (no walls to align on)");

  // The window: B's known cells where the guess puts them, plus the margin.
  double bx0, by0, bx1, by1;
  if (!knownBounds(b, initial, cls, bx0, by0, bx1, by1))
    throw core::Error(bName, "", "has no known cells (nothing observed)");
  const double ax0 = a.origin.x, ay0 = a.origin.y, ax1 = ax0 + a.width * a.resolution,
               ay1 = ay0 + a.height * a.resolution;
  if (bx0 >= ax1 || bx1 <= ax0 || by0 >= ay1 || by1 <= ay0) {
    throw core::Error(
        aName, "",
        fmt::format(
            "the update map placed by the initial guess (x {:.1f}..{:.1f}, y {:.1f}..{:.1f} m) lies entirely outside "
            "this map (x {:.1f}..{:.1f}, y {:.1f}..{:.1f} m): nothing to align on",
            bx0, bx1, by0, by1, ax0, ax1, ay0, ay1));
  }
  const double rf = std::max(p.finest_cell, a.resolution);
  const int levels = 1 + std::max(0, static_cast<int>(std::lround(std::log2(std::max(1.0, p.coarsest_cell / rf)))));
  const int top = 1 << (levels - 1);
  Frame win;
  win.resolution = rf;
  // All of B's placed footprint (its part outside A counts against the overlap), and of A
  // only what lies within the margin of it.
  win.x0 = ax0 + std::floor((bx0 - p.margin - ax0) / rf) * rf;  // on A's cell edges: A is copied, not resampled
  win.y0 = ay0 + std::floor((by0 - p.margin - ay0) / rf) * rf;
  const double wx1 = bx1 + p.margin, wy1 = by1 + p.margin;
  win.width = std::max(top, (static_cast<int>(std::ceil((wx1 - win.x0) / rf)) + top - 1) / top * top);
  win.height = std::max(top, (static_cast<int>(std::ceil((wy1 - win.y0) / rf)) + top - 1) / top * top);

  Images im;
  const int depth = std::max(1, static_cast<int>(std::lround(p.wall_depth / rf)));
  const core::GridMap aw = resample(a, core::Pose2(), win, cls);
  const cv::Mat wallsA = wallMask(aw, cls, depth);
  im.wallsA = wallImage(wallsA, p.min_wall_component);
  im.knownA = knownImage(aw, cls, wallsA);
  const core::GridMap bw = resample(b, initial, win, cls);
  const cv::Mat wallsB = wallMask(bw, cls, depth);
  im.wallsB = wallImage(wallsB, p.min_wall_component);
  im.knownB = knownImage(bw, cls, wallsB);

  double yaw = 0, tx = 0, ty = 0;  // metric window warp, identity = the guess
  // Rotation about B's centre in window coordinates: u_B = R (u_A - c) + c.
  const double cx = 0.5 * (bx0 + bx1) - win.x0, cy = 0.5 * (by0 + by1) - win.y0;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, p.iterations, p.epsilon);
  for (int l = levels - 1; l >= 0; --l) {
    const auto tl = std::chrono::steady_clock::now();
    const int f = 1 << l;
    const double r = rf * f;
    const double frac = levels > 1 ? static_cast<double>(l) / (levels - 1) : 0.0;
    const double sigma = p.blur_sigma * std::pow(p.coarse_blur_sigma / p.blur_sigma, frac);
    const cv::Mat tA = blurred(shrink(im.wallsA, f), sigma / r);
    const cv::Mat iB = blurred(shrink(im.wallsB, f), sigma / r);
    // What B observed, grown by two blur widths: B's walls sit on the edge of its known
    // cells (rock behind them is unknown), and their blurred profile must be inside.
    cv::Mat maskB = shrink(im.knownB, f) >= 128;
    const int grow = 1 + static_cast<int>(std::ceil(2 * sigma / r));
    const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * grow + 1, 2 * grow + 1));
    cv::dilate(maskB, maskB, disc);
    // ... and only where A knows the ground too (grown the same): the new ground of the update
    // (rock in A) does not correlate with anything and would make ECC oscillate. A's known
    // cells are brought into B's window coordinates with the estimate so far.
    cv::Mat knownA = shrink(im.knownA, f) >= 128, knownAinB;
    cv::dilate(knownA, knownA, disc);
    cv::warpAffine(knownA, knownAinB, toPixels(yaw, tx, ty, r), maskB.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                   0);
    const cv::Mat mask = maskB & knownAinB;
    std::vector<double> starts = {0.0};
    if (l == levels - 1 && p.yaw_step_deg > 0)
      for (double d = p.yaw_step_deg; d <= p.max_correction_deg + 1e-9; d += p.yaw_step_deg)
        starts.insert(starts.end(), {core::deg2rad(d), -core::deg2rad(d)});
    double bestRho = -2;
    cv::Mat best;
    const bool sparse = l < levels - 1 && tA.total() > kDensePixels;
    std::string failure;
    for (double y0 : starts) {
      const double c = std::cos(yaw + y0), s = std::sin(yaw + y0);
      cv::Mat warp =
          y0 == 0 ? toPixels(yaw, tx, ty, r) : toPixels(yaw + y0, cx - (c * cx - s * cy), cy - (s * cx + c * cy), r);
      if (sparse) {
        // Large images below the coarsest level, where the search starts within a pixel or
        // two: the same iteration on the pixels near walls only (a tenth of the image).
        const SparseEccResult e = sparseEcc(tA, iB, mask, nearWalls(tA, iB, warp), warp, p.iterations, p.epsilon);
        if (e.iterations > 0 && e.correlation > bestRho) bestRho = e.correlation, best = warp;
        if (e.iterations == 0) failure = "no overlapping wall pixels";
        continue;
      }
      try {
        const double rho = cv::findTransformECC(tA, iB, warp, cv::MOTION_EUCLIDEAN, stop, mask, 1);
        if (rho > bestRho) bestRho = rho, best = warp;
      } catch (const cv::Exception& e) {
        failure = e.err;
      }
    }
    // A finer level that did not converge (ECC stops when the correlation would drop) keeps the
    // coarser level's estimate: the checks below judge the result whatever level made it.
    const bool kept = best.empty() && l < levels - 1;
    if (kept) {
      best = toPixels(yaw, tx, ty, r);
      bestRho = NAN;
    }
    if (best.empty()) {
      out.refused = true;
      out.reason = fmt::format("the correlation search did not converge at the {:.2f} m level ({})", r, failure);
      break;
    }
    toMetric(best, r, yaw, tx, ty);
    if (l == 0) {
      // The reported correlation, the same for every map size: over the pixels near walls
      // (what the sparse iteration measured already; the dense one measures the whole mask).
      cv::Mat w = best.clone();
      out.correlation =
          sparse && !kept ? bestRho : sparseEcc(tA, iB, mask, nearWalls(tA, iB, best), w, 1, p.epsilon).correlation;
    }
    if (l == 0) {  // how much of what B observed A knows, at the result
      cv::Mat knownAinBNow;
      cv::warpAffine(knownA, knownAinBNow, best, mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
      const int grownB = cv::countNonZero(maskB);
      out.overlap = grownB ? static_cast<double>(cv::countNonZero(maskB & knownAinBNow)) / grownB : 0.0;
      // Both ways, in A's window coordinates: B's walls and known ground brought over by the result.
      cv::Mat wallsBinA, knownBinA;
      cv::warpAffine(im.wallsB, wallsBinA, best, im.wallsA.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                     cv::BORDER_CONSTANT, 0);
      cv::warpAffine(maskB, knownBinA, best, im.wallsA.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                     cv::BORDER_CONSTANT, 0);
      const double tol = p.wall_agreement_tolerance / r;
      out.walls_b_on_a = agreement(wallsBinA, im.wallsA, knownA, tol);
      out.walls_a_on_b = agreement(im.wallsA, wallsBinA, knownBinA, tol);
      // Image rows go with y: the direction is in the map's frame as it is.
      double weak = 0;
      out.conditioning = structureConditioning(tA, knownA & knownBinA, weak);
      out.weak_direction_deg = core::rad2deg(std::remainder(weak, core::kPi));
    }
    out.levels.push_back({r, bestRho, std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count()});
  }
  if (!out.refused) {
    // u_B = R u_A + t in window coordinates; B placed by the guess -> A is its inverse.
    const core::Pose2 W(tx, ty, yaw), X0(win.x0, win.y0, 0);
    out.a_from_b = X0 * W.inverse() * X0.inverse() * initial;
  }
  const Eigen::Vector2d centre(0.5 * (bx0 + bx1), 0.5 * (by0 + by1));  // placed by the guess
  const Eigen::Vector2d moved = out.a_from_b * (initial.inverse() * centre);
  out.shift = (moved - centre).norm();
  out.turn_deg = core::rad2deg(wrap(out.a_from_b.yaw - initial.yaw));
  const double agree = std::min(out.walls_b_on_a, out.walls_a_on_b);
  if (!out.refused && out.correlation < p.min_correlation && agree < p.min_wall_agreement) {
    out.refused = true;
    out.reason = fmt::format(
        "the wall correlation {:.3f} is below the {:.3f} required and only {:.0f}% of B's walls lie within {:.2f} m "
        "of A's and {:.0f}% of A's of B's ({:.0f}% required both ways): the maps do not match here",
        out.correlation, p.min_correlation, 100 * out.walls_b_on_a, p.wall_agreement_tolerance, 100 * out.walls_a_on_b,
        100 * p.min_wall_agreement);
  } else if (!out.refused && out.conditioning < p.min_conditioning) {
    out.refused = true;
    out.reason = fmt::format(
        "the walls both maps know hardly pin the shift along {:.0f} deg (conditioning {:.3f}, {:.3f} required): a "
        "straight stretch, where the result is wherever the guess put it; align by hand, or accept it after looking",
        out.weak_direction_deg, out.conditioning, p.min_conditioning);
  } else if (!out.refused && out.overlap < p.min_overlap) {
    out.refused = true;
    out.reason = fmt::format(
        "only {:.0f}% of what B observed falls on ground A knows ({:.0f}% required): B is not where the "
        "guess puts it",
        100 * out.overlap, 100 * p.min_overlap);
  } else if (!out.refused && (out.shift > p.max_correction || std::abs(out.turn_deg) > p.max_correction_deg)) {
    out.refused = true;
    out.reason = fmt::format(
        "the best match moved B {:.2f} m and {:.2f} deg from the initial guess, more than the {:.2f} m / {:.1f} deg "
        "allowed (a look-alike place, not a correction of the localization)",
        out.shift, out.turn_deg, p.max_correction, p.max_correction_deg);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace adit::merge
