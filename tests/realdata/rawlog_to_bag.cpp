// adit_rawlog_to_bag: turns an MRPT rawlog (the real 2D laser + wheel odometry logs Debian's
// mrpt-common ships, e.g. the Malaga campus logs) into the ROS1 bag `adit localize` and
// `adit grid` read, so that Adit runs on real data next to MRPT's own tools.
//
//   adit_rawlog_to_bag IN.rawlog OUT.bag [--path STEPS.txt OUT.tum]...
//   adit_rawlog_to_bag IN.simplemap[.gz] OUT.bag --poses OUT.tum
//
// The bag holds
//   /scan       sensor_msgs/LaserScan, frame "laser", one per CObservation2DRangeScan
//   /odom       nav_msgs/Odometry odom -> base_link at every scan, the rawlog's odometry
//               increments (CActionRobotMovement2D) composed from the first entry on
//   /tf_static  base_link -> laser, the scan's sensorPose
// Invalid ranges become NaN (REP 117: an erroneous reading), and a scan whose beams run left
// to right is reversed so that the angle increment is positive.
//
// --path converts a path that MRPT's apps write per rawlog step (icp-slam's
// log_estimated_path.txt, or pf-localization's estimates: "step x y phi[rad]" a line) to a
// TUM file stamped with that step's scan time, so that the paths compare with Adit's.
// Both rawlog formats are read: action / sensory-frame pairs (a step per pair) and
// observation lists (a step per laser scan, odometry from CObservationOdometry).
// A simplemap (the keyframes a mapping run kept: a pose and a sensory frame each, e.g. MRPT's
// localization_demo.simplemap) becomes a bag of its scans, with /odom at the keyframe poses,
// and --poses writes those poses as TUM: `adit grid BAG --trajectory POSES` maps it.

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/io/bag_writer.hpp"
#include "engine/io/trajectory_file.hpp"

namespace {

using adit::core::Error;
using adit::core::Stamp;

constexpr const char* kOdomFrame = "odom";
constexpr const char* kBodyFrame = "base_link";
constexpr const char* kLaserFrame = "laser";

adit::core::Pose3 planarPose(double x, double y, double yaw) {
  adit::core::Pose3 p = adit::core::Pose3::Identity();
  p.translation() = Eigen::Vector3d(x, y, 0);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

adit::core::Pose3 toPose3(const mrpt::poses::CPose3D& p) {
  adit::core::Pose3 out = adit::core::Pose3::Identity();
  out.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  out.linear() =
      (Eigen::AngleAxisd(p.yaw(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p.pitch(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(p.roll(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return out;
}

adit::core::LaserScan2D toLaserScan(const mrpt::obs::CObservation2DRangeScan& o, Stamp stamp) {
  const std::size_t n = o.getScanSize();
  adit::core::LaserScan2D s;
  s.stamp = stamp;
  s.frame_id = kLaserFrame;
  // MRPT: beam i at -aperture/2 + i * aperture/(n-1), counter-clockwise when rightToLeft.
  const float inc = n > 1 ? o.aperture / static_cast<float>(n - 1) : 0.f;
  s.angle_min = -0.5f * o.aperture;
  s.angle_max = 0.5f * o.aperture;
  s.angle_increment = inc;
  s.range_min = 0.f;
  s.range_max = o.maxRange;
  s.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t src = o.rightToLeft ? i : n - 1 - i;
    s.ranges[i] = o.getScanRangeValidity(src) ? o.getScanRange(src) : std::numeric_limits<float>::quiet_NaN();
  }
  return s;
}

struct Converter {
  std::string rawlogPath;
  adit::io::LogWriter bag;
  mrpt::poses::CPose2D odom;        // wheel odometry of the body, composed from the increments
  bool sawOdometryReading = false;  // observation format: the first reading is the origin
  mrpt::poses::CPose2D odomOrigin;
  bool tfWritten = false;
  mrpt::poses::CPose3D laserPose;       // the first scan's sensorPose, the one /tf_static holds
  Stamp firstStamp{-1}, lastStamp{-1};  // of the scans
  // The scan time of each step as MRPT's apps count them: a sensory frame that follows an
  // action (a frame before the first action is in the bag but is no step), or a laser scan.
  std::vector<Stamp> stepStamps;
  bool actionSinceFrame = false;
  std::size_t scans = 0;

  Converter(std::string in, const std::string& out) : rawlogPath(std::move(in)), bag(out) {}

  Stamp stampOf(const mrpt::obs::CObservation& o, std::size_t entry) {
    if (o.timestamp == INVALID_TIMESTAMP)
      throw Error(rawlogPath, "entry " + std::to_string(entry), "the laser scan has no timestamp");
    Stamp s = Stamp::fromSeconds(mrpt::Clock::toDouble(o.timestamp));
    if (lastStamp.ns >= 0 && s.ns <= lastStamp.ns)
      throw Error(rawlogPath, "entry " + std::to_string(entry), "the laser scan's time does not increase");
    if (firstStamp.ns < 0) firstStamp = s;
    lastStamp = s;
    return s;
  }

  static bool moved(const mrpt::poses::CPose3D& a, const mrpt::poses::CPose3D& b) {
    const auto angle = [](double v) { return std::remainder(v, 2 * M_PI); };  // a laser facing back: +-pi
    const double d[] = {a.x() - b.x(),
                        a.y() - b.y(),
                        a.z() - b.z(),
                        angle(a.yaw() - b.yaw()),
                        angle(a.pitch() - b.pitch()),
                        angle(a.roll() - b.roll())};
    for (double v : d)
      if (std::abs(v) > 1e-3) return true;
    return false;
  }

  Stamp writeScan(const mrpt::obs::CObservation2DRangeScan& o, std::size_t entry) {
    const Stamp t = stampOf(o, entry);
    if (!tfWritten) {
      adit::core::TransformStamped tf;
      tf.stamp = t;
      tf.parent_frame = kBodyFrame;
      tf.child_frame = kLaserFrame;
      tf.transform = toPose3(o.sensorPose);
      bag.write("/tf_static", t, std::vector<adit::core::TransformStamped>{tf});
      tfWritten = true;
      laserPose = o.sensorPose;
    } else if (moved(o.sensorPose, laserPose)) {
      // One laser frame in the bag: a second laser (or a moved one) would be placed wrongly.
      throw Error(rawlogPath, "entry " + std::to_string(entry),
                  "the laser scan's sensor pose differs from the first scan's: logs of several lasers are not "
                  "supported");
    }
    adit::core::OdometrySample m;
    m.stamp = t;
    m.frame_id = kOdomFrame;
    m.child_frame_id = kBodyFrame;
    m.pose = planarPose(odom.x(), odom.y(), odom.phi());
    bag.write("/odom", t, m);
    bag.write("/scan", t, toLaserScan(o, t));
    ++scans;
    return t;
  }

  void applyActions(const mrpt::obs::CActionCollection& acts) {
    actionSinceFrame = true;
    const auto move = acts.getBestMovementEstimation();
    if (!move) return;
    const mrpt::poses::CPose2D inc = move->estimationMethod == mrpt::obs::CActionRobotMovement2D::emOdometry
                                         ? move->rawOdometryIncrementReading
                                         : move->poseChange->getMeanVal();
    odom = odom + inc;
  }

  // One laser scan per step; a sensory frame without one is not a step.
  void sensoryFrame(const mrpt::obs::CSensoryFrame& sf, std::size_t entry) {
    const auto scan = sf.getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    if (!scan) throw Error(rawlogPath, "entry " + std::to_string(entry), "the sensory frame holds no 2D laser scan");
    const Stamp t = writeScan(*scan, entry);
    if (actionSinceFrame) stepStamps.push_back(t);
    actionSinceFrame = false;
  }

  void observation(const mrpt::obs::CObservation& o, std::size_t entry) {
    if (const auto* od = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&o)) {
      if (!sawOdometryReading) odomOrigin = od->odometry, sawOdometryReading = true;
      odom = od->odometry - odomOrigin;
    } else if (const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&o)) {
      stepStamps.push_back(writeScan(*scan, entry));
    }
  }

  // MRPT's own CRawlog readers print a damaged record's exception and report the end of the
  // file, so that a cut-short log would pass as a shorter one: the records are read here, and
  // only an end of file between two records is an end.
  void run() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(rawlogPath, ec)) throw Error(rawlogPath, "", "is not a file");
    mrpt::io::CFileGZInputStream f;
    if (!f.open(rawlogPath)) throw Error(rawlogPath, "", "cannot be opened");
    auto arch = mrpt::serialization::archiveFrom(f);
    for (std::size_t entry = 0;; ++entry) {
      mrpt::serialization::CSerializable::Ptr record;
      try {
        record = arch.ReadObject();
      } catch (const mrpt::serialization::CExceptionEOF&) {
        break;
      } catch (const std::exception& e) {
        throw Error(rawlogPath, "entry " + std::to_string(entry),
                    "is cut short or is not an MRPT rawlog record (" + firstLine(e.what()) + ")");
      }
      if (const auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(record))
        applyActions(*acts);
      else if (const auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(record))
        sensoryFrame(*sf, entry);
      else if (const auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(record))
        observation(*obs, entry);
      else
        throw Error(rawlogPath, "entry " + std::to_string(entry),
                    "is a " + std::string(record ? record->GetRuntimeClass()->className : "null record") +
                        ", not an action, a sensory frame or an observation");
    }
    if (scans == 0) throw Error(rawlogPath, "", "holds no 2D laser scan");
    bag.close();
  }

  // The keyframes of a simplemap; their poses (the mean of each pose PDF) go to `poses`.
  void runSimplemap(adit::core::Trajectory& poses) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(rawlogPath, ec)) throw Error(rawlogPath, "", "is not a file");
    mrpt::maps::CSimpleMap map;
    try {
      if (!map.loadFromFile(rawlogPath)) throw Error(rawlogPath, "", "is not a readable MRPT simplemap");
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(rawlogPath, "", "is cut short or is not an MRPT simplemap (" + firstLine(e.what()) + ")");
    }
    for (std::size_t i = 0; i < map.size(); ++i) {
      const auto [pdf, sf] = map.get(i);
      if (!pdf || !sf) throw Error(rawlogPath, "keyframe " + std::to_string(i), "has no pose or no sensory frame");
      const mrpt::poses::CPose3D mean = pdf->getMeanVal();
      odom = mrpt::poses::CPose2D(mean.x(), mean.y(), mean.yaw());
      const auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
      if (!scan) throw Error(rawlogPath, "keyframe " + std::to_string(i), "holds no 2D laser scan");
      const Stamp t = writeScan(*scan, i);
      stepStamps.push_back(t);
      poses.push_back({t, toPose3(mean)});
    }
    if (scans == 0) throw Error(rawlogPath, "", "holds no keyframe");
    bag.close();
  }

  static std::string firstLine(const std::string& what) {
    // MRPT's messages are "==== MRPT exception ====\nMessage: ...\n": keep the message.
    std::istringstream in(what);
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("Message:", 0) == 0) return line.substr(line.find_first_not_of(' ', 8));
    return what.substr(0, what.find('\n'));
  }
};

// "step x y phi" lines (MRPT apps' per-step paths) -> TUM at the steps' scan times.
void convertPath(const std::string& in, const std::string& out, const std::vector<Stamp>& stepStamps) {
  std::ifstream f(in);
  if (!f) throw Error(in, "", "cannot be opened");
  std::map<long, adit::core::StampedPose> byStep;
  std::string line;
  for (int lineNo = 1; std::getline(f, line); ++lineNo) {
    if (line.empty() || line[0] == '%' || line[0] == '#') continue;
    std::istringstream ls(line);
    long step = 0;
    double x = 0, y = 0, phi = 0;
    if (!(ls >> step >> x >> y >> phi)) throw Error(in, "line " + std::to_string(lineNo), "is not \"step x y phi\"");
    if (step < 0 || static_cast<std::size_t>(step) >= stepStamps.size())
      throw Error(in, "line " + std::to_string(lineNo),
                  "names step " + std::to_string(step) + " but the rawlog has " + std::to_string(stepStamps.size()));
    byStep[step] = {stepStamps[static_cast<std::size_t>(step)], planarPose(x, y, phi)};
  }
  adit::core::Trajectory t;
  for (const auto& [step, p] : byStep) t.push_back(p);
  if (t.size() == 0) throw Error(in, "", "holds no pose");
  adit::io::writeTum(out, t);
}

}  // namespace

int main(int argc, char** argv) {
  const auto usage = [&] {
    std::fprintf(stderr,
                 "usage: %s IN.rawlog OUT.bag [--path STEPS.txt OUT.tum]...\n"
                 "       %s IN.simplemap[.gz] OUT.bag --poses OUT.tum\n",
                 argv[0], argv[0]);
    return 2;
  };
  if (argc < 3) return usage();
  try {
    const std::string in = argv[1];
    const bool simplemap = in.find(".simplemap") != std::string::npos;
    std::vector<std::pair<std::string, std::string>> paths;
    std::string posesOut;
    for (int i = 3; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--path" && !simplemap && i + 2 < argc) {
        paths.emplace_back(argv[i + 1], argv[i + 2]);
        i += 2;
      } else if (a == "--poses" && simplemap && i + 1 < argc) {
        posesOut = argv[++i];
      } else {
        return usage();
      }
    }
    Converter c(in, argv[2]);
    if (simplemap) {
      if (posesOut.empty()) return usage();
      adit::core::Trajectory poses;
      c.runSimplemap(poses);
      adit::io::writeTum(posesOut, poses);
    } else {
      c.run();
      for (const auto& [steps, out] : paths) convertPath(steps, out, c.stepStamps);
    }
    std::printf("%s: %zu scans, %.1f s -> %s\n", argv[1], c.scans, (c.lastStamp.ns - c.firstStamp.ns) * 1e-9, argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
