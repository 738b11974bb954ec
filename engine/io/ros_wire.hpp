#pragma once
// Internal to engine/io: checks the serialized bytes of a message of a kind Adit decodes
// before roscpp deserializes them. roscpp sizes every string and array from the length in
// front of it and only then finds out whether the bytes are there, so one damaged length
// in a bag asks for gigabytes (std::vector::resize of 2^32 elements) before the stream
// overrun is noticed. This walk of the wire format refuses such a length first.

#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "engine/io/bag_reader.hpp"

namespace adit::io::detail {

/// Damaged message bytes, like roscpp's StreamOverrunException (not core::Error: the bag
/// reader reports both as "truncated or corrupt bag (...)" naming the file and the message).
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws WireError naming the field whose length does not fit in the bytes that follow it
/// (e.g. "field 'data' says 4294967040 elements of 1 byte, but 12 bytes remain"), or the
/// field the message ends inside. Trailing bytes are not an error (roscpp ignores them too).
/// MessageKind::Other is not checked.
void checkWire(MessageKind kind, const std::uint8_t* data, std::size_t size);

}  // namespace adit::io::detail
