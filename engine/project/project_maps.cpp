// Project: map versions. A version points at a file inside the project (a run's output,
// or a copy of a map brought in from outside); restoring makes a new version that points
// at an older one's file, so history only grows.
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/project/project.hpp"

namespace adit::project {
namespace fs = std::filesystem;

const MapVersion* MapRecord::version(const std::string& vid) const {
  for (const MapVersion& v : versions)
    if (v.id == vid) return &v;
  return nullptr;
}

const MapRecord* Project::map(const std::string& id) const {
  for (const MapRecord& m : maps_)
    if (m.id == id) return &m;
  return nullptr;
}

std::optional<std::pair<const MapRecord*, const MapVersion*>> Project::mapVersionOf(const std::string& path) const {
  const std::string stored = storedPath(path);
  // Newest first: after a restore, the file is the restored (current) version.
  for (const MapRecord& m : maps_)
    for (auto v = m.versions.rbegin(); v != m.versions.rend(); ++v)
      if (v->path == stored) return std::make_pair(&m, &*v);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  const std::string h = hashOf(path);
  for (const MapRecord& m : maps_)
    for (auto v = m.versions.rbegin(); v != m.versions.rend(); ++v)
      if (v->sha256 == h) return std::make_pair(&m, &*v);
  return std::nullopt;
}

const MapVersion& Project::addMapVersion(const std::string& id, ArtifactKind kind, MapVersion v) {
  auto it = std::find_if(maps_.begin(), maps_.end(), [&](const MapRecord& m) { return m.id == id; });
  if (it == maps_.end()) {
    maps_.push_back({id, kind, {}});
    it = maps_.end() - 1;
  } else if (it->kind != kind) {
    throw core::Error(file(), "map '" + id + "'",
                      std::string("holds ") + toString(it->kind) + " versions, not a " + toString(kind));
  }
  std::string n = std::to_string(it->versions.size() + 1);
  v.id = "v" + std::string(n.size() < 4 ? 4 - n.size() : 0, '0') + n;
  if (v.created.empty()) v.created = core::utcNow();
  v.details = v.details.empty() ? "{}" : nlohmann::json::parse(v.details).dump();  // as project.json will hold it
  it->versions.push_back(std::move(v));
  modified_ = true;
  return it->versions.back();
}

const MapVersion& Project::restoreMapVersion(const std::string& id, const std::string& versionId) {
  const MapRecord* m = map(id);
  if (!m) throw core::Error(file(), "map '" + id + "'", "no such map in the project");
  const MapVersion* from = m->version(versionId);
  if (!from) throw core::Error(file(), "map '" + id + "'", "has no version " + versionId);
  MapVersion v;
  v.operation = "restore";
  v.parent = m->current().id;
  v.path = from->path;
  v.sha256 = from->sha256;
  v.details = nlohmann::json{{"restored_from", from->id}}.dump();
  return addMapVersion(id, m->kind, std::move(v));
}

const MapVersion& Project::importMap(const std::string& id, const std::string& path) {
  const ArtifactKind kind = artifactKindOf(path);
  if (kind != ArtifactKind::GridMap && kind != ArtifactKind::Cloud)
    throw core::Error(path, "", "is neither a grid map (map_server YAML) nor a point cloud (.pcd, .ply)");
  const MapRecord* m = map(id);
  std::string n = std::to_string((m ? m->versions.size() : 0) + 1);
  const std::string vid = "v" + std::string(n.size() < 4 ? 4 - n.size() : 0, '0') + n;
  // The map is copied in, so that the version cannot change under the project: into a
  // partial folder first, renamed to the version's once every file is there, so that a copy
  // cut short (a kill, a full disk) leaves no version folder and does not block the next one.
  const fs::path dir = fs::path(folder_) / "maps" / id / vid;
  const fs::path partial = fs::path(dir.string() + ".partial");
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    // A folder no version records is what an import killed between the copy and the save left:
    // set aside (nothing is deleted), so that it does not block this import.
    bool recorded = false;
    for (const MapVersion& v : m ? m->versions : std::vector<MapVersion>{})
      recorded = recorded || fs::path(absolutePath(v.path)).parent_path() == dir;
    if (recorded) throw core::Error(dir.string(), "", "exists already; the project's maps folder was edited");
    fs::path aside;
    for (int k = 1; aside.empty() || fs::exists(aside, ec); ++k)
      aside = fs::path(dir.string() + ".unrecorded-" + std::to_string(k));
    fs::rename(dir, aside, ec);
    if (ec) throw core::Error(dir.string(), "", "exists already and cannot be set aside: " + ec.message());
  }
  fs::remove_all(partial, ec);  // what an import cut short left
  core::createFolder(partial.string());
  std::string copied;
  for (const std::string& f : artifactFiles(path)) {
    const fs::path to = partial / fs::path(f).filename();
    fs::copy_file(f, to, ec);
    if (ec) {
      fs::remove_all(partial, ec);
      throw core::Error(f, "", "cannot be copied into the project: " + ec.message());
    }
    if (copied.empty()) copied = (dir / fs::path(f).filename()).string();
  }
  fs::rename(partial, dir, ec);
  if (ec) throw core::Error(dir.string(), "", "cannot be made from the copied files: " + ec.message());
  MapVersion v;
  v.operation = m ? "remap" : "import";
  v.parent = "";
  v.path = storedPath(copied);
  v.sha256 = hashOf(copied);
  v.details = nlohmann::json{{"source", fs::absolute(path).lexically_normal().string()}}.dump();
  return addMapVersion(id, kind, std::move(v));
}

}  // namespace adit::project
