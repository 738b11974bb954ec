#include "engine/sim/simulator.hpp"

#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <unistd.h>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_writer.hpp"
#include "engine/sim/noise.hpp"
#include "engine/sim/ray_caster.hpp"
#include "engine/sim/simulation_products.hpp"
#include "engine/sim/simulation_streams.hpp"

namespace adit::sim {
namespace fs = std::filesystem;
namespace {

io::CloudFieldLayout layoutOf(const std::string& l) {
  if (l == "velodyne") return io::CloudFieldLayout::Velodyne;
  if (l == "timestamp") return io::CloudFieldLayout::TimestampF64;
  return io::CloudFieldLayout::Ouster;
}

io::BagCompression compressionOf(const std::string& c) {
  if (c == "none") return io::BagCompression::None;
  if (c == "bz2") return io::BagCompression::BZ2;
  return io::BagCompression::LZ4;
}

core::Duration secondsD(double s) { return core::Duration::fromSeconds(s); }

// Periodic messages at start + k * period while their receive time stays within `end`.
class Periodic : public Stream {
 public:
  Periodic(core::Stamp start, core::Stamp end, double period, double latency)
      : start_(start), end_(end), period_(period), latency_(latency) {}
  bool peek(core::Stamp& receive) const override {
    receive = stampOf(k_) + secondsD(latency_);
    return receive <= end_;
  }
  void emit(io::LogWriter& w) override {
    write(w, stampOf(k_), stampOf(k_) + secondsD(latency_), k_);
    ++k_;
  }
  std::size_t count() const { return k_; }

 protected:
  virtual void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t k) = 0;
  core::Stamp stampOf(std::size_t k) const { return start_ + secondsD(period_ * static_cast<double>(k)); }

 private:
  core::Stamp start_, end_;
  double period_, latency_;
  std::size_t k_ = 0;
};

class LidarStream : public Periodic {
 public:
  LidarStream(const Lidar3DSpec& spec, const LidarSimulator& sim, const MotionTrack& body, core::Stamp start,
              core::Stamp end)
      : Periodic(start, end - secondsD(1.0 / spec.rate_hz), 1.0 / spec.rate_hz, 1.0 / spec.rate_hz + 0.005),
        spec_(spec),
        sim_(sim),
        body_(body) {}
  std::size_t points = 0;

 private:
  void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t k) override {
    const core::LidarScan scan = sim_.scan(body_, stamp, k);
    points += scan.points.size();
    w.write(spec_.topic, receive, scan, layoutOf(spec_.layout));
  }
  const Lidar3DSpec& spec_;
  const LidarSimulator& sim_;
  const MotionTrack& body_;
};

class LaserStream : public Periodic {
 public:
  LaserStream(const Lidar2DSpec& spec, const Laser2DSimulator& sim, const MotionTrack& body, core::Stamp start,
              core::Stamp end)
      : Periodic(start, end - secondsD(1.0 / spec.rate_hz), 1.0 / spec.rate_hz, 1.0 / spec.rate_hz),
        spec_(spec),
        sim_(sim),
        body_(body) {}

 private:
  void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t k) override {
    w.write(spec_.topic, receive, sim_.scan(body_, stamp, k));
  }
  const Lidar2DSpec& spec_;
  const Laser2DSimulator& sim_;
  const MotionTrack& body_;
};

// Pre-computed messages (IMU, wheel odometry), each received `latency` after its stamp.
template <class Msg>
class Recorded : public Stream {
 public:
  Recorded(std::string topic, std::vector<Msg> msgs, double latency)
      : topic_(std::move(topic)), msgs_(std::move(msgs)), latency_(latency) {}
  bool peek(core::Stamp& receive) const override {
    if (i_ >= msgs_.size()) return false;
    receive = msgs_[i_].stamp + secondsD(latency_);
    return true;
  }
  void emit(io::LogWriter& w) override {
    w.write(topic_, msgs_[i_].stamp + secondsD(latency_), msgs_[i_]);
    ++i_;
  }

 private:
  std::string topic_;
  std::vector<Msg> msgs_;
  double latency_;
  std::size_t i_ = 0;
};

class GroundTruthStream : public Periodic {
 public:
  GroundTruthStream(std::string body, const MotionTrack& track, double rate)
      : Periodic(track.startTime(), track.endTime(), 1.0 / rate, 0.0), body_(std::move(body)), track_(track) {}

 private:
  void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t) override {
    core::OdometrySample s;
    s.stamp = stamp;
    s.frame_id = "world";
    s.child_frame_id = body_;
    s.pose = track_.poseAt(stamp);
    const Eigen::Vector3d v = s.pose.linear().transpose() * track_.velocityAt(stamp);
    s.twist << v, track_.angularVelocityAt(stamp);
    w.write("/ground_truth/" + body_, receive, s);
  }
  std::string body_;
  const MotionTrack& track_;
};

class JointStream : public Periodic {
 public:
  JointStream(const LhdMotion& m, double rate)
      : Periodic(m.front.startTime(), m.front.endTime(), 1.0 / rate, 0.0), m_(m) {}

 private:
  void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t) override {
    const double s = (stamp - m_.front.startTime()).seconds() / m_.front.dt();
    const std::size_t i = std::min(static_cast<std::size_t>(std::lround(s)), m_.articulation.size() - 1);
    const std::size_t j = std::min(i + 1, m_.articulation.size() - 1), h = i > 0 ? i - 1 : 0;
    bool jump = false;  // a teleport straightens the joint without motion
    for (std::size_t k = h + 1; k <= j; ++k) jump = jump || m_.front.jumpsAt(k);
    core::JointStateSample js;
    js.stamp = stamp;
    js.names = {"articulation_joint"};
    js.positions = {m_.articulation[i]};
    js.velocities = {j > h && !jump
                         ? (m_.articulation[j] - m_.articulation[h]) / (static_cast<double>(j - h) * m_.front.dt())
                         : 0.0};
    w.write("/joint_states", receive, js);
  }
  const LhdMotion& m_;
};

class ModeStream : public Periodic {
 public:
  ModeStream(const LhdMotion& m) : Periodic(m.front.startTime(), m.front.endTime(), 0.5, 0.0), m_(m) {}

 private:
  void write(io::LogWriter& w, core::Stamp stamp, core::Stamp receive, std::size_t) override {
    std::string mode = m_.modes.front().mode;
    for (const auto& c : m_.modes)
      if (c.stamp <= stamp) mode = c.mode;
    w.write("/vehicle_mode", receive, core::ModeSample{stamp, mode});
  }
  const LhdMotion& m_;
};

// The sectors of the front 2D LiDAR that a leg's full bucket hides, over the leg and its dwell.
std::vector<SectorOccluder> frontOccluders(const Scenario& s, const LhdMotion* lhd) {
  std::vector<SectorOccluder> out;
  if (!lhd) return out;
  const auto& legs = s.vehicle.mission.legs;
  for (std::size_t i = 0; i < legs.size() && i < lhd->legs.size(); ++i)
    if (legs[i].occlude_front.size() == 2)
      out.push_back({lhd->legs[i].from, lhd->legs[i].to, core::deg2rad(legs[i].occlude_front[0]),
                     core::deg2rad(legs[i].occlude_front[1]), legs[i].occluder_range});
  return out;
}

}  // namespace

SimulationSummary simulate(const Scenario& scenario, const std::string& outDir, core::Progress& progress) {
  const auto wallStart = std::chrono::steady_clock::now();
  if (fs::exists(outDir) && !(fs::is_directory(outDir) && fs::is_empty(outDir)))
    throw core::Error(outDir, "", "the output folder exists and is not empty; Adit does not overwrite results");

  // 1. Everything that can be wrong with the scenario fails here, before any output. The
  // stages' weights are their usual shares of the time.
  std::optional<core::Progress::Stage> stage(std::in_place, progress, 0.05, "building the world");
  progress.begin("building the world");
  std::unique_ptr<World> world;
  std::optional<LhdMotion> lhd;
  MotionTrack droneTrack;
  const core::Stamp t0 = core::Stamp::fromSeconds(scenario.output.start_time);
  const auto seed = static_cast<std::uint64_t>(scenario.seed);
  try {
    if (scenario.world.type == "room_and_pillar") {
      auto rp = std::make_unique<RoomAndPillarWorld>(scenario.world.room_and_pillar, seed, scenario.world.state,
                                                     scenario.source);
      const RoomAndPillarWorld* w = rp.get();
      world = std::move(rp);
      progress.setMessage("driving the mission");
      lhd = simulateLhd(
          scenario.vehicle.lhd, scenario.vehicle.mission, *world,
          [w](double x, double y) { return w->baseFloorHeight(x, y); }, t0, scenario.source);
    } else {
      auto rw = std::make_unique<CoalRoadwayWorld>(scenario.world.coal_roadway, seed);
      droneTrack = makeDroneFlight(*rw, scenario.vehicle.flight, t0, seed);
      world = std::move(rw);
    }
  } catch (const core::Error& e) {
    rethrowWithLine(e, scenario);
  } catch (const std::invalid_argument& e) {
    throw core::Error(scenario.source, "", e.what());
  }
  const MotionTrack& lidarBody = lhd ? lhd->front : droneTrack;
  const core::Stamp t1 = lidarBody.endTime();

  progress.setMessage("building the ray-casting index");
  const RayCaster rays(world->mesh());

  // 2. The log, written into a partial folder that is renamed into place at the end.
  const std::string partial = outDir + ".partial-" + std::to_string(::getpid());
  fs::remove_all(partial);
  fs::create_directories(partial);
  try {
    SimulationSummary summary;
    const SensorsSpec& sn = scenario.sensors;
    const LidarSimulator lidar(sn.lidar, rays, hashCombine(seed, 101));
    const Laser2DSimulator laserFront(sn.laser_front, rays, hashCombine(seed, 102),
                                      frontOccluders(scenario, lhd ? &*lhd : nullptr));
    const Laser2DSimulator laserRear(sn.laser_rear, rays, hashCombine(seed, 103));
    const bool lasers = lhd && sn.lasers_2d;

    std::vector<std::unique_ptr<Stream>> streams;
    LidarStream* lidarRaw = nullptr;
    if (sn.lidar_3d) {
      auto lidarStream = std::make_unique<LidarStream>(sn.lidar, lidar, lidarBody, t0, t1);
      lidarRaw = lidarStream.get();
      streams.push_back(std::move(lidarStream));
    }
    std::vector<LaserStream*> laserRaw;
    if (lasers) {
      for (const auto* p : {&laserFront, &laserRear}) {
        const Lidar2DSpec& spec = p == &laserFront ? sn.laser_front : sn.laser_rear;
        auto s = std::make_unique<LaserStream>(spec, *p, lhd->rear, t0, t1);
        laserRaw.push_back(s.get());
        streams.push_back(std::move(s));
      }
    }
    const MotionTrack& imuBody = lidarBody;  // the IMU sits on the LiDAR's body
    auto imu = simulateImu(sn.imu, imuBody, t0, t1, hashCombine(seed, 104));
    summary.imu_samples = imu.size();
    streams.push_back(std::make_unique<Recorded<core::ImuSample>>(sn.imu.topic, std::move(imu), 0.0005));
    if (lhd) {
      if (sn.wheel_odometry)
        streams.push_back(std::make_unique<Recorded<core::OdometrySample>>(
            sn.odometry.topic, simulateWheelOdometry(sn.odometry, *lhd, hashCombine(seed, 105)), 0.001));
      streams.push_back(std::make_unique<JointStream>(*lhd, 20.0));
      streams.push_back(std::make_unique<ModeStream>(*lhd));
      streams.push_back(
          std::make_unique<GroundTruthStream>("front_body", lhd->front, scenario.output.ground_truth_rate));
      streams.push_back(std::make_unique<GroundTruthStream>("rear_body", lhd->rear, scenario.output.ground_truth_rate));
    } else {
      streams.push_back(
          std::make_unique<GroundTruthStream>("base_link", droneTrack, scenario.output.ground_truth_rate));
    }

    // Progress counts the scans of the first range sensor: the 3D LiDAR, else the front 2D LiDAR.
    const Stream* pace = lidarRaw           ? static_cast<const Stream*>(lidarRaw)
                         : laserRaw.empty() ? nullptr
                                            : laserRaw.front();
    const double paceRate = lidarRaw ? sn.lidar.rate_hz : sn.laser_front.rate_hz;
    const std::size_t scans = static_cast<std::size_t>(std::floor((t1 - t0).seconds() * paceRate));
    stage.emplace(progress, 0.70, "simulating sensors");
    progress.begin("simulating sensors", pace ? static_cast<std::int64_t>(scans) : 0, "scans");
    io::LogWriter bag(partial + "/log.bag", compressionOf(scenario.output.compression));
    bag.write("/tf_static", t0, staticTransforms(scenario, lhd ? &*lhd : nullptr, t0));
    mergeStreams(streams, bag, [&](const Stream& s) {
      if (&s == pace) {
        progress.advance();
        progress.throwIfCancelled();
      }
    });
    bag.close();
    summary.lidar_scans = lidarRaw ? lidarRaw->count() : 0;
    for (const auto* l : laserRaw) summary.laser_scans += l->count();

    // 3. Ground truth products.
    stage.emplace(progress, 0.25, "writing ground truth");
    progress.begin("writing ground truth");
    TruthInputs truth{scenario, *world, rays, lhd ? &*lhd : nullptr, lhd ? nullptr : &droneTrack};
    writeGroundTruth(truth, partial, progress);

    summary.duration_s = (t1 - t0).seconds();
    summary.distance_m = lhd ? lhd->distance : droneTrack.toTrajectory(10.0).length();
    summary.triangles = world->mesh().size();
    summary.rays_cast =
        static_cast<double>(lidarRaw ? lidarRaw->points : 0) +
        static_cast<double>(summary.laser_scans) * (std::lround(sn.laser_front.fov_deg / sn.laser_front.step_deg) + 1);
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    writeManifest(truth, summary, partial);

    if (fs::exists(outDir)) fs::remove(outDir);  // empty, checked above
    if (fs::path(outDir).has_parent_path()) fs::create_directories(fs::path(outDir).parent_path());
    fs::rename(partial, outDir);
    summary.out_dir = outDir;
    return summary;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial, ec);
    throw;
  }
}

std::string simulationSummaryText(const Scenario& s, const SimulationSummary& r) {
  return fmt::format(
      "simulated {}: {:.1f} s, {:.1f} m, {} LiDAR scans, {} 2D scans, {} IMU samples, {:.3g} rays, {} triangles, "
      "{:.1f} s "
      "wall time ({:.1f}x real time)\n",
      s.name, r.duration_s, r.distance_m, r.lidar_scans, r.laser_scans, r.imu_samples, r.rays_cast, r.triangles,
      r.wall_time_s, r.duration_s / std::max(r.wall_time_s, 1e-9));
}

}  // namespace adit::sim
