#pragma once
// Internal to engine/io. A light check of the ROS1 bag v2.0 file layout, done before
// rosbag opens the file: the magic line, the file header, the index at the end and the
// chunk headers it points to. It gives clear "not a bag" / "truncated" reasons (rosbag's
// own are cryptic) and the chunk compressions, which rosbag's API does not expose.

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
