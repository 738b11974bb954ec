#pragma once
// Internal to engine/io (includes ROS headers): core::Stamp <-> ros::Time and frame ids.

#include <ros/time.h>

#include <limits>
#include <string>

#include "engine/core/error.hpp"
#include "engine/core/stamp.hpp"

namespace adit::io::detail {

inline core::Stamp fromRos(const ros::Time& t) { return core::Stamp::fromSecNsec(t.sec, t.nsec); }

/// Throws core::Error if the stamp does not fit ROS time (before 1970 or after 2106).
inline ros::Time toRos(core::Stamp s) {
  if (s.ns < 0 || s.ns / 1000000000LL > std::numeric_limits<std::uint32_t>::max()) {
    throw core::Error("", "", "time " + core::formatSeconds(s) + " s does not fit a ROS time (1970..2106)");
  }
  return ros::Time(s.rosSec(), s.rosNsec());
}

/// ROS1 frame ids sometimes carry a leading '/' (tf1 style): "/base_link" -> "base_link".
inline std::string cleanFrame(const std::string& frame) {
  const auto first = frame.find_first_not_of('/');
  return first == std::string::npos ? std::string() : frame.substr(first);
}

}  // namespace adit::io::detail
