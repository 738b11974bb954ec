#pragma once
// Parameters of `adit localize`: the particle filter (KLD-sampling, resampling, update
// gating, augmented MCL), the odometry motion model, the laser measurement model, the
// loading mode, delocalization detection and the global relocalizer. Defaults are the
// room-and-pillar paper's Table 3 where it gives one (its ROS AMCL setup) and nav2's
// otherwise; plain aggregates whose visit() lists every field once.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/params.hpp"

namespace adit::amcl {

struct FilterParams {
  int min_particles = 300;
  int max_particles = 10000;
  double kld_err = 0.05;  ///< epsilon: largest KL distance between sample and true posterior
  double kld_z = 0.99;    ///< probability 1 - delta that the error stays below kld_err
  /// How kld_z enters Fox's formula: "quantile" uses the upper standard normal quantile of
  /// kld_z (0.99 -> 2.326), as the paper derives it; "ros" plugs kld_z in as the quantile
  /// itself, as ROS / nav2 AMCL do (0.99 -> 0.99: fewer particles for the same settings).
  std::string kld_z_mode = "quantile";
  double bin_xy = 0.5;        ///< [m] KLD / cluster histogram bin
  double bin_yaw_deg = 10;    ///< [deg]
  double update_min_d = 0.2;  ///< [m] travel between filter updates
  double update_min_a = 0.2;  ///< [rad] rotation between filter updates
  int resample_interval = 1;  ///< resample every n-th update
  /// Resample only when the effective sample size falls below ess_threshold * N
  /// (selective resampling, Grisetti et al.); false: every resample_interval updates (ROS).
  bool selective_resampling = true;
  double ess_threshold = 0.5;
  /// Augmented MCL (0 and 0: off, as nav2's default). Random particles are only injected while
  /// the scan disagrees with the map or the covariance is high: in a mine of look-alike pillars,
  /// injecting while tracking well seeds plausible wrong places.
  double recovery_alpha_slow = 0.001;
  double recovery_alpha_fast = 0.1;
  double max_random_share = 0.2;   ///< cap on the share of particles augmented MCL replaces per resampling
  std::string initial_pose;        ///< "x,y,yaw_deg" in the map frame; empty: global localization
  double initial_std_xy = 0.25;    ///< [m] spread of the initial particles
  double initial_std_yaw_deg = 5;  ///< [deg]

  template <class V>
  void visit(V& v) {
    v.field("min_particles", min_particles, {"", "fewest particles", 10, 1000000});
    v.field("max_particles", max_particles, {"", "most particles", 10, 1000000});
    v.field("kld_err", kld_err, {"", "KLD-sampling error bound", 0.001, 1});
    v.field("kld_z", kld_z, {"", "KLD-sampling confidence (1 - delta)", 0.5, 0.99999});
    v.field("kld_z_mode", kld_z_mode,
            {"", "kld_z as probability (quantile) or as ROS uses it", -1e300, 1e300, "quantile|ros"});
    v.field("bin_xy", bin_xy, {"m", "KLD / cluster bin size", 0.01, 10});
    v.field("bin_yaw_deg", bin_yaw_deg, {"deg", "KLD / cluster bin angle", 0.1, 180});
    v.field("update_min_d", update_min_d, {"m", "travel between filter updates", 0, 10});
    v.field("update_min_a", update_min_a, {"rad", "rotation between filter updates", 0, 6.3});
    v.field("resample_interval", resample_interval, {"", "resample every n-th update", 1, 1000});
    v.field("selective_resampling", selective_resampling, {"", "resample only on a low effective sample size"});
    v.field("ess_threshold", ess_threshold, {"", "share of N the effective sample size must stay above", 0, 1});
    v.field("recovery_alpha_slow", recovery_alpha_slow, {"", "augmented MCL slow average rate (0: off)", 0, 1});
    v.field("recovery_alpha_fast", recovery_alpha_fast, {"", "augmented MCL fast average rate (0: off)", 0, 1});
    v.field("max_random_share", max_random_share, {"", "most particles augmented MCL replaces at once", 0, 1});
    v.field("initial_pose", initial_pose, {"m, m, deg", "x,y,yaw of the start (empty: global localization)"});
    v.field("initial_std_xy", initial_std_xy, {"m", "initial position spread (1 sigma)", 0, 100});
    v.field("initial_std_yaw_deg", initial_std_yaw_deg, {"deg", "initial heading spread (1 sigma)", 0, 180});
  }
};

struct MotionParams {
  std::string model = "diff";  ///< diff (nav2's corrected differential) | omni
  std::string odom_topic;      ///< empty: the first nav_msgs/Odometry topic that is not ground truth
  double alpha1 = 0.08;        ///< rotation noise from rotation
  double alpha2 = 0.05;        ///< rotation noise from translation
  double alpha3 = 0.05;        ///< translation noise from translation
  double alpha4 = 0.08;        ///< translation noise from rotation
  double alpha5 = 0.05;        ///< strafe noise from translation (omni)
  double max_gap = 0.5;        ///< [s] odometry gap that is counted and widens the noise
  double gap_noise_gain = 4;   ///< the alphas are multiplied by this across a gap

  template <class V>
  void visit(V& v) {
    v.field("model", model, {"", "odometry motion model", -1e300, 1e300, "diff|omni"});
    v.field("odom_topic", odom_topic, {"", "nav_msgs/Odometry topic (empty: find by type)"});
    v.field("alpha1", alpha1, {"", "rotation noise from rotation", 0, 10});
    v.field("alpha2", alpha2, {"", "rotation noise from translation", 0, 10});
    v.field("alpha3", alpha3, {"", "translation noise from translation", 0, 10});
    v.field("alpha4", alpha4, {"", "translation noise from rotation", 0, 10});
    v.field("alpha5", alpha5, {"", "strafe noise from translation (omni)", 0, 10});
    v.field("max_gap", max_gap, {"s", "odometry gap that widens the noise", 0.01, 60});
    v.field("gap_noise_gain", gap_noise_gain, {"", "noise gain across an odometry gap", 1, 100});
  }
};

struct LaserParams {
  std::string model = "likelihood_field";  ///< likelihood_field | beam
  std::string laser_topics;                ///< comma-separated (empty: every LaserScan topic)
  double max_range = 35;                   ///< [m] laser_max_range; farther returns are not used
  int max_beams = 360;                     ///< per laser and update, chosen among the valid beams
  double z_hit = 0.95;
  double z_short = 0.1;
  double z_max = 0.05;
  double z_rand = 0.1;
  double sigma_hit = 0.1;  ///< [m]
  double lambda_short = 0.05;
  double max_occ_dist = 2.0;  ///< [m] the likelihood field's distance is cut off here
  /// How the beams of an update combine: "cubic_sum" is nav2's p = 1 + sum(pz^3), broad and
  /// robust; "log_product" is the product of the beams' pz raised to beam_weight (beams are
  /// not independent: beam_weight ~ 1 / beams per independent observation), which is much
  /// more peaked and so more precise.
  std::string combination = "log_product";
  double beam_weight = 0.05;
  double sync_window = 0.1;  ///< [s] scans of other lasers this close to the update join it

  template <class V>
  void visit(V& v) {
    v.field("model", model, {"", "measurement model", -1e300, 1e300, "likelihood_field|beam"});
    v.field("laser_topics", laser_topics, {"", "comma-separated LaserScan topics (empty: all)"});
    v.field("max_range", max_range, {"m", "laser_max_range", 0.5, 500});
    v.field("max_beams", max_beams, {"", "beams per laser and update", 2, 100000});
    v.field("z_hit", z_hit, {"", "weight of the hit component", 0, 1});
    v.field("z_short", z_short, {"", "weight of the short component (beam model)", 0, 1});
    v.field("z_max", z_max, {"", "weight of the max-range component (beam model)", 0, 1});
    v.field("z_rand", z_rand, {"", "weight of the random component", 0, 1});
    v.field("sigma_hit", sigma_hit, {"m", "hit noise (1 sigma)", 0.001, 5});
    v.field("lambda_short", lambda_short, {"1/m", "short-reading decay (beam model)", 0, 10});
    v.field("max_occ_dist", max_occ_dist, {"m", "likelihood field cut-off distance", 0.05, 20});
    v.field("combination", combination, {"", "how beam likelihoods combine", -1e300, 1e300, "cubic_sum|log_product"});
    v.field("beam_weight", beam_weight, {"", "exponent of each beam's pz (log_product)", 1e-4, 1});
    v.field("sync_window", sync_window, {"s", "scans this close join one update", 0, 1});
  }
};

/// The 2D beams through the body's roll and pitch from the IMU (engine/amcl/tilt_filter.hpp).
/// auto: when the log has an IMU on the vehicle; none: every beam flat in the body's plane,
/// as ROS AMCL and the LHD paper take them (the right choice on a map made flattened).
struct TiltParams {
  std::string mode = "auto";         ///< auto | imu | none
  std::string imu_topic;             ///< sensor_msgs/Imu topic (empty: the log's only one)
  double time_constant = 2.0;        ///< [s] how fast gravity corrects the gyro (1 / Mahony's kP)
  double bias_time_constant = 40.0;  ///< [s] of the gyro bias estimate (kI = kP / this)
  double accel_gate = 0.1;           ///< share of g by which the corrected specific force may differ from g

  template <class V>
  void visit(V& v) {
    v.field("mode", mode, {"", "beams through the IMU's roll and pitch", -1e300, 1e300, "auto|imu|none"});
    v.field("imu_topic", imu_topic, {"", "Imu topic (empty: find by type)"});
    v.field("time_constant", time_constant, {"s", "accelerometer correction time constant", 0.05, 1000});
    v.field("bias_time_constant", bias_time_constant, {"s", "gyro bias estimate time constant", 1, 1e6});
    v.field("accel_gate", accel_gate, {"", "specific force farther from g than this share is not used", 0.01, 1});
  }
};

struct LoadingParams {
  std::string mode_topic = "/vehicle_mode";  ///< std_msgs/String; absent topic: never loading
  std::string loading_mode = "loading";      ///< the mode's value while the bucket loads
  double loading_alpha3 = 0.09;              ///< alpha3 while loading (wheel slip)
  /// Beyond the paper: while loading, the travel the wheels report may be up to this share too
  /// much (slip only ever adds wheel travel); 0 keeps the paper's alpha3-only model.
  double max_slip = 0.8;
  double reinit_std_xy = 1.0;      ///< [m] spread of the re-initialisation after loading
  double reinit_std_yaw_deg = 10;  ///< [deg]

  template <class V>
  void visit(V& v) {
    v.field("mode_topic", mode_topic, {"", "vehicle mode topic (std_msgs/String)"});
    v.field("loading_mode", loading_mode, {"", "mode value while loading"});
    v.field("loading_alpha3", loading_alpha3, {"", "alpha3 while loading", 0, 10});
    v.field("max_slip", max_slip, {"", "largest share of wheel travel lost to slip while loading", 0, 1});
    v.field("reinit_std_xy", reinit_std_xy, {"m", "re-initialisation spread after loading", 0, 100});
    v.field("reinit_std_yaw_deg", reinit_std_yaw_deg, {"deg", "re-initialisation heading spread", 0, 180});
  }
};

struct MonitorParams {
  double max_std_xy = 0.5;        ///< [m] position standard deviation above which the pose is uncertain
  double max_std_yaw_deg = 10;    ///< [deg]
  double near_wall = 0.2;         ///< [m] a beam agrees when it ends this close to an occupied cell
  double min_agreement = 0.6;     ///< share of agreeing beams below which the scan disagrees
  double verify_wall = 0.1;       ///< [m] stricter distance with which candidate poses are compared
  double keep_share = 0.2;        ///< share of particles left at the old estimate when re-seeding
  double max_through = 0.15;      ///< share of beams through mapped walls above which the pose may be lost
  double lost_after = 1.0;        ///< [s] of disagreement (or uncertainty) before "lost" is checked
  double better_by = 0.25;        ///< a relocalized pose must agree this much better to count as "lost"
  double relocalize_every = 2.0;  ///< [s] between global searches while lost
  /// [s] after a global seed (start-up or relocalization) a disagreeing scan always triggers a
  /// new search (twice as often, and a candidate needs only 40 % of better_by): in look-alike
  /// corridors the first seed may have picked the wrong twin.
  double verify_window = 15.0;
  double verify_agreement = 0.8;  ///< share of agreeing beams expected inside the verify window

  template <class V>
  void visit(V& v) {
    v.field("max_std_xy", max_std_xy, {"m", "position std of a delocalization", 0.01, 100});
    v.field("max_std_yaw_deg", max_std_yaw_deg, {"deg", "heading std of a delocalization", 0.1, 180});
    v.field("near_wall", near_wall, {"m", "distance of an agreeing beam to a wall", 0.01, 5});
    v.field("min_agreement", min_agreement, {"", "share of agreeing beams", 0, 1});
    v.field("verify_wall", verify_wall, {"m", "distance of an agreeing beam when comparing poses", 0.01, 5});
    v.field("keep_share", keep_share, {"", "particles kept at the old estimate when re-seeding", 0, 0.9});
    v.field("max_through", max_through, {"", "share of beams crossing mapped walls of a lost pose", 0, 1});
    v.field("lost_after", lost_after, {"s", "disagreement time before checking for lost", 0, 60});
    v.field("better_by", better_by, {"", "agreement gain of a relocalized pose", 0, 1});
    v.field("verify_window", verify_window,
            {"s", "time after a global seed in which any disagreement re-searches", 0, 3600});
    v.field("verify_agreement", verify_agreement, {"", "agreeing share expected after a global seed", 0, 1});
    v.field("relocalize_every", relocalize_every, {"s", "time between global searches while lost", 0.1, 600});
  }
};

struct RelocalizerParams {
  bool enabled = true;
  double resolution = 0.1;        ///< [m] of the search grid (the map is pooled to it)
  double angular_step_deg = 1;    ///< [deg]
  int levels = 7;                 ///< branch-and-bound levels (2^(levels-1) cells at the root)
  int max_points = 120;           ///< scan points used in the global search
  double max_point_range = 25;    ///< [m]
  int candidates = 8;             ///< distinct candidate poses kept
  double min_score = 0.45;        ///< a candidate's mean likelihood must reach this
  double candidate_std_xy = 0.2;  ///< [m] particles around each candidate
  double candidate_std_yaw_deg = 2;

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, {"", "automatic global relocalization"});
    v.field("resolution", resolution, {"m", "search grid resolution", 0.02, 1});
    v.field("angular_step_deg", angular_step_deg, {"deg", "heading step", 0.1, 30});
    v.field("levels", levels, {"", "branch-and-bound levels", 1, 12});
    v.field("max_points", max_points, {"", "scan points in the search", 10, 5000});
    v.field("max_point_range", max_point_range, {"m", "farthest scan point used", 1, 200});
    v.field("candidates", candidates, {"", "distinct candidate poses", 1, 100});
    v.field("min_score", min_score, {"", "lowest candidate score (0..1)", 0, 1});
    v.field("candidate_std_xy", candidate_std_xy, {"m", "particle spread around a candidate", 0, 10});
    v.field("candidate_std_yaw_deg", candidate_std_yaw_deg, {"deg", "heading spread around a candidate", 0, 180});
  }
};

struct StatsParams {
  std::vector<double> footprint = {-2.2, 1.9, 1.35};  ///< body x_min, x_max, half width [m] for wall clearance
  double clearance_threshold = 0.6;                   ///< [m] the paper's reported share is of time above this

  template <class V>
  void visit(V& v) {
    v.field("footprint", footprint, {"m", "x_min, x_max, half width of the body (wall clearance)"});
    v.field("clearance_threshold", clearance_threshold, {"m", "wall clearance whose share of time is reported", 0, 10});
  }
};

/// What a localize run records for the studio's replay (engine/amcl/replay_record.hpp).
struct ReplayParams {
  double rate_hz = 2;         ///< frames per second of log (0: no replay recorded)
  int max_particles = 300;    ///< particles kept per frame, chosen evenly over the set
  int max_scan_points = 360;  ///< scan points kept per frame, chosen evenly

  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, {"Hz", "particle and scan frames recorded for the studio's replay (0: none)", 0, 50});
    v.field("max_particles", max_particles, {"", "particles kept per replay frame", 1, 100000});
    v.field("max_scan_points", max_scan_points, {"", "scan points kept per replay frame", 0, 100000});
  }
};

struct AmclParams {
  int seed = 1;  ///< random seed of the particle filter (a run with the same seed is the same run)
  FilterParams filter;
  MotionParams motion;
  LaserParams laser;
  TiltParams tilt;
  LoadingParams loading;
  MonitorParams monitor;
  RelocalizerParams relocalizer;
  StatsParams stats;
  ReplayParams replay;

  template <class V>
  void visit(V& v) {
    v.field("seed", seed, {"", "random seed of the particle filter", 0, 2147483647});
    visitGroup(v, "filter", filter, "particle filter");
    visitGroup(v, "motion", motion, "odometry motion model");
    visitGroup(v, "laser", laser, "laser measurement model");
    visitGroup(v, "tilt", tilt, "beams through the vehicle's roll and pitch (IMU)");
    visitGroup(v, "loading", loading, "loading mode");
    visitGroup(v, "monitor", monitor, "delocalization detection");
    visitGroup(v, "relocalizer", relocalizer, "global relocalization");
    visitGroup(v, "stats", stats, "statistics");
    visitGroup(v, "replay", replay, "replay recording (studio)");
  }
};

}  // namespace adit::amcl
