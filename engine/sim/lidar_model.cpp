#include "engine/sim/lidar_model.hpp"

#include <cmath>
#include <limits>

#include "engine/core/angles.hpp"
#include "engine/sim/noise.hpp"

namespace adit::sim {
namespace {

float albedo(Material m) {
  switch (m) {
    case Material::Rock: return 0.55f;
    case Material::Floor: return 0.45f;
    case Material::Steel: return 0.9f;
    case Material::Cable: return 0.25f;
    case Material::Pipe: return 0.75f;
    case Material::Muck: return 0.35f;
  }
  return 0.5f;
}

// A return's intensity: reflectivity, incidence and range falloff, in a driver-like 0..~255 scale.
float intensityOf(const RayHit& h, const Eigen::Vector3f& dir) {
  const float cosine = std::abs(h.normal.dot(dir));
  return 255.f * albedo(h.material) * (0.2f + 0.8f * cosine) / (1.f + 0.002f * h.range * h.range);
}

}  // namespace

core::Pose3 mountPose(const std::vector<double>& m) {
  if (m.size() != 6) throw std::invalid_argument("a mount needs 6 numbers: x y z roll pitch yaw");
  return core::makePose3(m[0], m[1], m[2], m[3] * core::kRadPerDeg, m[4] * core::kRadPerDeg, m[5] * core::kRadPerDeg);
}

LidarSimulator::LidarSimulator(const Lidar3DSpec& spec, const RayCaster& rays, std::uint64_t seed)
    : spec_(spec), rays_(rays), seed_(seed), mount_(mountPose(spec.mount)) {
  if (spec_.pattern == "spinning") {
    // Row-major by ring (ring 0 = highest), then column, as the Ouster driver lays out its cloud.
    const double sweep = 1.0 / spec_.rate_hz;
    for (int r = 0; r < spec_.rings; ++r) {
      const double t = spec_.rings == 1 ? 0.0 : static_cast<double>(r) / (spec_.rings - 1);
      const double el = (spec_.vfov_max_deg + t * (spec_.vfov_min_deg - spec_.vfov_max_deg)) * core::kRadPerDeg;
      for (int c = 0; c < spec_.columns; ++c) {
        const double az = -2.0 * M_PI * c / spec_.columns;  // clockwise seen from above
        directions_.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)),
                                 static_cast<float>(std::cos(el) * std::sin(az)), static_cast<float>(std::sin(el)));
        offsets_.push_back(static_cast<float>(sweep * c / spec_.columns));
        rings_.push_back(static_cast<std::uint16_t>(r));
      }
    }
  }
}

core::LidarScan LidarSimulator::scan(const MotionTrack& body, core::Stamp start, std::uint64_t scanIndex) const {
  const bool spinning = spec_.pattern == "spinning";
  const double sweep = 1.0 / spec_.rate_hz;
  std::vector<Eigen::Vector3f> dirs = directions_;
  std::vector<float> offsets = offsets_;
  std::vector<std::uint16_t> rings = rings_;
  if (!spinning) {
    // Two counter-rotating prisms (Livox Mid-40 speeds); time runs on across scans,
    // so the pattern never repeats.
    const auto n = static_cast<std::size_t>(spec_.rosette_points_per_second * sweep);
    const double w1 = 7294.0 / 60.0 * 2 * M_PI, w2 = -4664.0 / 60.0 * 2 * M_PI;
    const double half = 0.5 * spec_.rosette_fov_deg * core::kRadPerDeg;
    dirs.resize(n);
    offsets.resize(n);
    rings.assign(n, 0);
    for (std::size_t j = 0; j < n; ++j) {
      const double local = static_cast<double>(j) / spec_.rosette_points_per_second;
      const double t = static_cast<double>(scanIndex) * sweep + local;
      const double ax = 0.5 * half * (std::cos(w1 * t) + std::cos(w2 * t));
      const double ay = 0.5 * half * (std::sin(w1 * t) + std::sin(w2 * t));
      const double defl = std::hypot(ax, ay), phi = std::atan2(ay, ax);
      dirs[j] = Eigen::Vector3f(static_cast<float>(std::cos(defl)), static_cast<float>(std::sin(defl) * std::cos(phi)),
                                static_cast<float>(std::sin(defl) * std::sin(phi)));
      offsets[j] = static_cast<float>(local);
    }
  }

  // One sensor pose per distinct firing time (a column fires all its rings at once).
  const std::size_t n = dirs.size();
  std::vector<Eigen::Vector3f> origins(n), worldDirs(n);
  core::Pose3 pose = body.poseAt(start) * mount_;
  float poseTime = -1.f;
  for (std::size_t i = 0; i < n; ++i) {
    if (offsets[i] != poseTime) {
      poseTime = offsets[i];
      pose = body.poseAt(start + core::Duration::fromSeconds(poseTime)) * mount_;
    }
    origins[i] = pose.translation().cast<float>();
    worldDirs[i] = (pose.linear() * dirs[i].cast<double>()).cast<float>();
  }
  std::vector<RayHit> hits;
  rays_.castMany(origins, worldDirs, static_cast<float>(spec_.min_range), static_cast<float>(spec_.max_range), hits);

  core::LidarScan scan;
  scan.stamp = start;
  scan.frame_id = spec_.frame_id;
  scan.layout = spec_.layout == "velodyne"    ? core::LidarLayout::Velodyne
                : spec_.layout == "timestamp" ? core::LidarLayout::TimestampF64
                                              : core::LidarLayout::Ouster;
  if (spinning) {
    scan.height = static_cast<std::uint32_t>(spec_.rings);
    scan.width = static_cast<std::uint32_t>(spec_.columns);
  }
  scan.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t h = hash3(seed_, scanIndex, i);
    const bool lost = !hits[i].hit || uniform01(h) < spec_.dropout;
    if (lost && !spinning) continue;  // unorganised clouds only carry returns
    core::LidarPoint p;
    p.time_offset = offsets[i];
    p.ring = rings[i];
    if (!lost) {
      const double r = hits[i].range + spec_.range_noise * gaussian(mix64(h));
      p.position = dirs[i] * static_cast<float>(std::max(r, spec_.min_range));
      p.intensity = intensityOf(hits[i], worldDirs[i]);
    }  // an organised cloud keeps a lost return as (0, 0, 0), as the Ouster driver does
    scan.points.push_back(p);
  }
  return scan;
}

Laser2DSimulator::Laser2DSimulator(const Lidar2DSpec& spec, const RayCaster& rays, std::uint64_t seed,
                                   std::vector<SectorOccluder> occluders)
    : spec_(spec),
      rays_(rays),
      seed_(seed),
      mount_(mountPose(spec.mount)),
      beams_(static_cast<int>(std::lround(spec.fov_deg / spec.step_deg)) + 1),
      occluders_(std::move(occluders)) {}

core::LaserScan2D Laser2DSimulator::scan(const MotionTrack& body, core::Stamp start, std::uint64_t scanIndex) const {
  core::LaserScan2D s;
  s.stamp = start;
  s.frame_id = spec_.frame_id;
  s.angle_min = static_cast<float>(-0.5 * spec_.fov_deg * core::kRadPerDeg);
  s.angle_increment = static_cast<float>(spec_.step_deg * core::kRadPerDeg);
  s.angle_max = s.angle_min + static_cast<float>(beams_ - 1) * s.angle_increment;
  s.scan_time = static_cast<float>(1.0 / spec_.rate_hz);
  // A rotating mirror: a full turn per scan, of which the field of view is a part.
  s.time_increment = static_cast<float>(spec_.step_deg / 360.0 / spec_.rate_hz);
  s.range_min = static_cast<float>(spec_.min_range);
  s.range_max = static_cast<float>(spec_.max_range);
  s.ranges.resize(static_cast<std::size_t>(beams_));
  s.intensities.resize(static_cast<std::size_t>(beams_));
  for (int i = 0; i < beams_; ++i) {
    const core::Stamp t = start + core::Duration::fromSeconds(static_cast<double>(i) * s.time_increment);
    const core::Pose3 pose = body.poseAt(t) * mount_;
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    const Eigen::Vector3d dir = pose.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    RayHit hit;
    for (const auto& o : occluders_)
      if (t >= o.from && t < o.to && a >= o.angle_min && a <= o.angle_max) {
        hit.hit = true;
        hit.range = static_cast<float>(o.range);
        hit.normal = -dir.cast<float>();  // faces the sensor
        hit.material = Material::Muck;
      }
    if (!hit.hit)
      hit = rays_.cast(pose.translation().cast<float>(), dir.cast<float>(), static_cast<float>(spec_.min_range),
                       static_cast<float>(spec_.max_range));
    const std::uint64_t h = hash3(seed_, scanIndex, static_cast<std::uint64_t>(i));
    float range = std::numeric_limits<float>::infinity();  // REP 117: nothing within range
    float intensity = 0.f;
    if (hit.hit) {
      range = static_cast<float>(std::max<double>(hit.range + spec_.range_noise * gaussian(mix64(h)), spec_.min_range));
      intensity = intensityOf(hit, dir.cast<float>());
    }
    if (uniform01(h) < spec_.dropout) range = std::numeric_limits<float>::quiet_NaN();  // REP 117: erroneous
    s.ranges[static_cast<std::size_t>(i)] = range;
    s.intensities[static_cast<std::size_t>(i)] = intensity;
  }
  return s;
}

}  // namespace adit::sim
