#include "engine/merge/merge_history.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::merge {

std::string versionListText(const VersionStore& store) {
  const auto all = store.list();
  if (all.empty()) return store.dir() + ": no versions\n";
  std::string out;
  for (const auto& v : all)
    out += v.id + "  " + v.kind + (v.parent.empty() ? "" : " of " + v.parent) + "  " + v.created + "  " + v.folder +
           "/map.yaml" + (&v == &all.back() ? "  (current)" : "") + "\n";
  return out;
}

VersionInfo restoreVersion(VersionStore& store, const std::string& id) {
  const auto cur = store.current();
  if (!cur) throw core::Error(store.dir(), "", "has no versions to restore");
  const VersionInfo from = store.find(id);
  const VersionInfo v =
      store.add("restore", cur->id, store.loadMap(from), nlohmann::json({{"restored_from", from.id}}).dump());
  store.publish();
  return v;
}

VersionInfo remapVersion(VersionStore& store, const std::string& mapPath) {
  const auto cur = store.current();
  const io::LoadedMap m = io::readGridMap(mapPath);
  const nlohmann::json details = {{"input", mapPath}, {"map_hash", mapHash(m.map)}, {"replaces", cur ? cur->id : ""}};
  const VersionInfo v = store.add("remap", "", m.map, details.dump());
  store.publish();
  return v;
}

}  // namespace adit::merge
