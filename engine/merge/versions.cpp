#include "engine/merge/versions.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::merge {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string idOf(int n) { return fmt::format("v{:04d}", n); }

VersionInfo readInfo(const std::string& folder) {
  const std::string path = folder + "/version.json";
  json j;
  try {
    j = json::parse(core::readFile(path));
  } catch (const json::exception& e) {
    throw core::Error(path, "", std::string("is not valid JSON (") + e.what() + ")");
  }
  VersionInfo v;
  try {
    v.id = j.at("id").get<std::string>();
    v.number = j.at("number").get<int>();
    v.kind = j.at("kind").get<std::string>();
    v.parent = j.at("parent").get<std::string>();
    v.created = j.value("created", "");
    v.map_hash = j.value("map_hash", "");
  } catch (const json::exception& e) {
    throw core::Error(path, "", std::string("misses a field of a version (") + e.what() + ")");
  }
  v.folder = folder;
  return v;
}

}  // namespace

std::string mapHash(const core::GridMap& m) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  mix(&m.width, sizeof m.width);
  mix(&m.height, sizeof m.height);
  // Geometry to 1e-6 m: a map read back from YAML keeps its printed digits.
  const long long g[3] = {std::llround(m.resolution * 1e6), std::llround(m.origin.x * 1e6),
                          std::llround(m.origin.y * 1e6)};
  mix(g, sizeof g);
  mix(m.cells.data(), m.cells.size());
  return fmt::format("{:016x}", h);
}

std::vector<VersionInfo> VersionStore::list() const {
  std::vector<VersionInfo> out;
  const fs::path root = fs::path(dir_) / "versions";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.size() != 5 || name[0] != 'v' ||
        !std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;  // temporary folders of an interrupted write, other files
    out.push_back(readInfo(e.path().string()));
  }
  std::sort(out.begin(), out.end(), [](const VersionInfo& a, const VersionInfo& b) { return a.number < b.number; });
  return out;
}

std::optional<VersionInfo> VersionStore::current() const {
  auto all = list();
  if (all.empty()) return std::nullopt;
  return all.back();
}

VersionInfo VersionStore::find(const std::string& id) const {
  std::string known;
  for (const auto& v : list()) {
    if (v.id == id) return v;
    known += (known.empty() ? "" : ", ") + v.id;
  }
  throw core::Error(dir_, "version '" + id + "'",
                    "does not exist (versions: " + (known.empty() ? std::string("none") : known) + ")");
}

core::GridMap VersionStore::loadMap(const VersionInfo& v) const { return io::readGridMap(v.folder + "/map.yaml").map; }

VersionInfo VersionStore::add(const std::string& kind, const std::string& parent, const core::GridMap& map,
                              const std::string& detailsJson,
                              const std::function<void(const std::string&, const VersionInfo&)>& extra) {
  const fs::path root = fs::path(dir_) / "versions";
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw core::Error(root.string(), "", "cannot be created (" + ec.message() + ")");
  const auto all = list();
  VersionInfo v;
  v.number = all.empty() ? 1 : all.back().number + 1;
  v.id = idOf(v.number);
  v.kind = kind;
  v.parent = parent;
  v.created = core::utcNow();
  const fs::path tmp = root / (".tmp-" + v.id + "-" + std::to_string(::getpid()));
  fs::remove_all(tmp, ec);
  fs::create_directory(tmp, ec);
  if (ec) throw core::Error(tmp.string(), "", "cannot be created (" + ec.message() + ")");
  const fs::path final = root / v.id;
  try {
    io::writeGridMap((tmp / "map.yaml").string(), map);
    v.map_hash = mapHash(io::readGridMap((tmp / "map.yaml").string()).map);  // what a reader gets back
    if (extra) extra(tmp.string(), v);
    json j = core::reportHeader("adit-map-version", 1);
    j.update({{"id", v.id},
              {"number", v.number},
              {"kind", v.kind},
              {"parent", v.parent},
              {"created", v.created},
              {"map", "map.yaml"},
              {"map_hash", v.map_hash}});
    j["details"] = detailsJson.empty() ? json::object() : json::parse(detailsJson);
    core::writeFileAtomic((tmp / "version.json").string(), j.dump(2) + "\n");
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final.c_str(), RENAME_NOREPLACE) != 0)
      throw core::Error(
          final.string(), "",
          std::string("cannot be created (") + std::strerror(errno) + "); versions are never overwritten");
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  v.folder = final.string();
  return v;
}

void VersionStore::publish() const {
  const auto all = list();
  json index = json::array();
  for (const auto& v : all)
    index.push_back({{"id", v.id},
                     {"kind", v.kind},
                     {"parent", v.parent},
                     {"created", v.created},
                     {"map", "versions/" + v.id + "/map.yaml"},
                     {"map_hash", v.map_hash}});
  json j = core::reportHeader("adit-map-versions", 1);
  j.update({{"current", all.empty() ? "" : all.back().id}, {"versions", index}});
  if (!all.empty()) io::writeGridMap(dir_ + "/map.yaml", loadMap(all.back()));
  core::writeFileAtomic(dir_ + "/versions.json", j.dump(2) + "\n");
}

}  // namespace adit::merge
