#pragma once
// A localize run read back for the studio's replay: the filter's state at every scan
// (covariance.csv), its events (events.json), the particle and scan frames (replay.bin), the
// map it ran on and the ground truth when there is one. at(t) is the replay at a time since
// the first scan: the last state and frame at or before t, the truth interpolated at t.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/amcl/replay_record.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/report/run_series.hpp"

namespace adit::report {

struct ReplayRow {
  double t = 0;  ///< since the first scan [s]
  core::Pose2 pose;
  Eigen::Matrix2d cov_xy = Eigen::Matrix2d::Zero();  ///< [m^2]
  double std_yaw_deg = 0;
  std::size_t particles = 0;
  std::string state;  ///< localized | uncertain | lost | map_disagreement
};

/// A 2D covariance as the ellipse that holds `probability` of the mass: semi-axes [m] and the
/// major axis' direction [rad].
struct Ellipse {
  double major = 0, minor = 0, angle = 0;
};
Ellipse covarianceEllipse(const Eigen::Matrix2d& cov, double probability = 0.95);

class LocalizationReplay {
 public:
  /// `map` and `truth` override the paths localize.json names (a project knows its files
  /// where they are now); "" takes localize.json's. Throws core::Error naming the file that
  /// cannot be read; a run without replay.bin (replay.rate_hz 0, or an older run) has no frames.
  static LocalizationReplay load(const std::string& folder, const std::string& map = "", const std::string& truth = "");

  struct At {
    const ReplayRow* row = nullptr;                        ///< the filter's state (nullptr before the first scan)
    const amcl::ReplayFrame* frame = nullptr;              ///< the last particle frame (nullptr: none yet)
    std::optional<core::Pose2> truth;                      ///< when the truth covers t
    std::vector<const LocalizationSeries::Event*> events;  ///< events at or before t, newest last
  };
  At at(double t) const;

  double duration() const { return rows_.empty() ? 0 : rows_.back().t; }
  const std::vector<ReplayRow>& rows() const { return rows_; }
  const std::vector<amcl::ReplayFrame>& frames() const { return frames_; }
  const std::vector<LocalizationSeries::Event>& events() const { return events_; }
  /// A frame's time since the first scan [s].
  double frameTime(const amcl::ReplayFrame& f) const;
  const std::string& mapPath() const { return map_; }
  const std::string& truthPath() const { return truth_path_; }
  const core::Trajectory& truth() const { return truth_; }
  /// Why there is no truth or no frames ("" when both are there).
  const std::string& note() const { return note_; }

 private:
  std::vector<ReplayRow> rows_;
  std::vector<amcl::ReplayFrame> frames_;
  std::vector<LocalizationSeries::Event> events_;
  core::Trajectory truth_;
  core::Stamp first_;
  std::string map_, truth_path_, note_;
};

}  // namespace adit::report
