#pragma once
// The harness of the ROS message targets: the input is one serialized message of a kind,
// decoded by io::detail::decodeSerialized, what the bag reader calls for every message once
// its stored type is checked (length check of the wire format, roscpp deserialization,
// Adit's decoder). It accepts the message or refuses it with core::Error (inconsistent) or
// io::detail::WireError (damaged bytes; the bag reader makes it a core::Error naming the
// file and the message); anything else escaping (a roscpp stream overrun means the length
// check missed a field), or a sanitizer report, is a finding.

#include <cstddef>
#include <cstdint>

#include "engine/core/error.hpp"
#include "engine/io/ros_decode.hpp"
#include "engine/io/ros_wire.hpp"

#define ADIT_FUZZ_ROS_MESSAGE(Kind)                                                                           \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {                         \
    try {                                                                                                     \
      (void)adit::io::detail::decodeSerialized(adit::io::MessageKind::Kind, data, size, adit::core::Stamp{}); \
    } catch (const adit::core::Error&) {                                                                      \
    } catch (const adit::io::detail::WireError&) {                                                            \
    }                                                                                                         \
    return 0;                                                                                                 \
  }
