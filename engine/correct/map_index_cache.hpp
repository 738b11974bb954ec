#pragma once
// The global map's index, cached next to the map (MAP.adit-index) so that a second run on
// the same map skips parsing it and building the planes. The cache names the map it was
// built from by size and content hash, and the cell settings it was built with; anything
// else (another map, other voxels, another build's layout, a damaged file) is ignored and
// rebuilt. The cache is written atomically; where the map's folder is not writable the
// run goes on without one and says so.

#include <memory>
#include <string>

#include "engine/correct/correct_params.hpp"
#include "engine/correct/map_index.hpp"

namespace adit::correct {

struct LoadedMapIndex {
  std::unique_ptr<MapIndex> index;
  std::string cache_path;
  /// read | written | off | rebuilt (why) | not written (why)
  std::string cache;
  double seconds = 0;  ///< reading (or parsing and building) and checking, in all
};

/// The path of the cache of mapPath.
std::string mapIndexCachePath(const std::string& mapPath);

/// Reads the index of mapPath from its cache when that is valid, else reads the map,
/// builds the index and (useCache) writes the cache. Errors in the map itself throw
/// core::Error naming the map, as MapIndex does.
LoadedMapIndex loadMapIndex(const std::string& mapPath, const RegistrationParams& p, bool useCache);

}  // namespace adit::correct
