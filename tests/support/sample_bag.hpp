#pragma once
// A deterministic ~5 s sample log for the demo and the CLI tests: a vehicle drives a
// straight line at 1 m/s down a 6 m wide, 4 m high corridor and records every message
// type Adit reads. Sensor data come from analytic ray casting against the two walls,
// the floor and the ceiling, so tests can check values exactly.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/stamp.hpp"
#include "engine/io/bag_writer.hpp"

namespace adit::test {

/// Facts about the sample log that tests may assert.
namespace sample_bag {
constexpr core::Stamp kStart = core::Stamp::fromNanoseconds(1700000000LL * 1000000000LL);
constexpr double kDuration = 5.0;        ///< [s]
constexpr double kSpeed = 1.0;           ///< [m/s] along +x of odom
constexpr double kHalfWidth = 3.0;       ///< [m] walls at y = +-3 (odom)
constexpr double kCeiling = 4.0;         ///< [m] floor at z = 0
constexpr double kLidarMaxRange = 80.0;  ///< [m]; rays beyond give Ouster's (0,0,0)
constexpr std::uint32_t kRings = 16, kColumns = 256;
constexpr std::size_t kClouds = 50, kImu = 1000, kScans = 125, kOdom = 100, kJoints = 100, kModes = 10;
constexpr double kLoadingFrom = 3.0;  ///< [s] after kStart the mode switches from "navigating" to "loading"

inline const char* const kCloudTopic = "/os_cloud_node/points";
inline const char* const kImuTopic = "/imu";
inline const char* const kScanFrontTopic = "/scan_front";
inline const char* const kScanRearTopic = "/scan_rear";
inline const char* const kOdomTopic = "/odom";
inline const char* const kTfStaticTopic = "/tf_static";
inline const char* const kJointTopic = "/joint_states";
inline const char* const kModeTopic = "/vehicle_mode";
}  // namespace sample_bag

/// Writes the sample log (same bytes for the same compression on every run).
void writeSampleBag(const std::string& path, io::BagCompression c = io::BagCompression::LZ4);

}  // namespace adit::test
