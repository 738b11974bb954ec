// MessageKind names and the ROS types behind them (declared in bag_reader.hpp).
#include "engine/io/bag_reader.hpp"

namespace adit::io {

const char* toString(MessageKind k) {
  switch (k) {
    case MessageKind::PointCloud2: return "pointcloud2";
    case MessageKind::Imu: return "imu";
    case MessageKind::LaserScan: return "laserscan";
    case MessageKind::Odometry: return "odometry";
    case MessageKind::Tf: return "tf";
    case MessageKind::JointState: return "jointstate";
    case MessageKind::String: return "string";
    case MessageKind::Other: break;
  }
  return "other";
}

MessageKind kindOfType(const std::string& rosType) {
  if (rosType == "sensor_msgs/PointCloud2") return MessageKind::PointCloud2;
  if (rosType == "sensor_msgs/Imu") return MessageKind::Imu;
  if (rosType == "sensor_msgs/LaserScan") return MessageKind::LaserScan;
  if (rosType == "nav_msgs/Odometry") return MessageKind::Odometry;
  if (rosType == "tf2_msgs/TFMessage" || rosType == "tf/tfMessage") return MessageKind::Tf;  // same wire format
  if (rosType == "sensor_msgs/JointState") return MessageKind::JointState;
  if (rosType == "std_msgs/String") return MessageKind::String;
  return MessageKind::Other;
}

}  // namespace adit::io
