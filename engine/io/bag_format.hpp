#pragma once
// Internal to engine/io. A check of the ROS1 bag file layout, done before rosbag opens the
// file: the magic line, the file header, the index at the end, the chunk headers it points
// to, the records inside every chunk (LZ4 and BZ2 ones decompressed) and the index entries
// into them (v2.0), or every record (v1.2). rosbag trusts the lengths and offsets it reads, so a damaged one
// makes it read past its buffers; this check bounds them first. It also gives clear "not a
// bag" / "truncated" reasons (rosbag's own are cryptic) and the chunk compressions, which
// rosbag's API does not expose.

#include <cstdint>
#include <string>
#include <vector>

namespace adit::io::detail {

struct BagLayout {
  std::uint64_t file_size = 0;
  std::string version;                    ///< "2.0" or "1.2" (whose records are only walked, not interpreted)
  std::vector<std::string> compressions;  ///< distinct chunk compressions, in order none, lz4, bz2
  std::uint32_t chunk_count = 0;
  std::uint32_t connection_count = 0;
};

/// Throws core::Error(path, "", reason) with reason "no such file", "not a ROS1 bag (...)"
/// or "truncated or corrupt bag (...)".
BagLayout checkBagLayout(const std::string& path);

}  // namespace adit::io::detail
