#include "engine/io/ros_decode.hpp"

#include <vector>

#include "engine/core/error.hpp"
#include "engine/io/ros_messages.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/ros_time.hpp"
#include "engine/io/ros_wire.hpp"

namespace adit::io::detail {
namespace {

/// What rosbag's MessageInstance::instantiate<T> checks before it deserializes.
template <class T>
void checkStoredType(const rosbag::MessageInstance& m) {
  const std::string md5 = ros::message_traits::MD5Sum<T>::value();
  if (md5 == "*" || md5 == m.getMD5Sum()) return;
  throw core::Error("", "",
                    "stored as " + m.getDataType() + " with md5 " + m.getMD5Sum() + ", but Adit reads " +
                        ros::message_traits::DataType<T>::value() + " with md5 " + md5);
}

void checkStoredType(const rosbag::MessageInstance& m, MessageKind kind) {
  switch (kind) {
    case MessageKind::PointCloud2: return checkStoredType<sensor_msgs::PointCloud2>(m);
    case MessageKind::Imu: return checkStoredType<sensor_msgs::Imu>(m);
    case MessageKind::LaserScan: return checkStoredType<sensor_msgs::LaserScan>(m);
    case MessageKind::Odometry: return checkStoredType<nav_msgs::Odometry>(m);
    case MessageKind::Tf: return checkStoredType<tf2_msgs::TFMessage>(m);
    case MessageKind::JointState: return checkStoredType<sensor_msgs::JointState>(m);
    case MessageKind::String: return checkStoredType<std_msgs::String>(m);
    case MessageKind::Other: break;
  }
  throw core::Error("", "", "type " + m.getDataType() + " is not one Adit can decode");
}

template <class T>
T deserialized(const std::uint8_t* data, std::size_t size) {
  T msg;
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(data), static_cast<std::uint32_t>(size));
  ros::serialization::deserialize(stream, msg);
  return msg;
}

}  // namespace

Message decode(const rosbag::MessageInstance& m, MessageKind kind) {
  checkStoredType(m, kind);
  std::vector<std::uint8_t> bytes(m.size());
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(stream);
  return decodeSerialized(kind, bytes.data(), bytes.size(), fromRos(m.getTime()));
}

Message decodeSerialized(MessageKind kind, const std::uint8_t* data, std::size_t size, core::Stamp receive_time) {
  checkWire(kind, data, size);
  switch (kind) {
    case MessageKind::PointCloud2: return fromRos(deserialized<sensor_msgs::PointCloud2>(data, size));
    case MessageKind::Imu: return fromRos(deserialized<sensor_msgs::Imu>(data, size));
    case MessageKind::LaserScan: return fromRos(deserialized<sensor_msgs::LaserScan>(data, size));
    case MessageKind::Odometry: return fromRos(deserialized<nav_msgs::Odometry>(data, size));
    case MessageKind::Tf: return fromRos(deserialized<tf2_msgs::TFMessage>(data, size));
    case MessageKind::JointState: return fromRos(deserialized<sensor_msgs::JointState>(data, size));
    case MessageKind::String: return fromRos(deserialized<std_msgs::String>(data, size), receive_time);
    case MessageKind::Other: break;
  }
  throw core::Error("", "", "messages of kind other are not decoded");
}

std::string recordName(std::size_t index, const std::string& topic, const std::string& type) {
  return "message " + std::to_string(index) + " on " + topic + " (" + type + ")";
}

}  // namespace adit::io::detail
