#include "engine/io/bag_topic_info.hpp"

#include <fmt/format.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_errors.hpp"
#include "engine/io/ros_decode.hpp"
#include "engine/io/ros_time.hpp"

namespace adit::io::detail {
namespace {

constexpr std::size_t kSampledMessages = 100;  // for topics whose description needs more than one message

std::string joinList(const std::vector<std::string>& items, std::size_t max_items = 6) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) s += (i ? ", " : "") + items[i];
  if (items.size() > max_items) s += ", ...";
  return s;
}

std::string describe(const core::LidarScan& s) {
  std::string d = "3D LiDAR ";
  d += s.height > 1 ? std::to_string(s.height) + " x " + std::to_string(s.width) : std::to_string(s.width) + " points";
  d += std::string(", ") + core::toString(s.layout);
  if (s.layout != core::LidarLayout::Unknown) {
    float sweep = 0;
    for (const auto& p : s.points) sweep = std::max(sweep, p.time_offset);
    d += ", " + fmt::format("{:.4f}", sweep) + " s sweep";
  }
  return d;
}

std::string describe(const core::LaserScan2D& s) {
  return "2D LiDAR " + std::to_string(s.ranges.size()) + " beams, " +
         fmt::format("{:.1f}", std::abs(s.angle_max - s.angle_min) * core::kDegPerRad) + " deg, " +
         fmt::format("{:.2f}", std::abs(s.angle_increment) * core::kDegPerRad) + " deg step, range " +
         fmt::format("{:g}", s.range_min) + "-" + fmt::format("{:g}", s.range_max) + " m";
}

std::string describeTf(const std::string& topic, const std::vector<Message>& msgs) {
  std::set<std::pair<std::string, std::string>> edges;
  for (const auto& m : msgs) {
    for (const auto& t : std::get<std::vector<core::TransformStamped>>(m))
      edges.insert({t.parent_frame, t.child_frame});
  }
  std::vector<std::string> names;
  for (const auto& [parent, child] : edges) names.push_back(parent + "->" + child);
  const bool is_static = topic.find("tf_static") != std::string::npos;
  return std::string(is_static ? "static transforms: " : "transforms: ") + std::to_string(names.size()) + " (" +
         joinList(names) + ")";
}

std::string describeModes(const std::vector<Message>& msgs) {
  std::vector<std::string> modes;  // distinct, in order of appearance
  for (const auto& m : msgs) {
    const std::string& mode = std::get<core::ModeSample>(m).mode;
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) modes.push_back(mode);
  }
  return "vehicle mode: " + joinList(modes);
}

std::string frameOf(const Message& m) {
  if (const auto* s = std::get_if<core::LidarScan>(&m)) return s->frame_id;
  if (const auto* s = std::get_if<core::ImuSample>(&m)) return s->frame_id;
  if (const auto* s = std::get_if<core::LaserScan2D>(&m)) return s->frame_id;
  if (const auto* s = std::get_if<core::OdometrySample>(&m)) return s->frame_id;
  return "";
}

}  // namespace

std::string describeTopic(const TopicInfo& info, const std::vector<Message>& first) {
  if (first.empty() || info.kind == MessageKind::Other) return "";
  const Message& m = first.front();
  switch (info.kind) {
    case MessageKind::PointCloud2: return describe(std::get<core::LidarScan>(m));
    case MessageKind::Imu:
      return std::string("IMU, orientation: ") + (std::get<core::ImuSample>(m).has_orientation ? "yes" : "no");
    case MessageKind::LaserScan: return describe(std::get<core::LaserScan2D>(m));
    case MessageKind::Odometry: {
      const auto& o = std::get<core::OdometrySample>(m);
      return "odometry " + o.frame_id + " -> " + o.child_frame_id;
    }
    case MessageKind::Tf: return describeTf(info.name, first);
    case MessageKind::JointState: return "joint state: " + joinList(std::get<core::JointStateSample>(m).names);
    case MessageKind::String: return describeModes(first);
    case MessageKind::Other: break;
  }
  return "";
}

std::vector<TopicInfo> readTopicInfos(const rosbag::Bag& bag, const std::string& path) {
  std::map<std::string, TopicInfo> by_name;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    if (by_name.count(c->topic)) continue;  // a topic recorded twice keeps its first type
    TopicInfo& t = by_name[c->topic];
    t.name = c->topic;
    t.type = c->datatype;
    t.kind = kindOfType(c->datatype);
  }
  std::vector<TopicInfo> out;
  for (auto& [name, info] : by_name) {
    rosbag::View view(bag, rosbag::TopicQuery(name));
    info.count = view.size();
    if (info.count > 0) {
      info.first = fromRos(view.getBeginTime());
      info.last = fromRos(view.getEndTime());
    }
    const double span = (info.last - info.first).seconds();
    info.rate_hz = info.count >= 2 && span > 0 ? static_cast<double>(info.count - 1) / span : 0.0;
    if (info.kind != MessageKind::Other) {
      const bool sample = info.kind == MessageKind::Tf || info.kind == MessageKind::String;
      std::vector<Message> first;
      std::size_t index = 0;
      try {
        for (auto it = view.begin(); it != view.end() && index < (sample ? kSampledMessages : 1); ++it, ++index) {
          first.push_back(decode(*it, info.kind));
        }
      } catch (const core::Error& e) {
        info.details = "cannot decode " + recordName(index, name, info.type) + ": " + e.reason();
      } catch (...) {
        rethrowAsError(path, recordName(index, name, info.type));
      }
      if (!first.empty()) info.frame_id = frameOf(first.front());
      if (info.details.empty()) info.details = describeTopic(info, first);
    }
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace adit::io::detail
