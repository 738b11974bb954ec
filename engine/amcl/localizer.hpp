#pragma once
// Monte Carlo localization of one vehicle on a 2D grid map (Thrun, Burgard, Fox; ROS
// AMCL): odometry moves the particles, the lasers' beams weigh them, KLD-sampling
// resamples them. Around that filter:
//   * update gating by travel (update_min_d / update_min_a); between updates the pose is
//     the last estimate carried along by odometry, so a pose comes out for every scan;
//   * loading mode: while the vehicle mode is "loading" alpha3 is loading_alpha3, and when
//     loading ends the filter is re-initialised around the estimate with a large spread,
//     so that the pull-back converges (the room-and-pillar paper's procedure);
//   * delocalization detection: the covariance (the paper's test) and the share of beams
//     that end on walls. When either stays bad for lost_after, the global relocalizer looks
//     for a pose that explains the scan clearly better: found -> "delocalized" (lost) and
//     the filter re-seeds on it; not found -> "map_disagreement" (the map changed here,
//     or the covariance alone is high -> "uncertain"). Events carry time and reason;
//   * augmented MCL (w_slow / w_fast) random particles over free space, only while the pose is
//     suspected lost (random particles in a mine of look-alike pillars find plausible wrong places);
//   * global localization at start without an initial pose: seeded on the relocalizer's
//     candidates (or uniformly over free space if it finds none).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/beam_set.hpp"
#include "engine/amcl/global_relocalizer.hpp"
#include "engine/amcl/likelihood_field.hpp"
#include "engine/amcl/particle_set.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/core/stamp.hpp"

namespace adit::amcl {

struct LocalizerEvent {
  core::Stamp stamp;
  std::string kind;  ///< initialized | global_localization | delocalized | recovered | map_disagreement |
                     ///< uncertain | loading_start | loading_end | off_map
  std::string reason;
  core::Pose2 pose;  ///< the estimate at the event (after re-seeding for delocalized)
  double agreement = 0, std_xy = 0, std_yaw = 0;
};

/// What the filter says after a scan.
struct LocalizerStep {
  core::Stamp stamp;
  core::Pose2 pose;  ///< the body in the map frame
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::size_t particles = 0;
  bool updated = false;  ///< a filter update ran (else the pose was carried by odometry)
  double agreement = 0;  ///< share of beams on walls at the last update
  std::string state;     ///< localized | uncertain | lost | map_disagreement
};

struct LocalizerCounts {
  std::size_t updates = 0, resamples = 0, relocalizations = 0, random_particles = 0, gap_updates = 0;
};

class Localizer {
 public:
  Localizer(const core::GridMap& map, const AmclParams& p);

  /// Particles around a pose. Throws core::Error(map, "initial pose", ...) when the pose is
  /// not in free space.
  void initialize(const core::Pose2& pose, double stdXy, double stdYaw, core::Stamp t, const std::string& source);
  bool initialized() const { return initialized_; }
  /// Whether a step at this odometry pose would run a filter update (and so needs beams).
  bool wantsBeams(const core::Pose2& odom) const;
  /// A vehicle mode message (loading mode).
  void setMode(core::Stamp t, const std::string& mode);
  /// One scan (or the lasers' scans of one moment): `odom` is the body's odometry pose at t,
  /// `beams` the beams in the body frame at t. `acrossGap`: the odometry had a gap since the
  /// last step (the motion noise is widened).
  LocalizerStep step(core::Stamp t, const core::Pose2& odom, const BeamSet& beams, bool acrossGap);

  const std::vector<LocalizerEvent>& events() const { return events_; }
  const LocalizerCounts& counts() const { return counts_; }
  const LikelihoodField& field() const { return field_; }
  const ParticleSet& particles() const { return set_; }
  const GlobalRelocalizer& relocalizer();

 private:
  void seedAround(const std::vector<core::Pose2>& poses, double stdXy, double stdYaw, std::size_t n);
  void seedUniform(std::size_t n);
  core::Pose2 randomFreePose();
  void filterUpdate(core::Stamp t, const core::Pose2& odom, const BeamSet& beams, bool acrossGap);
  void monitor(core::Stamp t, const BeamSet& beams);
  bool tryRelocalize(core::Stamp t, const BeamSet& beams, const std::string& why, bool global);
  void emit(core::Stamp t, const std::string& kind, const std::string& reason);

  AmclParams p_;
  LikelihoodField field_;
  std::unique_ptr<GlobalRelocalizer> reloc_;
  ParticleSet set_;
  std::mt19937_64 rng_;
  double z_ = 2.326;

  bool initialized_ = false, loading_ = false, reinit_pending_ = false, force_update_ = true;
  core::Pose2 last_update_odom_, last_step_odom_;
  bool have_odom_ = false;
  PoseEstimate estimate_;     ///< at last_update_odom_
  core::Pose2 carried_pose_;  ///< estimate carried to the last step
  double agreement_ = 1;
  double w_slow_ = 0, w_fast_ = 0;
  int updates_since_resample_ = 0;
  std::string state_ = "localized";
  std::optional<core::Stamp> bad_since_, lost_since_;
  bool suspect_lost_ = false;  ///< bad long enough and beams cross mapped walls: augmented MCL may inject
  std::optional<core::Stamp> last_search_;
  std::optional<core::Stamp> seeded_at_;  ///< last global seed (start-up or relocalization)
  bool seed_was_global_ = false;          ///< that seed came from global localization at start-up
  bool map_event_sent_ = false, uncertain_event_sent_ = false;
  int off_map_checks_ = 0;
  double off_map_sum_ = 0;
  std::vector<LocalizerEvent> events_;
  LocalizerCounts counts_;
};

}  // namespace adit::amcl
