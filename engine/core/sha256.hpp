#pragma once
// SHA-256 content hashes (libsodium), as lowercase hex: of bytes, of a file (streamed in
// 1 MiB blocks, so a multi-gigabyte log never sits in memory), and of several files in
// order (a map's YAML with its image). Projects record these to tie every artifact to the
// logs it came from; bundles sign them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace adit::core {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::string_view bytes);
  /// Streams a file in; throws core::Error naming it if it cannot be read. Returns its size.
  std::uint64_t updateFile(const std::string& path);
  /// The digest as 64 hex digits; the object is spent afterwards.
  std::string hex();

 private:
  alignas(64) unsigned char state_[256];  // crypto_hash_sha256_state, kept opaque here
};

std::string sha256Hex(std::string_view bytes);
/// Throws core::Error naming the file if it cannot be read.
std::string sha256OfFile(const std::string& path);
/// The files' bytes in order, as one stream.
std::string sha256OfFiles(const std::vector<std::string>& paths);

}  // namespace adit::core
