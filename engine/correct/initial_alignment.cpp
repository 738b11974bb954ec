#include "engine/correct/initial_alignment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/error.hpp"

namespace adit::correct {
namespace {

struct Candidate {
  core::Pose3 pose;
  double score = 0;
};

std::string extentOf(const MapIndex& map) {
  const auto& s = map.stats();
  return fmt::format("x {:.1f}..{:.1f}, y {:.1f}..{:.1f}", s.min.x(), s.max.x(), s.min.y(), s.max.y()) +
         fmt::format(", z {:.1f}..{:.1f} m", s.min.z(), s.max.z());
}

// Share of the sample within maxDistance of a coarse plane (a quick test of a candidate).
double scoreOf(const MapIndex& map, const std::vector<Eigen::Vector3d>& sample, const core::Pose3& T,
               double maxDistance) {
  std::size_t hits = 0;
  for (const auto& p : sample) {
    const Eigen::Vector3d q = T * p;
    const lio::VoxelPlane* pl = map.coarse().planeAt(q);
    if (pl && std::abs(pl->normal.dot(q) + pl->offset) < maxDistance) ++hits;
  }
  return sample.empty() ? 0 : static_cast<double>(hits) / static_cast<double>(sample.size());
}

std::vector<Eigen::Vector3d> sampleOf(const std::vector<Eigen::Vector3d>& scan, int n) {
  std::vector<Eigen::Vector3d> out;
  const std::size_t step = std::max<std::size_t>(1, scan.size() / static_cast<std::size_t>(std::max(n, 1)));
  for (std::size_t i = 0; i < scan.size(); i += step) out.push_back(scan[i]);
  return out;
}

core::Pose3 poseAt(const Eigen::Vector3d& t, double yaw, const Eigen::Matrix3d& level) {
  core::Pose3 T = core::Pose3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * level;
  T.translation() = t;
  return T;
}

// Candidates on the floor columns (all of them, or those within radius of centre), scored.
std::vector<Candidate> scoreCandidates(const MapIndex& map, const std::vector<Eigen::Vector3d>& sample,
                                       const Eigen::Matrix3d& level, const SearchParams& s,
                                       const Eigen::Vector2d* centre, double radius) {
  const double maxDistance = 0.5 * std::max(0.2, 0.5 * s.spacing);  // a candidate is up to spacing / 2 off
  std::vector<Candidate> out;
  const int stride = std::max(1, static_cast<int>(std::lround(s.spacing / MapIndex::kColumnSize)));
  for (const auto& c : map.columns()) {
    const auto cell = (c.centre / MapIndex::kColumnSize).array().floor().cast<int>();
    if (centre ? (c.centre - *centre).norm() > radius : (cell.x() % stride != 0 || cell.y() % stride != 0)) continue;
    for (double h : s.heights)
      for (int k = 0; k < s.yaw_steps; ++k) {
        const core::Pose3 T = poseAt({c.centre.x(), c.centre.y(), c.floor_z + h}, 2 * M_PI * k / s.yaw_steps, level);
        out.push_back({T, scoreOf(map, sample, T, maxDistance)});
      }
  }
  return out;
}

}  // namespace

bool slidAlong(const RefinedStart& slid, const RefinedStart& placed, double distinct) {
  if (!slid.r.accepted || slid.r.unobserved_translations == 0) return false;
  const Eigen::Vector3d d = slid.r.weakest_direction.normalized();
  const Eigen::Vector3d off = slid.pose.translation() - placed.pose.translation();
  return (off - d * d.dot(off)).norm() < distinct;
}

void rankRefinedStarts(std::vector<RefinedStart>& refined, const SearchParams& s) {
  std::sort(refined.begin(), refined.end(), [](const RefinedStart& a, const RefinedStart& b) {
    return a.r.accepted != b.r.accepted ? a.r.accepted : a.r.inlier_share > b.r.inlier_share;
  });
  // On the 200 m sample flight from M0 the submap slid some metres along the roadway can
  // match as large a share as at the end wall that places it
  // (CorrectCli.FindsTheStartCorrectsTheDriftAndWritesThePapersTables).
  if (refined.empty() || refined.front().r.unobserved_translations == 0) return;
  const auto placed = std::find_if(refined.begin(), refined.end(), [&](const RefinedStart& r) {
    return r.r.accepted && r.r.unobserved_translations == 0 &&
           r.r.inlier_share >= refined.front().r.inlier_share - s.min_margin &&
           slidAlong(refined.front(), r, s.distinct);
  });
  if (placed != refined.end()) std::rotate(refined.begin(), placed, placed + 1);
}

InitialAlignment alignInitial(const MapIndex& map, const std::vector<Eigen::Vector3d>& scan, const core::Pose3& T_lio,
                              const InitialGuess& guess, const CorrectParams& params, const std::string& mapName) {
  const auto t0 = std::chrono::steady_clock::now();
  InitialAlignment out;
  const double lioYaw = core::yawOf(T_lio);
  const Eigen::Matrix3d level =
      Eigen::AngleAxisd(-lioYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_lio.linear();
  const SearchParams& s = params.search;
  if (scan.size() < 20) throw core::Error(mapName, "initial alignment", "the first scan has too few points");

  if (guess.kind != InitialGuess::Kind::Search && !map.covers(guess.position, 5.0)) {
    const std::string what = guess.kind == InitialGuess::Kind::Pose ? "the initial pose" : "marker " + guess.marker;
    throw core::Error(mapName, "initial alignment",
                      what +
                          fmt::format(" ({:.2f}, {:.2f}, {:.2f}) lies outside the map (", guess.position.x(),
                                      guess.position.y(), guess.position.z()) +
                          extentOf(map) + "): is the map in another frame or unit?");
  }
  // Registration from a candidate: the coarse step may move far.
  RegistrationParams refine = params.registration;
  refine.accept.max_jump = std::max(refine.accept.max_jump, 2 * s.spacing + 2.0);
  refine.accept.min_conditioning = s.min_conditioning;
  // The cells' planes only: planes through a few survey points see where along a roadway with
  // steel sets every metre the scan lies, but only within half a flange of the truth, so from a
  // candidate they would lock onto the nearest set instead of leaving the axis to the marker.
  // The corrections that follow track from the start with them.
  refine.fine.planes = "voxel";
  // The whole-map search's candidates lie metres apart along the roadway, so its coarse step
  // must move along it freely. Around a marker (or from a given pose) the conditioned coarse
  // step stands: the marker gives the axis, and a slide would leak into the height and the
  // side (0.27 m at the take-off of one arched flight, docs/benchmarks.md).
  if (guess.kind == InitialGuess::Kind::Search) refine.coarse.min_conditioning = 0;

  std::vector<Candidate> best;
  if (guess.kind == InitialGuess::Kind::Pose) {
    out.method = "pose";
    best.push_back({poseAt(guess.position, guess.yaw, level), 0});
  } else {
    const std::vector<Eigen::Vector3d> sample = sampleOf(scan, s.sample_points);
    const Eigen::Vector2d centre = guess.position.head<2>();
    std::vector<Candidate> all = guess.kind == InitialGuess::Kind::Marker
                                     ? scoreCandidates(map, sample, level, s, &centre, s.marker_radius)
                                     : scoreCandidates(map, sample, level, s, nullptr, 0);
    out.method = guess.kind == InitialGuess::Kind::Marker ? "marker " + guess.marker : "search";
    out.candidates = all.size();
    if (all.empty())
      throw core::Error(
          mapName, "initial alignment",
          guess.kind == InitialGuess::Kind::Marker
              ? "no map floor within " + fmt::format("{:.1f} m of marker ", s.marker_radius) + guess.marker
              : std::string("the map has no floor columns to search"));
    std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    // The best few per place and heading: a plain stretch of roadway scores well all along,
    // and must not crowd out the other places.
    for (const auto& c : all) {
      if (best.size() >= static_cast<std::size_t>(s.refine)) break;
      const bool crowded = std::any_of(best.begin(), best.end(), [&](const Candidate& k) {
        return (k.pose.translation() - c.pose.translation()).norm() < s.distinct &&
               std::abs(core::wrapAngle(core::yawOf(k.pose) - core::yawOf(c.pose))) < M_PI / 4;
      });
      if (!crowded) best.push_back(c);
    }
  }

  std::vector<RefinedStart> refined;
  for (const auto& c : best) {
    RegistrationResult r = registerScan(map, scan, c.pose, refine);
    refined.push_back({r.accepted ? r.pose : c.pose, r});
  }
  rankRefinedStarts(refined, s);
  RefinedStart& top = refined.front();
  // A direction the scan cannot place (the axis of a plain stretch of roadway): a marker
  // gives that coordinate; a search cannot know it.
  const bool axisUnknown = top.r.accepted && top.r.unobserved_translations > 0;
  if (axisUnknown && guess.kind == InitialGuess::Kind::Marker) {
    const Eigen::Vector3d d = top.r.weakest_direction.normalized();
    top.pose.translation() += d * d.dot(guess.position - top.pose.translation()) * (std::abs(d.z()) < 0.5 ? 1 : 0);
  }
  out.pose = top.pose;
  out.registration = top.r;
  out.score = top.r.inlier_share;
  // The best other place that passes the acceptance test too (in a roadway many places match
  // as large a share of the submap; the residuals tell the right one).
  for (const auto& r : refined)
    if (r.r.accepted && (r.pose.translation() - top.pose.translation()).norm() > s.distinct &&
        !slidAlong(r, top, s.distinct) && r.r.inlier_share > out.runner_up) {
      out.runner_up = r.r.inlier_share;
      out.runner_up_position = r.pose.translation();
    }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // A map in millimetres (or another frame) has its points where a metre-scale scan finds
  // no planes; its cells then look far too sparse, which says so with the numbers.
  const std::string sparse = map.stats().warning.empty() ? "" : "; note: " + map.stats().warning;
  if (guess.kind == InitialGuess::Kind::Pose && !top.r.accepted)
    throw core::Error(mapName, "initial alignment",
                      "the scan does not fit the map at the initial pose (" + top.r.reason +
                          "): is the pose right, and the map in the same frame and unit? (map extent " + extentOf(map) +
                          sparse + ")");
  if (!top.r.accepted)
    throw core::Error(
        mapName, "initial alignment",
        fmt::format("no start found: none of the {:.0f} best of {:.0f} candidates passes the acceptance test",
                    static_cast<double>(refined.size()), static_cast<double>(out.candidates)) +
            " (best: " + top.r.reason +
            "); is the map in the same unit and does it cover the start? (map "
            "extent " +
            extentOf(map) + ")");
  if (out.score < s.min_score)
    throw core::Error(
        mapName, "initial alignment",
        fmt::format("no start found: the best of {:.0f} candidates matches {:.0f} % of the scan (need {:.0f} %)",
                    static_cast<double>(std::max<std::size_t>(out.candidates, 1)), 100 * out.score, 100 * s.min_score) +
            "; is the map in the same unit and does it cover the start? (map extent " + extentOf(map) + ")");
  if (axisUnknown && guess.kind == InitialGuess::Kind::Search) {
    const Eigen::Vector3d d = top.r.weakest_direction;
    throw core::Error(
        mapName, "initial alignment",
        fmt::format("the start is ambiguous along ({:.2f}, {:.2f}, {:.2f}): the map there has no feature that places "
                    "the scan along it",
                    d.x(), d.y(), d.z()) +
            fmt::format("; best guess ({:.1f}, {:.1f}); give --initial-pose or --initial-marker",
                        top.pose.translation().x(), top.pose.translation().y()));
  }
  if (guess.kind != InitialGuess::Kind::Pose && out.runner_up > out.score - s.min_margin)
    throw core::Error(mapName, "initial alignment",
                      fmt::format("the start is ambiguous: ({:.1f}, {:.1f}) matches {:.1f} % of the scan",
                                  out.pose.translation().x(), out.pose.translation().y(), 100 * out.score) +
                          fmt::format(" and ({:.1f}, {:.1f}) {:.1f} %; give --initial-pose or --initial-marker",
                                      out.runner_up_position.x(), out.runner_up_position.y(), 100 * out.runner_up));
  // The start found from one scan (at a marker or a given pose), the registration the
  // corrections use places that scan from there (with knn planes, to the centimetres the cells
  // cannot give); refused, the start stays. Not the search's submap: 30 m of odometry held
  // rigid carry the odometry's drift, which centimetre planes do not fit better than the cells.
  if (guess.kind != InitialGuess::Kind::Search) {
    const RegistrationResult polish = registerScan(map, scan, out.pose, params.registration);
    if (polish.accepted) out.pose = polish.pose;
  }
  return out;
}

}  // namespace adit::correct
