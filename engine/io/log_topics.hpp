#pragma once
// What a step reads from a log, chosen and read one way for every step: the topic of a
// message kind (a named one is checked for existence and type; otherwise the first of
// that kind that is not ground truth), the laser topics, an odometry topic as a
// trajectory (stamps that do not increase are dropped and counted, gaps recorded), and the
// mounts of the 2D LiDARs on a body from /tf_static.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/io/bag_reader.hpp"

namespace adit::io {

/// "/ground_truth/..." topics: a simulator's truth, never chosen as a sensor.
bool isGroundTruthTopic(const std::string& topic);

/// `wanted` when given (core::Error naming the log and the topic if it is absent or of
/// another kind), else the first topic of `kind` that is not ground truth; "" when the log
/// has none (the caller says whether that is an error). `what` names the kind in messages
/// ("sensor_msgs/LaserScan").
std::string chooseTopic(const LogReader& log, const std::string& wanted, MessageKind kind, const std::string& what);

/// chooseTopic, and a core::Error naming the log ("the log has no WHAT topic") when there
/// is none.
std::string requireTopic(const LogReader& log, const std::string& wanted, MessageKind kind, const std::string& what);

/// Comma-separated `wanted` topics, each checked, or every topic of `kind` that is not
/// ground truth. Throws core::Error naming the log when there is none.
std::vector<std::string> chooseTopics(const LogReader& log, const std::string& wanted, MessageKind kind,
                                      const std::string& what);

struct OdometryTrack {
  core::Trajectory trajectory;
  std::string child_frame;                                ///< the body the odometry moves ("rear_body")
  std::size_t dropped = 0;                                ///< messages whose stamp did not increase
  std::vector<std::pair<core::Stamp, core::Stamp>> gaps;  ///< (before, after) longer than max_gap
};

struct OdometryReadOptions {
  bool flatten = false;       ///< keep x, y and yaw only (wheel odometry on a plane)
  double max_gap = 0;         ///< [s] record gaps longer than this; 0: none
  std::size_t min_poses = 1;  ///< fewer is a core::Error naming the topic
};

/// Reads a nav_msgs/Odometry topic in bag-time order.
OdometryTrack readOdometryTopic(const LogReader& log, const std::string& topic, const OdometryReadOptions& options,
                                core::Progress* progress = nullptr);

/// Each 2D LiDAR topic's mount on `body` (planar), from /tf_static. Throws core::Error
/// naming /tf_static when a laser's frame is not connected to the body.
std::map<std::string, core::Pose2> laserMounts(const LogReader& log, const std::vector<std::string>& topics,
                                               const std::string& body);

}  // namespace adit::io
