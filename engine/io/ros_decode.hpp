#pragma once
// Internal to engine/io (includes ROS headers): one bag message -> the engine record of
// its kind, through rosbag's typed API.

#include <rosbag/message_instance.h>

#include "engine/io/bag_reader.hpp"

namespace adit::io::detail {

/// Throws core::Error("", "", reason) when the message is inconsistent or its stored type
/// does not match; rosbag / serialization exceptions (corrupt data) propagate as they are.
Message decode(const rosbag::MessageInstance& m, MessageKind kind);

/// "message <index> on <topic> (<type>)", the record part of decoding errors.
std::string recordName(std::size_t index, const std::string& topic, const std::string& type);

}  // namespace adit::io::detail
