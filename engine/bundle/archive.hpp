#pragma once
// A bundle's container: a tar archive compressed with zstd (libarchive), holding plain
// files by name. Writing goes to a temporary file next to the target, renamed into place
// when complete (a killed export leaves nothing under the target's name). Reading refuses
// what a damaged or hostile archive may hold: links, folders, names with "..", absolute
// names, and members or totals above the limits, before allocating for them.

#include <cstdint>
#include <string>
#include <vector>

namespace adit::bundle {

struct Member {
  std::string name;  ///< "map.yaml"
  std::string bytes;
};

struct ArchiveLimits {
  std::uint64_t max_member = 2ull << 30;  ///< [bytes] 2 GiB
  std::uint64_t max_total = 8ull << 30;   ///< [bytes]
  std::size_t max_members = 10000;
};

/// Throws core::Error naming `path` on any failure (the target is then untouched).
void writeArchive(const std::string& path, const std::vector<Member>& members);

/// Every member in archive order. Throws core::Error naming `path` and the member for a
/// file that is not such an archive, a truncated one, or anything the limits refuse.
std::vector<Member> readArchive(const std::string& path, const ArchiveLimits& limits = {});

}  // namespace adit::bundle
