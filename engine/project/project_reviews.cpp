// Project: the reviews of map versions, the zone sets of map ids and the bundles exported.
#include <algorithm>

#include "engine/core/error.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/project/project.hpp"

namespace adit::project {

const review::Review* Project::reviewOf(const std::string& mapId, const std::string& version) const {
  for (const review::Review& r : reviews_)
    if (r.map_id == mapId && r.version == version) return &r;
  return nullptr;
}

review::Review* Project::reviewOf(const std::string& mapId, const std::string& version) {
  return const_cast<review::Review*>(static_cast<const Project*>(this)->reviewOf(mapId, version));
}

review::Review& Project::putReview(review::Review r) {
  const MapRecord* m = map(r.map_id);
  if (!m || !m->version(r.version))
    throw core::Error(file(), "map " + r.map_id + "@" + r.version, "no such map version in the project");
  modified_ = true;
  if (review::Review* old = reviewOf(r.map_id, r.version)) {
    if (old->signoff)
      throw core::Error(file(), "review of " + r.map_id + "@" + r.version,
                        "is signed; a signed review is never replaced (edit the map to make a new version)");
    *old = std::move(r);
    return *old;
  }
  reviews_.push_back(std::move(r));
  return reviews_.back();
}

const ZoneSetRecord* Project::zoneSets(const std::string& mapId) const {
  for (const ZoneSetRecord& z : zones_)
    if (z.map_id == mapId) return &z;
  return nullptr;
}

const ZoneSetVersion& Project::addZoneSet(const std::string& mapId, const std::string& json) {
  auto it = std::find_if(zones_.begin(), zones_.end(), [&](const ZoneSetRecord& z) { return z.map_id == mapId; });
  if (it == zones_.end()) {
    zones_.push_back({mapId, {}});
    it = zones_.end() - 1;
  }
  if (!it->versions.empty() && it->versions.back().json == json) return it->versions.back();
  std::string n = std::to_string(it->versions.size() + 1);
  it->versions.push_back({"z" + std::string(n.size() < 4 ? 4 - n.size() : 0, '0') + n, core::utcNow(), json});
  modified_ = true;
  return it->versions.back();
}

void Project::addBundle(BundleRecord b) {
  bundles_.push_back(std::move(b));
  modified_ = true;
}

}  // namespace adit::project
