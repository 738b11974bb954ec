// Reading bundles: verify (everything a vehicle checks before it trusts a bundle), the
// summary, and extraction into a folder.
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <set>

#include "engine/bundle/archive.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/bundle/bundle_manifest.hpp"
#include "engine/bundle/manifest_fields.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/sha256.hpp"
#include "engine/core/temp_folder.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::bundle {
namespace {

using nlohmann::json;

const Member* find(const std::vector<Member>& members, const std::string& name) {
  for (const Member& m : members)
    if (m.name == name) return &m;
  return nullptr;
}

json parsed(const std::string& bytes, const std::string& file, const std::string& member) {
  try {
    return json::parse(bytes);
  } catch (const json::parse_error& e) {
    throw core::Error(file, member, "not valid JSON (byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception& e) {  // a number no double holds: out_of_range.406
    throw core::Error(file, member, std::string("not valid JSON: ") + e.what());
  }
}

// The checks in the order verified() makes them; checkBundle lists them one by one.
constexpr const char* kChecks[] = {
    "archive readable (tar + zstd)",  "manifest and signature present",   "signed with the trusted key",
    "manifest matches its signature", "manifest schema version",          "every file's size and SHA-256",
    "no file outside the manifest",   "map loads as map_server loads it", "masks on the map's geometry"};
constexpr std::size_t kCheckCount = sizeof(kChecks) / sizeof(kChecks[0]);

struct Checks {
  std::vector<BundleCheck>* out = nullptr;
  void pass(std::string detail) const {
    if (out && out->size() < kCheckCount) out->push_back({kChecks[out->size()], "passed", std::move(detail)});
  }
};

// The whole check; returns the manifest. `c` hears of each check passed.
json verified(const std::string& file, const std::vector<Member>& members, const PublicKey& trusted,
              const Checks& c = {}) {
  const Member* manifest = find(members, kManifestName);
  const Member* sig = find(members, kSignatureName);
  if (!manifest) throw core::Error(file, "", "has no manifest.json (not an Adit bundle)");
  if (!sig) throw core::Error(file, "", "has no manifest.sig: the bundle is not signed");
  c.pass("");
  const json s = parsed(sig->bytes, file, kSignatureName);
  const ManifestFields sf(file, kSignatureName);
  if (!s.is_object() || sf.text(s, "", "algorithm") != "ed25519" || !s.contains("signature") ||
      !s["signature"].is_string())
    throw core::Error(file, kSignatureName, "is not an Ed25519 signature");
  if (sf.text(s, "", "key_id") != trusted.id() || sf.text(s, "", "public_key") != trusted.text())
    throw core::Error(file, kSignatureName,
                      "was signed with key " + sf.text(s, "", "key_id", "?") + ", not the trusted key " + trusted.id() +
                          " (" + trusted.name + ")");
  c.pass("key " + trusted.id() + " (" + trusted.name + ")");
  if (!verifyHex(trusted, manifest->bytes, s["signature"].get<std::string>()))
    throw core::Error(file, kManifestName, "does not match its signature: the manifest was changed after signing");
  c.pass("Ed25519");
  const json j = parsed(manifest->bytes, file, kManifestName);
  core::checkReportHeader(j, kManifestFormat, kBundleSchemaVersion, file + ": manifest.json");
  c.pass("version " + std::to_string(kBundleSchemaVersion));
  const ManifestFields mf(file, kManifestName);
  const json* files = mf.array(j, "", "files");
  if (!files) throw core::Error(file, "manifest.json: files", "missing");
  std::set<std::string> listed = {kManifestName, kSignatureName};
  for (std::size_t i = 0; i < files->size(); ++i) {
    const json& f = (*files)[i];
    const std::string path = "files[" + std::to_string(i) + "].";
    const std::string name = mf.text(f, path, "path");
    const Member* m = find(members, name);
    if (!m) throw core::Error(file, "member " + name, "is in the manifest but not in the bundle");
    const std::uint64_t size = mf.size(f, path, "size");
    if (m->bytes.size() != size)
      throw core::Error(file, "member " + name,
                        fmt::format("is {} bytes, the manifest says {}", m->bytes.size(), size));
    if (core::sha256Hex(m->bytes) != mf.text(f, path, "sha256"))
      throw core::Error(file, "member " + name, "does not match its SHA-256 in the manifest (changed or damaged)");
    listed.insert(name);
  }
  c.pass(std::to_string(files->size()) + " files");
  for (const Member& m : members)
    if (!listed.count(m.name)) throw core::Error(file, "member " + m.name, "is not in the manifest");
  c.pass("");
  // The map loads as map_server would load it, and the masks lie on it.
  core::TempFolder tmp("adit-verify");
  for (const Member& m : members) {
    if (m.name.find('/') != std::string::npos) continue;
    core::writeFileAtomic(tmp.file(m.name), m.bytes);
  }
  const core::GridMap map = io::readGridMap(tmp.file("map.yaml")).map;
  const json* jm = mf.object(j, "", "map");
  if (!jm) throw core::Error(file, "manifest.json: map", "missing");
  if (map.width != mf.integer(*jm, "map.", "width") || map.height != mf.integer(*jm, "map.", "height"))
    throw core::Error(file, "map.yaml", "does not have the size the manifest says");
  c.pass(std::to_string(map.width) + " x " + std::to_string(map.height) + " cells");
  int masks = 0;
  for (const char* mask : {"keepout_mask.yaml", "speed_mask.yaml"}) {
    if (!find(members, mask)) continue;
    const core::GridMap m = io::readGridMap(tmp.file(mask)).map;
    if (m.width != map.width || m.height != map.height || std::abs(m.resolution - map.resolution) > 1e-9 ||
        std::abs(m.origin.x - map.origin.x) > 1e-6 || std::abs(m.origin.y - map.origin.y) > 1e-6)
      throw core::Error(file, mask, "does not have the map's geometry (size, resolution, origin)");
    ++masks;
  }
  c.pass(masks ? std::to_string(masks) + " masks" : "no masks");
  return j;
}

}  // namespace

BundleSummary summaryOf(const json& j, const std::string& file) {
  BundleSummary s;
  s.file = file;
  const ManifestFields f(file, kManifestName);
  const json* m = f.object(j, "", "map");
  if (!m) throw core::Error(file, "manifest.json: map", "missing");
  s.map_id = f.text(*m, "map.", "id"), s.map_version = f.text(*m, "map.", "version");
  s.parent = f.text(*m, "map.", "parent");
  s.width = f.integer(*m, "map.", "width"), s.height = f.integer(*m, "map.", "height");
  s.resolution = f.number(*m, "map.", "resolution");
  s.created = f.text(j, "", "created"), s.tool = f.text(j, "", "tool");
  s.review_signed = f.flag(j, "", "review_signed"), s.forced = f.flag(j, "", "forced");
  if (j.contains("forced_reason") && j["forced_reason"].is_string()) s.force_reason = j["forced_reason"];
  if (const json* signing = f.object(j, "", "signing")) s.demo_key = f.flag(*signing, "signing.", "demo_key");
  if (j.contains("review") && j["review"].is_object() && j["review"].contains("signoff") &&
      j["review"]["signoff"].is_object()) {
    const json& so = j["review"]["signoff"];
    s.signed_by = f.text(so, "review.signoff.", "name") + " (" + f.text(so, "review.signoff.", "role") + ")";
  }
  if (const json* files = f.array(j, "", "files"))
    for (std::size_t i = 0; i < files->size(); ++i) {
      const json& e = (*files)[i];
      const std::string path = "files[" + std::to_string(i) + "].";
      s.files.push_back({f.text(e, path, "path"), f.size(e, path, "size"), f.text(e, path, "sha256")});
    }
  return s;
}

BundleSummary verifyBundle(const std::string& file, const PublicKey& trusted) {
  const std::vector<Member> members = readArchive(file);
  BundleSummary s = summaryOf(verified(file, members, trusted), file);
  s.key_id = trusted.id();
  std::error_code ec;
  s.bytes = std::filesystem::file_size(file, ec);
  return s;
}

std::vector<BundleCheck> checkBundle(const std::string& file, const PublicKey& trusted, BundleSummary* summary) {
  std::vector<BundleCheck> out;
  const Checks c{&out};
  try {
    const std::vector<Member> members = readArchive(file);
    c.pass(std::to_string(members.size()) + " members");
    BundleSummary s = summaryOf(verified(file, members, trusted, c), file);
    s.key_id = trusted.id();
    std::error_code ec;
    s.bytes = std::filesystem::file_size(file, ec);
    if (summary) *summary = s;
  } catch (const core::Error& e) {
    out.push_back({out.size() < kCheckCount ? kChecks[out.size()] : "manifest fields", "failed", e.what()});
  }
  for (std::size_t k = out.size(); k < kCheckCount; ++k) out.push_back({kChecks[k], "not checked", ""});
  return out;
}

BundleSummary readBundleSummary(const std::string& file) {
  const std::vector<Member> members = readArchive(file);
  const Member* manifest = find(members, kManifestName);
  if (!manifest) throw core::Error(file, "", "has no manifest.json (not an Adit bundle)");
  BundleSummary s = summaryOf(parsed(manifest->bytes, file, kManifestName), file);
  if (const Member* sig = find(members, kSignatureName))
    s.key_id = ManifestFields(file, kSignatureName).text(parsed(sig->bytes, file, kSignatureName), "", "key_id");
  std::error_code ec;
  s.bytes = std::filesystem::file_size(file, ec);
  return s;
}

BundleSummary extractBundle(const std::string& file, const PublicKey& trusted, const std::string& dir) {
  const std::vector<Member> members = readArchive(file);
  BundleSummary s = summaryOf(verified(file, members, trusted), file);
  s.key_id = trusted.id();
  core::createFolder(dir);
  for (const Member& m : members) core::writeFileAtomic(dir + "/" + m.name, m.bytes);
  return s;
}

std::string bundleSummaryText(const BundleSummary& s) {
  std::string out = fmt::format("bundle {}: map {}@{} (parent {}), {} x {} cells at {} m, {} files, {:.1f} kB\n",
                                s.file, s.map_id, s.map_version, s.parent.empty() ? "none" : s.parent, s.width,
                                s.height, s.resolution, s.files.size(), static_cast<double>(s.bytes) / 1e3);
  out += fmt::format(
      "created {} by {}; signed with key {}{}; review: {}\n", s.created, s.tool, s.key_id,
      s.demo_key ? " (a DEMO key made in the project: not for vehicles)" : "",
      s.review_signed ? "signed by " + s.signed_by
      : s.forced ? "NOT signed (export forced" + (s.force_reason.empty() ? std::string() : ": " + s.force_reason) + ")"
                 : "none");
  for (const BundleFile& f : s.files)
    out += fmt::format("  {:<20} {:>10} B  sha256 {}\n", f.name, f.size, f.sha256.substr(0, 16));
  return out;
}

}  // namespace adit::bundle
