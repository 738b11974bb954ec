#pragma once
// The version history of a map under updates. Layout of a map folder DIR:
//
//   DIR/versions/v0001/map.yaml, map.pgm, version.json   the first map (kind "base")
//   DIR/versions/v0002/map.yaml, map.pgm, version.json,  a merge: its parent, the inputs
//                      update.yaml, update.pgm,          (the update map is kept), the
//                      diff.json, changes.png            transform, the metrics, the diff
//   DIR/versions/v0003/...                               "restore" (a copy of an older
//                                                        version) or "remap" (a fresh full
//                                                        map that starts a new chain)
//   DIR/versions.json                                    index of all versions (derived)
//   DIR/map.yaml, map.pgm                                the current map (a copy)
//
// A version folder is written under a temporary name and renamed into place in one step
// (renameat2 RENAME_NOREPLACE): it appears complete or not at all, and an existing version
// is never overwritten. The newest version is the current one (restoring makes a new
// version, it never rewinds), so no mutable pointer exists besides the derived index and
// the copy of the current map, both rewritten atomically.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"

namespace adit::merge {

struct VersionInfo {
  std::string id;  ///< "v0001"
  int number = 0;
  std::string kind;      ///< base | merge | restore | remap
  std::string parent;    ///< "" for base and remap
  std::string created;   ///< UTC, ISO 8601
  std::string map_hash;  ///< content hash of the map (geometry + cells), FNV-1a 64, hex
  std::string folder;    ///< DIR/versions/<id>
};

/// Content hash of a map: equal maps, equal hashes.
std::string mapHash(const core::GridMap& m);

class VersionStore {
 public:
  explicit VersionStore(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  /// Every version, oldest first. Throws core::Error naming a version.json that cannot be read.
  std::vector<VersionInfo> list() const;
  std::optional<VersionInfo> current() const;
  /// Throws core::Error naming DIR when there is no such version.
  VersionInfo find(const std::string& id) const;
  core::GridMap loadMap(const VersionInfo& v) const;

  /// Writes a new version (the next number). details_json: a JSON object stored as
  /// "details"; extra(folder) may write more files into the folder before it appears.
  VersionInfo add(const std::string& kind, const std::string& parent, const core::GridMap& map,
                  const std::string& detailsJson,
                  const std::function<void(const std::string& folder, const VersionInfo& v)>& extra = {});

  /// Rewrites DIR/versions.json and DIR/map.yaml (+ image) from the current version.
  void publish() const;

 private:
  std::string dir_;
};

}  // namespace adit::merge
