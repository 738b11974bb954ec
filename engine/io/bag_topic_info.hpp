#pragma once
// Internal to engine/io (includes ROS headers): the per-topic summary of an open bag
// (counts, times, rates, frames) and the one-line description of what Adit recognises.

#include <rosbag/bag.h>

#include <vector>

#include "engine/io/bag_reader.hpp"

namespace adit::io::detail {

/// Sorted by name. Decodes the first message of each topic (the first ~100 for /tf and
/// strings); a message Adit cannot decode is reported in `details`, corrupt data throws.
std::vector<TopicInfo> readTopicInfos(const rosbag::Bag& bag, const std::string& path);

/// E.g. "IMU, orientation: no"; `first` holds the first message(s) of the topic.
std::string describeTopic(const TopicInfo& info, const std::vector<Message>& first);

}  // namespace adit::io::detail
