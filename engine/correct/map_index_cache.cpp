#include "engine/correct/map_index_cache.hpp"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/point_cloud_file.hpp"

namespace adit::correct {
namespace {

constexpr char kMagic[8] = {'A', 'D', 'I', 'T', 'M', 'I', 'X', '\n'};
constexpr std::uint32_t kLayout = 3;              // bump when MapIndex::write changes
constexpr std::uint32_t kByteOrder = 0x01020304;  // a cache from another byte order is not ours

// The cache's bytes, or nothing when there is none or it cannot be read (then it is rebuilt).
std::string readCache(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  try {
    return core::readFile(path);
  } catch (const core::Error&) {
    return {};
  }
}

// The map file's size and FNV-1a hash over 8-byte words (and the tail bytes): a change
// detector, not a signature. Read in blocks, so a large map is not held in memory for it.
struct FileDigest {
  std::uint64_t size = 0;
  std::uint64_t hash = 14695981039346656037ull;
};

FileDigest digestOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error(path, "", std::filesystem::exists(path) ? "cannot be read" : "no such file");
  constexpr std::uint64_t kPrime = 1099511628211ull;
  FileDigest d;
  std::vector<char> block(1 << 20);  // a multiple of 8: no word straddles two blocks
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    const std::size_t words = n / 8;
    for (std::size_t i = 0; i < words; ++i) {
      std::uint64_t w;
      std::memcpy(&w, block.data() + 8 * i, 8);
      d.hash = (d.hash ^ w) * kPrime;
    }
    for (std::size_t i = 8 * words; i < n; ++i) d.hash = (d.hash ^ static_cast<unsigned char>(block[i])) * kPrime;
    d.size += n;
  }
  if (in.bad()) throw core::Error(path, "byte " + std::to_string(d.size), "cannot be read");
  return d;
}

// What a cache must match: the map's bytes and the settings the planes depend on.
std::string header(const FileDigest& map, const RegistrationParams& p) {
  std::string h(kMagic, sizeof kMagic);
  const auto add = [&h](const auto& v) { h.append(reinterpret_cast<const char*>(&v), sizeof v); };
  add(kLayout), add(kByteOrder);
  add(map.size), add(map.hash);
  add(p.coarse.voxel), add(p.coarse.max_thickness), add(p.fine.voxel), add(p.fine.max_thickness);
  add(static_cast<std::uint8_t>(p.fine.planes == "knn")), add(p.fine.plane_radius);
  add(p.fine.plane_neighbours), add(p.fine.plane_thickness);  // they decide whether knn planes are kept
  return h;
}

}  // namespace

std::string mapIndexCachePath(const std::string& mapPath) { return mapPath + ".adit-index"; }

LoadedMapIndex loadMapIndex(const std::string& mapPath, const RegistrationParams& p, bool useCache) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedMapIndex out;
  out.cache_path = mapIndexCachePath(mapPath);
  out.cache = "off";
  std::string key;
  if (useCache) {
    key = header(digestOf(mapPath), p);
    const std::string cached = readCache(out.cache_path);
    if (cached.empty()) {
      out.cache = "written";
    } else if (cached.compare(0, key.size(), key) != 0) {
      out.cache = "rebuilt (built from another map, other cell settings or another version)";
    } else {
      try {
        out.index =
            std::make_unique<MapIndex>(MapIndex::read(std::string_view(cached).substr(key.size()), p, out.cache_path));
        out.cache = "read";
      } catch (const core::Error& e) {
        out.cache = std::string("rebuilt (") + e.what() + ")";
      }
    }
  }
  if (!out.index) {
    std::size_t dropped = 0;
    const core::PointCloud cloud = io::readPointCloud(mapPath, &dropped);
    out.index = std::make_unique<MapIndex>(cloud, p, mapPath, dropped);
    if (useCache) {
      try {
        core::writeFileAtomic(out.cache_path, [&](std::ostream& s) {
          s.write(key.data(), static_cast<std::streamsize>(key.size()));
          out.index->write(s);
        });
        if (out.cache != "written") out.cache += ", written";
      } catch (const core::Error& e) {
        out.cache = std::string("not written (") + e.what() + ")";
      }
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace adit::correct
