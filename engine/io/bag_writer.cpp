#include "engine/io/bag_writer.hpp"

#include <rosbag/bag.h>

#include <filesystem>
#include <functional>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_handle.hpp"
#include "engine/io/ros_messages.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io {
namespace fs = std::filesystem;
namespace {

rosbag::CompressionType rosCompression(BagCompression c) {
  switch (c) {
    case BagCompression::LZ4: return rosbag::compression::LZ4;
    case BagCompression::BZ2: return rosbag::compression::BZ2;
    case BagCompression::None: break;
  }
  return rosbag::compression::Uncompressed;
}

}  // namespace

const char* toString(BagCompression c) {
  switch (c) {
    case BagCompression::LZ4: return "lz4";
    case BagCompression::BZ2: return "bz2";
    case BagCompression::None: break;
  }
  return "none";
}

struct LogWriter::Impl {
  std::string tmp;
  detail::BagHandle bag;
  bool open = false;
};

LogWriter::LogWriter(const std::string& path, BagCompression compression)
    : path_(path), impl_(std::make_unique<Impl>()) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) throw core::Error(path, "", "the folder does not exist");
  impl_->tmp = core::tempPathFor(path);
  try {
    impl_->bag = detail::openBagLocked(impl_->tmp, rosbag::bagmode::Write);
    impl_->bag->setCompression(rosCompression(compression));
    impl_->open = true;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(impl_->tmp, ec);
    throw core::Error(path, "", std::string("cannot write a bag: ") + e.what());
  }
}

LogWriter::~LogWriter() {
  if (!impl_->open) return;
  try {
    detail::closeBagLocked(*impl_->bag);
  } catch (...) {  // destructors do not throw; the file goes anyway
  }
  std::error_code ec;
  fs::remove(impl_->tmp, ec);
}

namespace {

template <class Msg>
void writeMessage(rosbag::Bag& bag, bool open, const std::string& path, const std::string& topic,
                  core::Stamp receive_time, const std::function<Msg()>& make) {
  const std::string record = "topic " + topic + " at " + core::formatSeconds(receive_time);
  if (!open) throw core::Error(path, record, "the writer is closed");
  if (receive_time.ns <= 0) throw core::Error(path, record, "a bag's receive times must be after 1970-01-01");
  try {
    const Msg msg = make();
    bag.write(topic, detail::toRos(receive_time), msg);
  } catch (const core::Error& e) {
    throw core::Error(path, record, e.reason());
  } catch (const std::exception& e) {
    throw core::Error(path, record, std::string("cannot write: ") + e.what());
  }
}

}  // namespace

void LogWriter::write(const std::string& topic, core::Stamp t, const core::LidarScan& scan, CloudFieldLayout layout) {
  writeMessage<sensor_msgs::PointCloud2>(*impl_->bag, impl_->open, path_, topic, t,
                                         [&] { return detail::toRos(scan, layout); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const core::ImuSample& m) {
  writeMessage<sensor_msgs::Imu>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(m); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const core::LaserScan2D& m) {
  writeMessage<sensor_msgs::LaserScan>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(m); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const core::OdometrySample& m) {
  writeMessage<nav_msgs::Odometry>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(m); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const std::vector<core::TransformStamped>& tfs) {
  writeMessage<tf2_msgs::TFMessage>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(tfs); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const core::JointStateSample& m) {
  writeMessage<sensor_msgs::JointState>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(m); });
}
void LogWriter::write(const std::string& topic, core::Stamp t, const core::ModeSample& m) {
  writeMessage<std_msgs::String>(*impl_->bag, impl_->open, path_, topic, t, [&] { return detail::toRos(m); });
}

void LogWriter::close() {
  if (!impl_->open) throw core::Error(path_, "", "the writer is already closed");
  impl_->open = false;
  std::error_code ec;
  try {
    detail::closeBagLocked(*impl_->bag);
  } catch (const std::exception& e) {
    fs::remove(impl_->tmp, ec);
    throw core::Error(path_, "", std::string("cannot finish the bag: ") + e.what());
  }
  core::commitTempFile(impl_->tmp, path_);
}

}  // namespace adit::io
