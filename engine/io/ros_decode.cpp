#include "engine/io/ros_decode.hpp"

#include "engine/core/error.hpp"
#include "engine/io/ros_messages.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io::detail {
namespace {

template <class T>
boost::shared_ptr<T> instantiate(const rosbag::MessageInstance& m) {
  boost::shared_ptr<T> msg = m.instantiate<T>();
  if (!msg) {
    throw core::Error("", "",
                      "stored as " + m.getDataType() + " with md5 " + m.getMD5Sum() + ", but Adit reads " +
                          ros::message_traits::DataType<T>::value() + " with md5 " +
                          ros::message_traits::MD5Sum<T>::value());
  }
  return msg;
}

}  // namespace

Message decode(const rosbag::MessageInstance& m, MessageKind kind) {
  switch (kind) {
    case MessageKind::PointCloud2: return fromRos(*instantiate<sensor_msgs::PointCloud2>(m));
    case MessageKind::Imu: return fromRos(*instantiate<sensor_msgs::Imu>(m));
    case MessageKind::LaserScan: return fromRos(*instantiate<sensor_msgs::LaserScan>(m));
    case MessageKind::Odometry: return fromRos(*instantiate<nav_msgs::Odometry>(m));
    case MessageKind::Tf: return fromRos(*instantiate<tf2_msgs::TFMessage>(m));
    case MessageKind::JointState: return fromRos(*instantiate<sensor_msgs::JointState>(m));
    case MessageKind::String: return fromRos(*instantiate<std_msgs::String>(m), fromRos(m.getTime()));
    case MessageKind::Other: break;
  }
  throw core::Error("", "", "type " + m.getDataType() + " is not one Adit can decode");
}

std::string recordName(std::size_t index, const std::string& topic, const std::string& type) {
  return "message " + std::to_string(index) + " on " + topic + " (" + type + ")";
}

}  // namespace adit::io::detail
