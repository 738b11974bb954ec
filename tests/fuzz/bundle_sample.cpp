#include "tests/fuzz/bundle_sample.hpp"

#include <sodium.h>

#include <nlohmann/json.hpp>

#include "engine/bundle/bundle.hpp"
#include "engine/bundle/zones.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace adit::fuzz {

bundle::KeyPair sampleKey() {
  bundle::KeyPair k;
  unsigned char seed[crypto_sign_SEEDBYTES];
  for (std::size_t i = 0; i < sizeof seed; ++i) seed[i] = static_cast<unsigned char>(i * 7 + 1);
  if (sodium_init() < 0 || crypto_sign_seed_keypair(k.pub.bytes.data(), k.secret.data(), seed) != 0) std::abort();
  k.pub.name = "fuzz";
  return k;
}

void exportSampleBundle(const std::string& file) {
  bundle::BundleContents c;
  c.map_id = "zone", c.map_version = "v0002", c.parent = "v0001", c.map_sha256 = "5ca1ab1e";
  c.map = core::GridMap(40, 20, 0.1, core::Pose2(-1, 0.5, 0), 0);
  for (int x = 0; x < c.map.width; ++x) c.map.at(x, 0) = c.map.at(x, c.map.height - 1) = 100;
  c.logs = {{"runs/0001-simulate/log.bag", "a1b2"}};
  c.forced = true, c.force_reason = "fuzz seed";
  c.zones = bundle::readZoneSet(R"({"zones": [
    {"id": "K1", "type": "keepout", "name": "old stope", "polygon": [[0, 0.6], [0.5, 0.6], [0.5, 1], [0, 1]]},
    {"id": "S1", "type": "speed", "percent": 40, "polygon": [[1, 0.6], [2, 0.6], [2, 2], [1, 2]]}],
    "targets": [{"name": "dump 1", "kind": "dump", "x": 1.5, "y": 1.2, "yaw_deg": 90}]})",
                                "zones.json");
  c.zone_set = "z0001";
  c.amcl_yaml = "filter:\n  min_particles: 500\n";
  c.amcl_source = "fuzz seed";
  bundle::exportBundle(c, sampleKey(), file);
}

const std::vector<bundle::Member>& sampleFiles() {
  static const std::vector<bundle::Member> files = [] {
    const std::string file = scratchPath("sample.aditbundle");
    exportSampleBundle(file);
    std::vector<bundle::Member> out;
    for (bundle::Member& m : bundle::readArchive(file))
      if (m.name != "manifest.json" && m.name != "manifest.sig") out.push_back(std::move(m));
    return out;
  }();
  return files;
}

std::vector<bundle::Member> signedWith(const std::string& manifest) {
  const bundle::KeyPair key = sampleKey();
  const nlohmann::json sig = {{"algorithm", "ed25519"},
                              {"key_id", key.pub.id()},
                              {"public_key", key.pub.text()},
                              {"signature", bundle::signHex(key, manifest)}};
  std::vector<bundle::Member> members = {{"manifest.json", manifest}, {"manifest.sig", sig.dump(2) + "\n"}};
  for (const bundle::Member& m : sampleFiles()) members.push_back(m);
  return members;
}

}  // namespace adit::fuzz
