#pragma once
// A vehicle map bundle: one file (tar + zstd) that a loader, a truck or a drone loads, holding
// exactly the map an engineer reviewed, and a way for the vehicle to prove it:
//
//   manifest.json   schema version; map id and version (VDA 5050's mapId / mapVersion),
//                   parent, creation time, tool; the source logs with their hashes and the
//                   provenance; the review and its sign-off (or that export was forced);
//                   every other file with its size and SHA-256
//   manifest.sig    Ed25519 signature of manifest.json's bytes, with the key id
//   map.yaml/.pgm   the AMCL-ready grid (trinary, map_server / nav2 semantics)
//   keepout_mask.yaml/.pgm, speed_mask.yaml/.png, filter_info.yaml   nav2 costmap-filter masks
//   targets.yaml    named target poses
//   amcl.yaml       the AMCL parameters the vehicle localizes with
//   cloud.pcd, correct.yaml   drone bundles: the voxelised global map and correction parameters
//
// exportBundle refuses a version without a signed review unless forced (the manifest says
// so); verifyBundle checks everything a vehicle should before trusting the file and names the
// first problem; extractBundle verifies and writes the files into a folder.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/bundle/keys.hpp"
#include "engine/bundle/zones.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/core/point_cloud.hpp"

namespace adit::bundle {

constexpr int kBundleSchemaVersion = 1;

/// What goes in, as the project layer gathers it.
struct BundleContents {
  std::string map_id, map_version, parent;  ///< "zone", "v0002", "v0001"
  std::string map_sha256;                   ///< the version's content hash in the project
  core::GridMap map;
  std::vector<std::pair<std::string, std::string>> logs;  ///< source logs: path, SHA-256
  std::string provenance_json;                            ///< the provenance tree (JSON object)
  std::string runs_json;    ///< the runs behind it with their parameters (JSON array), "" for none
  std::string review_json;  ///< the review (JSON object), "" when none
  bool review_signed = false;
  bool forced = false;       ///< exported without a signed review, on purpose
  std::string force_reason;  ///< why, as the engineer gave it ("" when not said)
  bool demo_key = false;     ///< signed with a demo key made inside a project (the manifest says so)
  ZoneSet zones;
  std::string zone_set;  ///< its version in the project ("z0001"), "" when none
  std::string amcl_yaml, amcl_source;
  const core::PointCloud* cloud = nullptr;  ///< drone projects
  double cloud_voxel = 0.2;                 ///< [m]
  std::string correct_yaml;
};

struct BundleFile {
  std::string name;
  std::uint64_t size = 0;
  std::string sha256;
};

struct BundleSummary {
  std::string file;
  std::string map_id, map_version, parent, created, tool, key_id;
  bool review_signed = false, forced = false;
  std::string force_reason;
  bool demo_key = false;  ///< the manifest says it was signed with a demo key
  std::string signed_by;  ///< the reviewer, when signed
  std::vector<BundleFile> files;
  std::uint64_t bytes = 0;  ///< the bundle file's size
  int width = 0, height = 0;
  double resolution = 0;
};

/// Writes `outFile` atomically. Throws core::Error when the review is not signed and not
/// forced, and for anything that cannot be written.
BundleSummary exportBundle(const BundleContents& contents, const KeyPair& key, const std::string& outFile);

/// Checks the signature against `trusted`, every hash and size, that no file is outside the
/// manifest, the schema version, that the map loads with map_server semantics and that the
/// masks have the map's geometry. Throws core::Error naming the bundle and the first problem.
BundleSummary verifyBundle(const std::string& file, const PublicKey& trusted);

/// One of verifyBundle's checks, as the studio's verify dialog lists them.
struct BundleCheck {
  std::string name;    ///< "signed with the trusted key"
  std::string status;  ///< passed | failed | not checked
  std::string detail;  ///< what passed (the key id, the file count), or the failure's message
};

/// verifyBundle's checks one by one: those passed, the first that failed (with the message
/// verifyBundle throws), the rest not checked. Never throws for a bad bundle; `summary` gets
/// the summary when every check passed.
std::vector<BundleCheck> checkBundle(const std::string& file, const PublicKey& trusted,
                                     BundleSummary* summary = nullptr);

/// The manifest's summary without checking the signature (`adit bundle show`); hashes are
/// not checked either.
BundleSummary readBundleSummary(const std::string& file);

/// verifyBundle, then the files into `dir` (created); returns the summary.
BundleSummary extractBundle(const std::string& file, const PublicKey& trusted, const std::string& dir);

/// A few lines for a terminal.
std::string bundleSummaryText(const BundleSummary& s);

}  // namespace adit::bundle
