#include "engine/io/bag_format.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include "engine/core/error.hpp"

namespace adit::io::detail {
namespace {

constexpr char kMagic200[] = "#ROSBAG V2.0\n";
constexpr char kMagic102[] = "#ROSBAG V1.2\n";
constexpr std::size_t kMagicSize = 13;
constexpr std::uint8_t kOpBagHeader = 0x03, kOpIndexData = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                       kOpConnection = 0x07;
constexpr std::uint32_t kMaxHeader = 1u << 24;  // record headers are small; more means garbage

struct Corrupt {
  std::string reason;
};

using Fields = std::map<std::string, std::string>;

class Reader {
 public:
  Reader(std::istream& in, std::uint64_t size) : in_(in), size_(size) {}

  void seek(std::uint64_t pos) {
    if (pos > size_) throw Corrupt{"offset " + std::to_string(pos) + " is past the end of the file"};
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(pos));
    pos_ = pos;
  }
  std::uint64_t pos() const { return pos_; }
  std::uint64_t size() const { return size_; }

  void read(char* out, std::uint64_t n, const char* what) {
    if (pos_ + n > size_) {
      throw Corrupt{std::string("the file ends inside ") + what + " at byte " + std::to_string(pos_) + " of " +
                    std::to_string(size_)};
    }
    in_.read(out, static_cast<std::streamsize>(n));
    if (!in_) throw Corrupt{std::string("read error in ") + what};
    pos_ += n;
  }
  std::uint32_t u32(const char* what) {
    unsigned char b[4];
    read(reinterpret_cast<char*>(b), 4, what);
    return b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
  }

  /// Reads one record header; leaves the position at the data, whose length goes to *data_len.
  Fields header(std::uint32_t* data_len, const char* what) {
    const std::uint32_t len = u32(what);
    if (len > kMaxHeader) throw Corrupt{std::string(what) + " has an implausible header length " + std::to_string(len)};
    const Fields fields = dataFields(len, what);
    *data_len = u32(what);
    if (pos_ + *data_len > size_) {
      throw Corrupt{std::string("the file ends inside ") + what + " (" + std::to_string(*data_len) +
                    " data bytes at byte " + std::to_string(pos_) + " of " + std::to_string(size_) + ")"};
    }
    return fields;
  }

  /// Reads `n` bytes of "length, name=value" fields: a record header, or a connection
  /// record's data (its connection header, which rosbag parses without checking the lengths).
  Fields dataFields(std::uint64_t n, const char* what) {
    std::string bytes(n, '\0');
    read(bytes.data(), n, what);
    Fields fields;
    for (std::size_t i = 0; i < bytes.size();) {
      if (i + 4 > bytes.size()) throw Corrupt{std::string("malformed header field in ") + what};
      std::uint32_t flen = 0;
      std::memcpy(&flen, bytes.data() + i, 4);  // little-endian hosts only (x86, arm64)
      i += 4;
      if (flen > bytes.size() - i) throw Corrupt{std::string("malformed header field in ") + what};
      const std::string field = bytes.substr(i, flen);
      i += flen;
      const auto eq = field.find('=');
      if (eq == std::string::npos) throw Corrupt{std::string("header field without '=' in ") + what};
      fields[field.substr(0, eq)] = field.substr(eq + 1);
    }
    return fields;
  }

  void skip(std::uint64_t n) { seek(pos_ + n); }

 private:
  std::istream& in_;
  std::uint64_t size_;
  std::uint64_t pos_ = 0;
};

template <class T>
T field(const Fields& f, const char* name, const char* what) {
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != sizeof(T)) {
    throw Corrupt{std::string(what) + " has no valid '" + name + "' field"};
  }
  T v;
  std::memcpy(&v, it->second.data(), sizeof(T));
  return v;
}

std::uint8_t op(const Fields& f, const char* what) { return field<std::uint8_t>(f, "op", what); }

std::string printable(const std::string& bytes) {
  std::string out;
  for (char c : bytes) out += (c >= 32 && c < 127) ? c : '.';
  return out;
}

// The records inside an uncompressed chunk (connection records, whose data is a header too,
// and messages), each within the chunk. Returns where they start, relative to the chunk's data.
std::set<std::uint64_t> chunkRecords(Reader& r, std::uint64_t len, std::uint64_t chunk_pos) {
  std::set<std::uint64_t> starts;
  const std::uint64_t begin = r.pos(), end = begin + len;
  while (r.pos() < end) {
    const std::uint64_t at = r.pos();
    const std::string what =
        "the record at byte " + std::to_string(at - begin) + " of the chunk at byte " + std::to_string(chunk_pos);
    std::uint32_t data_len = 0;
    const Fields f = r.header(&data_len, what.c_str());
    if (r.pos() + data_len > end) throw Corrupt{what + " runs past the end of its chunk"};
    if (f.count("op") && op(f, what.c_str()) == kOpConnection)
      r.dataFields(data_len, what.c_str());
    else
      r.skip(data_len);
    starts.insert(at - begin);
  }
  return starts;
}

// A compressed chunk's records, after decompressing it as rosbag will. `decompress` fills
// `out` (sized to what the chunk claims) and says whether it gave exactly that many bytes.
// Nothing when it does not decompress: rosbag refuses it then, naming the message that needs it.
using Decompress = bool (*)(std::string& in, std::string& out);
std::optional<std::set<std::uint64_t>> packedChunkRecords(Reader& r, std::uint32_t data_len, std::uint32_t size,
                                                          std::uint64_t pos, const std::string& where,
                                                          Decompress decompress) {
  std::string packed(data_len, '\0');
  r.read(packed.data(), data_len, where.c_str());
  std::string unpacked(size, '\0');
  if (!decompress(packed, unpacked)) return std::nullopt;
  std::istringstream in(unpacked);
  Reader chunk(in, size);
  return chunkRecords(chunk, size, pos);
}

// Both libraries take non-const input buffers; the sizes fit (a chunk's are 32-bit fields).
bool lz4Decompress(std::string& in, std::string& out) {
  unsigned int n = static_cast<unsigned int>(out.size());
  return roslz4_buffToBuffDecompress(in.data(), static_cast<unsigned int>(in.size()), out.data(), &n) == ROSLZ4_OK &&
         n == out.size();
}

bool bz2Decompress(std::string& in, std::string& out) {
  unsigned int n = static_cast<unsigned int>(out.size());
  return BZ2_bzBuffToBuffDecompress(out.data(), &n, in.data(), static_cast<unsigned int>(in.size()), 0, 0) == BZ_OK &&
         n == out.size();
}

// The size a compressed chunk claims is bounded before anything is allocated for it: LZ4
// expands at most 255 times; BZ2 far more, so a stated limit instead (rosbag writes chunks of
// 768 KiB by default; a chunk of more than 1 GiB is not one rosbag wrote).
constexpr std::uint32_t kMaxBz2Chunk = 1u << 30;

std::optional<std::set<std::uint64_t>> lz4ChunkRecords(Reader& r, std::uint32_t data_len, std::uint32_t size,
                                                       std::uint64_t pos) {
  const std::string where = "the LZ4 chunk at byte " + std::to_string(pos);
  if (size > 255ull * data_len + 65536)
    throw Corrupt{where + " claims " + std::to_string(size) + " bytes from " + std::to_string(data_len)};
  return packedChunkRecords(r, data_len, size, pos, where, lz4Decompress);
}

std::optional<std::set<std::uint64_t>> bz2ChunkRecords(Reader& r, std::uint32_t data_len, std::uint32_t size,
                                                       std::uint64_t pos) {
  const std::string where = "the BZ2 chunk at byte " + std::to_string(pos);
  if (size > kMaxBz2Chunk)
    throw Corrupt{where + " claims " + std::to_string(size) + " bytes uncompressed, more than the " +
                  std::to_string(kMaxBz2Chunk) + " a chunk may hold"};
  return packedChunkRecords(r, data_len, size, pos, where, bz2Decompress);
}

// A chunk's contents (uncompressed, or LZ4 or BZ2 that decompresses) and the index data
// records after it: every message offset lies at a record of the chunk (inside its size
// otherwise). rosbag follows these offsets into its chunk buffer without checking them.
void checkChunk(Reader& r, const Fields& chunk, std::uint32_t data_len, std::uint64_t pos, std::uint64_t index_pos) {
  const std::string compression = chunk.at("compression");
  const std::uint32_t size = field<std::uint32_t>(chunk, "size", "a chunk");
  std::optional<std::set<std::uint64_t>> starts;
  if (compression == "none") {
    if (size != data_len) throw Corrupt{"the uncompressed chunk at byte " + std::to_string(pos) + " has a wrong size"};
    starts = chunkRecords(r, data_len, pos);
  } else if (compression == "lz4") {
    starts = lz4ChunkRecords(r, data_len, size, pos);
  } else if (compression == "bz2") {
    starts = bz2ChunkRecords(r, data_len, size, pos);
  } else {
    r.skip(data_len);
  }
  while (r.pos() < index_pos) {
    const std::string what = "the index data record at byte " + std::to_string(r.pos());
    std::uint32_t len = 0;
    const Fields f = r.header(&len, what.c_str());
    if (op(f, what.c_str()) != kOpIndexData) break;
    const auto count = field<std::uint32_t>(f, "count", what.c_str());
    if (field<std::uint32_t>(f, "ver", what.c_str()) != 1 || std::uint64_t{count} * 12 != len)
      throw Corrupt{what + " has " + std::to_string(len) + " bytes for " + std::to_string(count) + " entries"};
    for (std::uint32_t i = 0; i < count; ++i) {
      r.skip(8);  // the message's time
      const std::uint32_t offset = r.u32(what.c_str());
      if (starts ? !starts->count(offset) : offset >= size)
        throw Corrupt{what + " points at byte " + std::to_string(offset) + " of the chunk at byte " +
                      std::to_string(pos) + ", where no message record starts"};
    }
  }
}

void scan200(Reader& r, BagLayout& layout) {
  std::uint32_t data_len = 0;
  const Fields head = r.header(&data_len, "the file header");
  if (op(head, "the file header") != kOpBagHeader) throw Corrupt{"the first record is not a file header"};
  const auto index_pos = field<std::uint64_t>(head, "index_pos", "the file header");
  layout.connection_count = field<std::uint32_t>(head, "conn_count", "the file header");
  layout.chunk_count = field<std::uint32_t>(head, "chunk_count", "the file header");
  if (index_pos == 0) throw Corrupt{"it has no index: the recording was not closed; `rosbag reindex` may recover it"};
  if (index_pos >= layout.file_size) {
    throw Corrupt{"the index should start at byte " + std::to_string(index_pos) + " but the file has " +
                  std::to_string(layout.file_size) + " bytes"};
  }
  r.seek(index_pos);
  for (std::uint32_t i = 0; i < layout.connection_count; ++i) {
    if (op(r.header(&data_len, "a connection record"), "a connection record") != kOpConnection) {
      throw Corrupt{"expected " + std::to_string(layout.connection_count) + " connection records in the index"};
    }
    r.dataFields(data_len, "the connection header of a connection record");
  }
  std::vector<std::uint64_t> chunk_positions;
  for (std::uint32_t i = 0; i < layout.chunk_count; ++i) {
    const Fields info = r.header(&data_len, "a chunk info record");
    if (op(info, "a chunk info record") != kOpChunkInfo) {
      throw Corrupt{"expected " + std::to_string(layout.chunk_count) + " chunk info records in the index"};
    }
    chunk_positions.push_back(field<std::uint64_t>(info, "chunk_pos", "a chunk info record"));
    r.skip(data_len);
  }
  bool seen[3] = {false, false, false};
  for (std::uint64_t pos : chunk_positions) {
    r.seek(pos);
    const Fields chunk = r.header(&data_len, "a chunk");
    if (op(chunk, "a chunk") != kOpChunk) throw Corrupt{"no chunk at byte " + std::to_string(pos)};
    const auto it = chunk.find("compression");
    const std::string c = it == chunk.end() ? "" : it->second;
    if (c == "none")
      seen[0] = true;
    else if (c == "lz4")
      seen[1] = true;
    else if (c == "bz2")
      seen[2] = true;
    else
      throw Corrupt{"chunk at byte " + std::to_string(pos) + " has unknown compression '" + printable(c) + "'"};
    checkChunk(r, chunk, data_len, pos, index_pos);
  }
  const char* names[3] = {"none", "lz4", "bz2"};
  for (int i = 0; i < 3; ++i) {
    if (seen[i]) layout.compressions.push_back(names[i]);
  }
}

// Version 1.2 bags are a sequence of records (file header, message definitions, messages,
// index records) with no chunks. Walking their headers bounds every length rosbag will
// read by the file (Reader::header), before rosbag allocates for one.
void scan102(Reader& r) {
  std::uint32_t data_len = 0;
  const Fields head = r.header(&data_len, "the file header");
  if (op(head, "the file header") != kOpBagHeader) throw Corrupt{"the first record is not a file header"};
  r.skip(data_len);
  for (std::uint64_t record = 1; r.pos() < r.size(); ++record) {
    const std::string what = "record " + std::to_string(record) + " (byte " + std::to_string(r.pos()) + ")";
    r.header(&data_len, what.c_str());
    r.skip(data_len);
  }
}

}  // namespace

BagLayout checkBagLayout(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw core::Error(path, "", "no such file");
  if (fs::is_directory(path, ec)) throw core::Error(path, "", "not a ROS1 bag (it is a folder)");
  BagLayout layout;
  layout.file_size = fs::file_size(path, ec);
  if (ec) throw core::Error(path, "", "cannot be read: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error(path, "", "cannot be read");
  Reader r(in, layout.file_size);
  std::string magic(std::min<std::uint64_t>(kMagicSize, layout.file_size), '\0');
  try {
    r.read(magic.data(), magic.size(), "the magic line");
  } catch (const Corrupt& c) {
    throw core::Error(path, "", "cannot be read: " + c.reason);
  }
  if (magic == kMagic102) {
    layout.version = "1.2";
    layout.compressions = {"none"};
    try {
      scan102(r);
    } catch (const Corrupt& c) {
      throw core::Error(path, "", "truncated or corrupt bag (" + c.reason + ")");
    }
    return layout;
  }
  if (magic != kMagic200) {
    if (layout.file_size == 0) throw core::Error(path, "", "not a ROS1 bag (the file is empty)");
    if (std::string(kMagic200).rfind(magic, 0) == 0) {
      throw core::Error(path, "",
                        "truncated or corrupt bag (the file has only " + std::to_string(layout.file_size) + " bytes)");
    }
    if (magic.rfind("#ROSBAG", 0) == 0) {
      throw core::Error(path, "", "not a ROS1 bag (unsupported version line '" + printable(magic) + "')");
    }
    throw core::Error(path, "", "not a ROS1 bag (it starts with '" + printable(magic) + "', not '#ROSBAG V2.0')");
  }
  layout.version = "2.0";
  try {
    scan200(r, layout);
  } catch (const Corrupt& c) {
    throw core::Error(path, "", "truncated or corrupt bag (" + c.reason + ")");
  }
  if (layout.compressions.empty()) layout.compressions = {"none"};
  return layout;
}

}  // namespace adit::io::detail
