#pragma once
// Internal to engine/io (includes ROS headers): one bag message -> the engine record of
// its kind, through rosbag's typed API.

#include <rosbag/message_instance.h>

#include "engine/io/bag_reader.hpp"

namespace adit::io::detail {

/// Throws core::Error("", "", reason) when the message is inconsistent or its stored type
/// does not match; rosbag / serialization exceptions (corrupt data) propagate as they are.
/// The type checked, the message's bytes go through decodeSerialized.
Message decode(const rosbag::MessageInstance& m, MessageKind kind);

/// One serialized message of `kind` (not Other): its lengths checked (checkWire, so that
/// no damaged length makes roscpp allocate for it), deserialized by roscpp, decoded.
/// `receive_time` is the stamp of a std_msgs/String. Throws core::Error("", "", reason) for
/// an inconsistent message, WireError (ros_wire.hpp) for damaged bytes.
Message decodeSerialized(MessageKind kind, const std::uint8_t* data, std::size_t size, core::Stamp receive_time);

/// "message <index> on <topic> (<type>)", the record part of decoding errors.
std::string recordName(std::size_t index, const std::string& topic, const std::string& type);

}  // namespace adit::io::detail
