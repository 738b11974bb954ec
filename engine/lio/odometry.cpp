#include "engine/lio/odometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/angles.hpp"
#include "engine/lio/imu_propagation.hpp"

namespace adit::lio {
namespace {

core::Pose3 poseOf(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  core::Pose3 T = core::Pose3::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

// registerTo's prior: loose enough for the points to decide, tight enough to keep a weak
// direction's answer near the guess.
constexpr double kRegistrationAttitudeSigmaDeg = 1.0;
constexpr double kRegistrationPositionSigma = 0.3;  // [m]
constexpr int kRegistrationIterations = 30;
constexpr double kRegistrationConvergence = 1e-7;  // [rad or m]

// Rotation that turns the measured specific force (gravity "up" at rest) into +z.
constexpr double kNominalGravity = 9.81;  ///< [m/s^2] standard gravity, rounded as the simulator's

Eigen::Matrix3d levelling(const Eigen::Vector3d& meanAcc) {
  return Eigen::Quaterniond::FromTwoVectors(meanAcc.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

core::Stamp scanEndTime(const core::LidarScan& scan) {
  double maxOffset = 0;
  for (const auto& p : scan.points) maxOffset = std::max(maxOffset, static_cast<double>(p.time_offset));
  return scan.stamp + core::Duration::fromSeconds(maxOffset);
}

Odometry::Odometry(const OdometryParams& params, const core::Pose3& T_imu_lidar, const core::Pose3& T_imu_base)
    : params_(params),
      T_imu_lidar_(T_imu_lidar),
      T_imu_base_(T_imu_base),
      map_(params.map_voxel, params.map_point == "first"),
      planes_(params.plane_voxel, params.plane_max_points, params.plane_max_thickness) {}

void Odometry::addImu(const core::ImuSample& sample) {
  if (!imu_.empty() && !(imu_.back().stamp < sample.stamp)) {
    ++skipped_.imu_backwards;
    return;
  }
  imu_.push_back(sample);
}

std::optional<core::Stamp> Odometry::latestImu() const {
  if (imu_.empty()) return std::nullopt;
  return imu_.back().stamp;
}

void Odometry::trimImu() {
  // Keep a second of history before the state for propagation from it, and the start's first
  // seconds after the motion began until LogOdometry has revised them (attitudesBefore).
  const double history = 1.0 + std::max(params_.start_settle, params_.start_anchor);
  const core::Stamp keep = state_.stamp - core::Duration::fromSeconds(history);
  const auto it = std::lower_bound(imu_.begin(), imu_.end(), keep,
                                   [](const core::ImuSample& m, core::Stamp t) { return m.stamp < t; });
  if (it - imu_.begin() > 4000) imu_.erase(imu_.begin(), it);
}

std::vector<Eigen::Matrix3d> Odometry::attitudesBefore(const std::vector<core::Stamp>& stamps, core::Stamp at,
                                                       const Eigen::Matrix3d& R,
                                                       const Eigen::Vector3d& gyroBias) const {
  std::vector<Eigen::Matrix3d> out;
  if (stamps.empty() || imu_.empty()) return out;
  // The rotation from stamps.front() on, by the filter's own propagation.
  LioState s;
  s.stamp = stamps.front();
  s.bg = gyroBias;
  std::vector<MotionSample> motion;
  propagate(s, imu_, at, params_, stamps.front(), motion);
  const Eigen::Matrix3d firstInWorld = R * s.R.transpose();
  Eigen::Matrix3d Ri;
  Eigen::Vector3d unusedPosition;
  for (const core::Stamp& t : stamps) {
    poseAt(motion, (t - stamps.front()).seconds(), Ri, unusedPosition);
    out.push_back(firstInWorld * Ri);
  }
  return out;
}

core::Pose3 Odometry::registerTo(const VoxelMap& map, const PlaneMap& planes,
                                 const std::vector<Eigen::Vector3d>& points, const core::Pose3& guess,
                                 UpdateReport& report) const {
  LioState prior;
  prior.R = guess.linear();
  prior.p = guess.translation();
  prior.P = Matrix18::Identity() * 1e-12;  // velocity, biases and gravity do not enter
  const double attitude = core::deg2rad(kRegistrationAttitudeSigmaDeg);
  prior.P.block<3, 3>(0, 0).diagonal().setConstant(attitude * attitude);
  prior.P.block<3, 3>(3, 3).diagonal().setConstant(kRegistrationPositionSigma * kRegistrationPositionSigma);
  // Iterated to convergence: the filter's per-scan stop (odometry.convergence, 1e-3) would
  // leave a few hundredths of a degree, the size of what is being revised.
  OdometryParams converged = params_;
  converged.max_iterations = kRegistrationIterations;
  converged.convergence = kRegistrationConvergence;
  const LioState fitted =
      planeUpdate(prior, points, map, params_.planes == "voxel" ? &planes : nullptr, converged, report);
  return poseOf(fitted.R, fitted.p);
}

bool Odometry::initialise(core::Stamp scanEnd) {
  if (!params_.use_imu) {
    state_ = LioState{};
    state_.stamp = scanEnd;
    initialised_ = true;
    return true;
  }
  if (imu_.empty() || (scanEnd - imu_.front().stamp).seconds() < params_.init_time) return false;
  // The first init_time seconds: gravity direction and gyro bias when the vehicle stood still.
  Eigen::Vector3d acc = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  const core::Stamp until = imu_.front().stamp + core::Duration::fromSeconds(params_.init_time);
  for (const auto& m : imu_) {
    if (m.stamp > until) break;
    acc += m.linear_acceleration;
    gyro += m.angular_velocity;
    ++n;
  }
  acc /= static_cast<double>(n);
  gyro /= static_cast<double>(n);
  double accSpread = 0, gyroSpread = 0;
  for (std::size_t i = 0; i < n; ++i) {
    accSpread += (imu_[i].linear_acceleration - acc).squaredNorm();
    gyroSpread += (imu_[i].angular_velocity - gyro).squaredNorm();
  }
  accSpread = std::sqrt(accSpread / static_cast<double>(n));
  gyroSpread = std::sqrt(gyroSpread / static_cast<double>(n));
  // A vehicle that moves from the first sample (a drone already hovering or climbing, a log
  // cut mid-drive) has no static window: the mean acceleration then holds the motion's, the
  // mean rate the motion's rotation, and the velocity is not zero. Averaging it as if static
  // put a climb's 0.4 m/s into a velocity held at zero within 1 cm/s and a gravity 3 % too
  // strong within 0.003 m/s^2, and the filter diverged (issue 21). Moving: gravity takes its
  // nominal magnitude, the gyro bias starts at zero, and velocity, gyro bias and gravity start
  // loose for the LiDAR to settle.
  const bool still = accSpread < params_.static_accel_spread && gyroSpread < params_.static_gyro_spread &&
                     std::abs(acc.norm() - kNominalGravity) < params_.static_gravity_tolerance;
  static_start_ = still;
  state_ = LioState{};
  state_.stamp = until;
  state_.R = levelling(acc);
  state_.bg = still ? gyro : Eigen::Vector3d::Zero();
  state_.g = Eigen::Vector3d(0, 0, -(still ? acc.norm() : kNominalGravity));
  state_.P.setZero();
  // The first scan builds the map in this attitude: the map defines the frame, so a small
  // attitude uncertainty keeps early scans from tilting the frame by noise fitting.
  const double attitude = core::deg2rad(params_.initial_attitude_sigma_deg);
  state_.P.block<3, 3>(0, 0).diagonal().setConstant(attitude * attitude);
  state_.P.block<3, 3>(3, 3).diagonal().setConstant(1e-6);
  state_.P.block<3, 3>(6, 6).diagonal().setConstant(
      still ? 1e-4 : params_.moving_start_velocity_sigma * params_.moving_start_velocity_sigma);
  state_.P.block<3, 3>(9, 9).diagonal().setConstant(
      still ? 1e-6 : params_.moving_start_gyro_bias_sigma * params_.moving_start_gyro_bias_sigma);
  state_.P.block<3, 3>(12, 12).diagonal().setConstant(params_.initial_accel_bias_sigma *
                                                      params_.initial_accel_bias_sigma);
  const double gravitySigma = still ? params_.initial_gravity_sigma : params_.moving_start_gravity_sigma;
  state_.P.block<3, 3>(15, 15).diagonal().setConstant(gravitySigma * gravitySigma);
  // Propagate over the rest of the start window up to this scan (standing: it did not move).
  std::vector<MotionSample> unused;
  propagate(state_, imu_, scanEnd, params_, scanEnd, unused);
  if (still) state_.v.setZero();
  state_.p.setZero();
  initialised_ = true;
  return true;
}

std::vector<Eigen::Vector3d> Odometry::preprocess(const core::LidarScan& scan, std::vector<double>& times,
                                                  std::vector<Eigen::Vector3d>& mapPoints,
                                                  std::vector<double>& mapTimes) const {
  // Range filter and stride, then a voxel filter in the sensor frame (distortion within
  // a voxel is negligible), keeping each kept point's own time. The voxel planes get a
  // denser selection: their cells must hold enough distinct points to be planes from
  // the first scan on.
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> t;
  pts.reserve(scan.points.size() / static_cast<std::size_t>(params_.point_stride) + 1);
  const double lo2 = params_.min_range * params_.min_range, hi2 = params_.max_range * params_.max_range;
  for (std::size_t i = 0; i < scan.points.size(); i += static_cast<std::size_t>(params_.point_stride)) {
    const Eigen::Vector3d p = scan.points[i].position.cast<double>();
    const double r2 = p.squaredNorm();
    if (r2 < lo2 || r2 > hi2) continue;
    pts.push_back(p);
    t.push_back(scan.points[i].time_offset);
  }
  const auto select = [&](double voxel, std::vector<Eigen::Vector3d>& kept, std::vector<double>& keptTimes) {
    kept.clear();
    keptTimes.clear();
    for (std::size_t i : voxelDownsampleIndices(pts, voxel)) {
      kept.push_back(pts[i]);
      keptTimes.push_back(t[i]);
    }
  };
  std::vector<Eigen::Vector3d> kept;
  select(params_.scan_voxel, kept, times);
  mapPoints.clear();
  mapTimes.clear();
  if (params_.planes == "voxel") select(params_.plane_insert_voxel, mapPoints, mapTimes);
  return kept;
}

std::optional<ScanResult> Odometry::addScan(const core::LidarScan& scan) {
  const auto wallStart = std::chrono::steady_clock::now();
  const core::Stamp end = scanEndTime(scan);

  if (!initialised_ && !initialise(end)) {
    ++skipped_.before_init;
    return std::nullopt;
  }
  if (have_map_ && !(state_.stamp < end)) {
    ++skipped_.time_backwards;
    return std::nullopt;
  }
  std::vector<double> offsets, mapOffsets;
  std::vector<Eigen::Vector3d> mapRaw;
  std::vector<Eigen::Vector3d> raw = preprocess(scan, offsets, mapRaw, mapOffsets);
  if (static_cast<int>(raw.size()) < params_.min_points) {
    ++skipped_.too_few_points;
    return std::nullopt;
  }

  // Prediction, and deskewing of a LiDAR point to the IMU frame at the scan's end.
  LioState prior = state_;
  const double startRel = (scan.stamp - end).seconds();  // <= 0
  std::vector<MotionSample> motion;
  core::Pose3 delta = core::Pose3::Identity();  // LiDAR only: the predicted motion over the scan
  double dt = 0;
  if (params_.use_imu) {
    if (!imu_.empty() && (end - imu_.back().stamp).seconds() > 0.1) ++skipped_.imu_gaps;
    if (have_map_) propagate(prior, imu_, end, params_, end, motion);
    prior.stamp = end;
  } else {
    // Constant velocity: the last inter-scan motion, scaled to this scan's interval.
    const core::Pose3 last = poseOf(state_.R, state_.p);
    dt = (end - state_.stamp).seconds();
    if (have_prev_) {
      const double prevDt = std::max((state_.stamp - prev_stamp_).seconds(), 1e-3);
      const core::Pose3 rel = prev_pose_.inverse() * last;
      delta = core::interpolate(core::Pose3::Identity(), rel, dt / prevDt);
    }
    const core::Pose3 predicted = last * delta;
    prior.R = predicted.linear();
    prior.p = predicted.translation();
    prior.stamp = end;
    prior.P = Matrix18::Identity() * 1e-8;
    prior.P.block<3, 3>(0, 0).diagonal().setConstant(0.02 * 0.02);
    prior.P.block<3, 3>(3, 3).diagonal().setConstant(0.3 * 0.3);
  }
  const auto deskew = [&](const Eigen::Vector3d& raw, double offset) -> Eigen::Vector3d {
    const Eigen::Vector3d pI = T_imu_lidar_ * raw;
    if (params_.use_imu) {
      if (motion.empty()) return pI;
      Eigen::Matrix3d Ri;
      Eigen::Vector3d ti;
      poseAt(motion, startRel + offset, Ri, ti);
      return prior.R.transpose() * (Ri * pI + ti - prior.p);
    }
    // Pose at the point's time relative to the end, along the same constant velocity.
    const double f = dt > 0 ? (startRel + offset) / dt : 0.0;  // in [-1, 0]
    return core::interpolate(core::Pose3::Identity(), delta.inverse(), -f) * pI;
  };
  std::vector<Eigen::Vector3d> points(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) points[i] = deskew(raw[i], offsets[i]);

  const core::Pose3 before = poseOf(state_.R, state_.p);
  const core::Stamp beforeStamp = state_.stamp;
  const bool hadMap = have_map_;
  ScanResult result;
  result.stamp = end;
  result.raw_points = scan.points.size();
  result.used_points = points.size();
  const bool voxelPlanes = params_.planes == "voxel";
  if (!have_map_) {
    state_ = prior;
    result.first = true;
  } else {
    state_ = planeUpdate(prior, points, map_, voxelPlanes ? &planes_ : nullptr, params_, result.update);
  }
  if (!params_.use_imu && hadMap) {
    prev_pose_ = before;
    prev_stamp_ = beforeStamp;
    have_prev_ = true;
  }

  std::vector<Eigen::Vector3d> world(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) world[i] = state_.R * points[i] + state_.p;
  map_.insert(world);
  if (voxelPlanes) {
    for (std::size_t i = 0; i < mapRaw.size(); ++i) mapRaw[i] = state_.R * deskew(mapRaw[i], mapOffsets[i]) + state_.p;
    planes_.insert(mapRaw);
  }
  have_map_ = true;
  if (++scans_ % 20 == 0) {
    map_.removeFarFrom(state_.p, params_.local_map_radius);
    planes_.removeFarFrom(state_.p, params_.local_map_radius);
  }
  last_points_ = std::move(points);
  trimImu();

  result.imu_pose = poseOf(state_.R, state_.p);
  result.base_pose = result.imu_pose * T_imu_base_;
  result.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

}  // namespace adit::lio
