#pragma once
// Reading ROS1 bags: what a log holds (topics, types, counts, rates, frames and what
// Adit recognises in each topic), its static transforms, and a stream of decoded
// records in bag-time order that never loads the whole bag into memory. ROS headers stay
// in engine/io's .cpp files; every failure is a core::Error naming the file and record.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/core/stamp.hpp"
#include "engine/core/transform_tree.hpp"

namespace adit::io {

/// The message types Adit decodes.
enum class MessageKind { PointCloud2, Imu, LaserScan, Odometry, Tf, JointState, String, Other };
/// "pointcloud2", "imu", "laserscan", "odometry", "tf", "jointstate", "string", "other".
const char* toString(MessageKind k);
/// "sensor_msgs/PointCloud2" -> PointCloud2, "tf2_msgs/TFMessage" (or "tf/tfMessage") -> Tf, ...
MessageKind kindOfType(const std::string& rosType);

struct TopicInfo {
  std::string name;  ///< "/os_cloud_node/points"
  std::string type;  ///< "sensor_msgs/PointCloud2"
  MessageKind kind = MessageKind::Other;
  std::size_t count = 0;
  core::Stamp first, last;  ///< receive (bag) times
  double rate_hz = 0;       ///< (count-1)/(last-first), 0 if count < 2
  std::string frame_id;     ///< from the first message, if it has a header
  /// What Adit recognises, from the first message(s), e.g. "IMU, orientation: no"; "" for Other.
  std::string details;
};

using Message = std::variant<core::LidarScan, core::ImuSample, core::LaserScan2D, core::OdometrySample,
                             std::vector<core::TransformStamped>, core::JointStateSample, core::ModeSample>;

struct Record {
  std::string topic;
  core::Stamp receive_time;  ///< bag time
  std::size_t index = 0;     ///< 0-based index of this message within its topic
  Message message;
};

/// Decoded records of some topics in bag-time order. Move-only; holds its own open bag, so
/// it may outlive the LogReader that made it.
class LogStream {
 public:
  LogStream(LogStream&&) noexcept;
  LogStream& operator=(LogStream&&) noexcept;
  ~LogStream();

  /// The next record, or std::nullopt at the end. A message that fails to decode throws
  /// core::Error(path, "message <index> on <topic> (<type>)", reason).
  std::optional<Record> next();
  std::size_t total() const;  ///< records this stream produces (for progress)

 private:
  friend class LogReader;
  struct Impl;
  explicit LogStream(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class LogReader {
 public:
  /// Opens the bag and reads its index and the first message of every topic. Throws
  /// core::Error(path, "", reason): "no such file", "not a ROS1 bag (...)", "truncated or
  /// corrupt bag (...)".
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;

  const std::string& path() const { return path_; }
  const std::vector<TopicInfo>& topics() const { return topics_; }  ///< sorted by name
  const TopicInfo* topic(const std::string& name) const;            ///< nullptr if absent
  core::Stamp startTime() const { return start_; }
  core::Stamp endTime() const { return end_; }
  std::size_t messageCount() const { return message_count_; }
  std::uint64_t fileSize() const { return file_size_; }
  /// "none", "lz4", "bz2", or e.g. "lz4, bz2" when chunks are mixed.
  std::string compression() const { return compression_; }
  std::vector<std::string> topicsOfKind(MessageKind k) const;  ///< names, sorted

  /// /tf_static content (all messages), as a tree. Empty tree if the bag has no /tf_static.
  core::TransformTree staticTransforms() const;

  /// Streams records of the given topics in bag-time order. Throws core::Error naming the
  /// topic if a topic is absent or its type is not one Adit decodes. The file's layout is
  /// checked again only if it changed (size or modification time) since the reader opened it.
  LogStream stream(const std::vector<std::string>& topics) const;
  /// The same, limited to receive times in [start, end] (both inclusive). Record::index
  /// still counts from the start of the bag.
  LogStream stream(const std::vector<std::string>& topics, core::Stamp start, core::Stamp end) const;

 private:
  std::string path_;
  std::vector<TopicInfo> topics_;
  core::Stamp start_, end_;
  std::size_t message_count_ = 0;
  std::uint64_t file_size_ = 0;
  std::int64_t file_time_ = 0;  ///< modification time when the layout was checked (file clock ticks)
  std::string compression_;
};

}  // namespace adit::io
