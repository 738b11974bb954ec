// exportBundle: the members written into a private temporary folder by the engine's own
// writers, their hashes into the manifest, the manifest signed, all of it one archive.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/bundle/archive.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/bundle/bundle_manifest.hpp"
#include "engine/bundle/masks.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/sha256.hpp"
#include "engine/core/temp_folder.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::bundle {
namespace {

using nlohmann::json;

core::PointCloud voxelised(const core::PointCloud& cloud, double voxel) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(cloud.points.size());
  for (const Eigen::Vector3f& p : cloud.points) pts.push_back(p.cast<double>());
  core::PointCloud out;
  for (const Eigen::Vector3d& p : lio::voxelDownsample(pts, voxel)) out.points.push_back(p.cast<float>());
  return out;
}

}  // namespace

BundleSummary exportBundle(const BundleContents& c, const KeyPair& key, const std::string& outFile) {
  if (!c.review_signed && !c.forced)
    throw core::Error("", c.map_id + "@" + c.map_version,
                      "has no signed review; review and sign it first, or export with --force (the manifest says so)");
  core::TempFolder tmp("adit-bundle");
  // The files, each by the engine's own writer.
  io::writeGridMap(tmp.file("map.yaml"), c.map);
  std::vector<std::string> names = {"map.yaml", "map.pgm"};
  const Masks masks = rasterise(c.zones, c.map);
  for (const std::string& f : writeMasks(tmp.path(), masks)) names.push_back(f);
  core::writeFileAtomic(tmp.file("targets.yaml"), targetsYaml(c.zones));
  names.push_back("targets.yaml");
  core::writeFileAtomic(tmp.file("amcl.yaml"), c.amcl_yaml);
  names.push_back("amcl.yaml");
  if (c.cloud) {
    io::writePointCloud(tmp.file("cloud.pcd"), voxelised(*c.cloud, c.cloud_voxel));
    core::writeFileAtomic(tmp.file("correct.yaml"), c.correct_yaml);
    names.insert(names.end(), {"cloud.pcd", "correct.yaml"});
  }

  std::vector<Member> members;
  BundleSummary s;
  for (const std::string& n : names) {
    Member m{n, core::readFile(tmp.file(n))};
    s.files.push_back({n, m.bytes.size(), core::sha256Hex(m.bytes)});
    members.push_back(std::move(m));
  }
  json j = core::reportHeader(kManifestFormat, kBundleSchemaVersion);
  j["map"] = {{"id", c.map_id},
              {"version", c.map_version},
              {"parent", c.parent},
              {"sha256", c.map_sha256},
              {"width", c.map.width},
              {"height", c.map.height},
              {"resolution", c.map.resolution},
              {"origin", {c.map.origin.x, c.map.origin.y, 0.0}}};
  json logs = json::array();
  for (const auto& [path, sha] : c.logs) logs.push_back({{"path", path}, {"sha256", sha}});
  j["sources"] = {{"logs", logs}, {"provenance", c.provenance_json.empty() ? json() : json::parse(c.provenance_json)}};
  j["parameters"] = {{"amcl", {{"file", "amcl.yaml"}, {"source", c.amcl_source}}},
                     {"runs", c.runs_json.empty() ? json::array() : json::parse(c.runs_json)}};
  j["review"] = c.review_json.empty() ? json() : json::parse(c.review_json);
  j["review_signed"] = c.review_signed;
  j["forced"] = c.forced;
  if (c.forced) j["forced_reason"] = c.force_reason;
  // A demo key proves nothing about who exported the bundle: a vehicle's loader should refuse it.
  j["signing"] = {{"key_id", key.pub.id()}, {"key_name", key.pub.name}, {"demo_key", c.demo_key}};
  j["layers"] = {
      {"zone_set", c.zone_set},
      {"keepout_zones",
       std::count_if(c.zones.zones.begin(), c.zones.zones.end(), [](const Zone& z) { return z.type == "keepout"; })},
      {"speed_zones",
       std::count_if(c.zones.zones.begin(), c.zones.zones.end(), [](const Zone& z) { return z.type == "speed"; })},
      {"targets", c.zones.targets.size()},
      {"keepout_filter", {{"type", masks.keepout_info.type}, {"mask", masks.has_keepout ? "keepout_mask.yaml" : ""}}},
      {"speed_filter",
       {{"type", masks.speed_info.type},
        {"base", masks.speed_info.base},
        {"multiplier", masks.speed_info.multiplier},
        {"mask", masks.has_speed ? "speed_mask.yaml" : ""}}}};
  j["drone"] =
      c.cloud ? json{{"cloud", "cloud.pcd"}, {"voxel_m", c.cloud_voxel}, {"correction", "correct.yaml"}} : json();
  json files = json::array();
  for (const BundleFile& f : s.files) files.push_back({{"path", f.name}, {"size", f.size}, {"sha256", f.sha256}});
  j["files"] = files;
  const std::string manifest = j.dump(2) + "\n";
  const json sig = {{"algorithm", "ed25519"},
                    {"key_id", key.pub.id()},
                    {"public_key", key.pub.text()},
                    {"signature", signHex(key, manifest)}};
  members.insert(members.begin(), {{kManifestName, manifest}, {kSignatureName, sig.dump(2) + "\n"}});
  writeArchive(outFile, members);
  BundleSummary out = summaryOf(j, outFile);
  out.key_id = key.pub.id();
  std::error_code ec;
  out.bytes = std::filesystem::file_size(outFile, ec);
  return out;
}

}  // namespace adit::bundle
