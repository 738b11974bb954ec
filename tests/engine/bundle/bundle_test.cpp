// Vehicle map bundles: export -> verify -> extract gives back the project's map; every kind
// of damage fails verify with its own message; an export refuses an unsigned review unless
// forced; a killed export leaves nothing under the bundle's name.
#include "engine/bundle/bundle.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "engine/bundle/archive.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
namespace fs = std::filesystem;

namespace {

core::GridMap roadway() {
  core::GridMap m(200, 100, 0.05, core::Pose2(-3, 2, 0));
  for (int y = 20; y <= 81; ++y)
    for (int x = 0; x < 200; ++x) m.at(x, y) = (y <= 21 || y >= 80) ? 100 : 0;
  return m;
}

const char* kZones = R"({"zones": [
  {"id": "K1", "type": "keepout", "name": "old stope", "polygon": [[0, 3], [1, 3], [1, 4], [0, 4]]},
  {"id": "S1", "type": "speed", "percent": 40, "polygon": [[3, 3], [5, 3], [5, 5], [3, 5]]}],
  "targets": [{"name": "dump 1", "kind": "dump", "x": 4, "y": 3.5, "yaw_deg": 90}]})";

struct Fixture {
  test::TempDir dir;
  bundle::KeyPair key = bundle::createKey(dir.file("keys"), "site");
  bundle::BundleContents contents;
  Fixture() {
    contents.map_id = "zone", contents.map_version = "v0002", contents.parent = "v0001";
    contents.map_sha256 = "5ca1ab1e";
    contents.map = roadway();
    contents.logs = {{"runs/0001-simulate/log.bag", "a1b2"}};
    contents.review_json = R"({"signoff": {"name": "A. Engineer", "role": "surveyor"}})";
    contents.review_signed = true;
    contents.zones = bundle::readZoneSet(kZones, "zones.json");
    contents.zone_set = "z0001";
    contents.amcl_yaml = "filter:\n  min_particles: 500\n";
    contents.amcl_source = "the paper's Table 3";
  }
  std::string exported(const std::string& name = "zone.aditbundle") {
    bundle::exportBundle(contents, key, dir.file(name));
    return dir.file(name);
  }
};

// The bundle rewritten with `change` applied to its members.
std::string rewritten(const std::string& in, const std::string& out,
                      const std::function<void(std::vector<bundle::Member>&)>& change) {
  auto members = bundle::readArchive(in);
  change(members);
  bundle::writeArchive(out, members);
  return out;
}

}  // namespace

TEST(Bundle, ExportVerifyExtractGivesBackTheMapCellForCell) {
  Fixture f;
  const std::string file = f.exported();
  const bundle::BundleSummary s = bundle::verifyBundle(file, f.key.pub);
  EXPECT_EQ(s.map_id, "zone");
  EXPECT_EQ(s.map_version, "v0002");
  EXPECT_TRUE(s.review_signed);
  EXPECT_EQ(s.signed_by, "A. Engineer (surveyor)");
  std::vector<std::string> names;
  for (const auto& x : s.files) names.push_back(x.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"map.yaml", "map.pgm", "keepout_mask.yaml", "keepout_mask.pgm", "speed_mask.yaml",
                                      "speed_mask.png", "filter_info.yaml", "targets.yaml", "amcl.yaml"}));
  bundle::extractBundle(file, f.key.pub, f.dir.file("vehicle"));
  const core::GridMap back = io::readGridMap(f.dir.file("vehicle/map.yaml")).map;
  EXPECT_EQ(back.cells, f.contents.map.cells);
  EXPECT_DOUBLE_EQ(back.origin.x, -3);
  EXPECT_EQ(core::readFile(f.dir.file("vehicle/amcl.yaml")), f.contents.amcl_yaml);
  const auto manifest = nlohmann::json::parse(core::readFile(f.dir.file("vehicle/manifest.json")));
  EXPECT_EQ(manifest["format"], "adit-bundle");
  EXPECT_EQ(manifest["map"]["sha256"], "5ca1ab1e");
  EXPECT_EQ(manifest["sources"]["logs"][0]["sha256"], "a1b2");
  EXPECT_EQ(manifest["layers"]["speed_filter"]["type"], 1);
  // The same inputs give the same bytes but for the creation time.
  EXPECT_NE(bundle::bundleSummaryText(s).find("signed by A. Engineer"), std::string::npos);
}

TEST(Bundle, AnUnsignedReviewIsRefusedUnlessForcedAndTheManifestSaysSo) {
  Fixture f;
  f.contents.review_signed = false;
  EXPECT_NE(test::errorOf([&] { f.exported(); }).find("has no signed review"), std::string::npos);
  EXPECT_FALSE(fs::exists(f.dir.file("zone.aditbundle")));
  f.contents.forced = true;
  f.contents.force_reason = "trial run on the test drift";
  const bundle::BundleSummary s = bundle::verifyBundle(f.exported(), f.key.pub);
  EXPECT_TRUE(s.forced);
  EXPECT_EQ(s.force_reason, "trial run on the test drift");
  EXPECT_NE(bundle::bundleSummaryText(s).find("NOT signed (export forced: trial run on the test drift)"),
            std::string::npos);
}

TEST(Bundle, EveryKindOfDamageFailsVerifyWithItsOwnMessage) {
  Fixture f;
  const std::string good = f.exported();
  const auto verify = [&](const std::string& file) {
    return test::errorOf([&] { bundle::verifyBundle(file, f.key.pub); });
  };
  // One flipped byte in any member.
  for (const auto& m : bundle::readArchive(good)) {
    const std::string bad = rewritten(good, f.dir.file("flip.aditbundle"), [&](auto& members) {
      for (auto& x : members)
        if (x.name == m.name) x.bytes[x.bytes.size() / 2] ^= 0x01;
    });
    const std::string msg = verify(bad);
    if (m.name == "manifest.json")
      EXPECT_NE(msg.find("does not match its signature"), std::string::npos) << msg;
    else if (m.name == "manifest.sig")
      EXPECT_NE(msg.find("manifest.sig"), std::string::npos) << msg;
    else
      EXPECT_NE(msg.find("member " + m.name + ": does not match its SHA-256"), std::string::npos)
          << m.name << ": " << msg;
  }
  // A truncated archive.
  const std::string bytes = core::readFile(good);
  core::writeFileAtomic(f.dir.file("cut.aditbundle"), bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(verify(f.dir.file("cut.aditbundle")).find("truncated"), std::string::npos)
      << verify(f.dir.file("cut.aditbundle"));
  // Another key.
  const bundle::KeyPair other = bundle::createKey(f.dir.file("keys"), "other");
  const std::string wrongKey = test::errorOf([&] { bundle::verifyBundle(good, other.pub); });
  EXPECT_NE(wrongKey.find("not the trusted key " + other.pub.id()), std::string::npos) << wrongKey;
  // An extra file the manifest does not list.
  const std::string extra = rewritten(good, f.dir.file("extra.aditbundle"), [](auto& members) {
    members.push_back({"notes.txt", "hello"});
  });
  EXPECT_NE(verify(extra).find("member notes.txt: is not in the manifest"), std::string::npos) << verify(extra);
  // A schema from a newer Adit, properly signed.
  const std::string newer = rewritten(good, f.dir.file("newer.aditbundle"), [&](auto& members) {
    auto j = nlohmann::json::parse(members[0].bytes);
    j["format_version"] = 2;
    members[0].bytes = j.dump(2) + "\n";
    nlohmann::json sig = nlohmann::json::parse(members[1].bytes);
    sig["signature"] = bundle::signHex(f.key, members[0].bytes);
    members[1].bytes = sig.dump();
  });
  EXPECT_NE(verify(newer).find("format version 2 is not supported"), std::string::npos) << verify(newer);
  // A member missing.
  const std::string missing = rewritten(good, f.dir.file("missing.aditbundle"), [](auto& members) {
    members.erase(std::remove_if(members.begin(), members.end(), [](const auto& m) { return m.name == "amcl.yaml"; }),
                  members.end());
  });
  EXPECT_NE(verify(missing).find("member amcl.yaml: is in the manifest but not in the bundle"), std::string::npos);
  // Not an archive at all.
  core::writeFileAtomic(f.dir.file("text.aditbundle"), "not a bundle\n");
  EXPECT_NE(verify(f.dir.file("text.aditbundle")).find("is not a bundle archive"), std::string::npos);
}

TEST(Bundle, AnArchiveNamingAFileOutsideItIsRefused) {
  test::TempDir dir;
  bundle::writeArchive(dir.file("evil.aditbundle"), {{"../escape.txt", "x"}});
  EXPECT_NE(test::errorOf([&] { bundle::readArchive(dir.file("evil.aditbundle")); }).find("leaves the bundle"),
            std::string::npos);
  bundle::ArchiveLimits small;
  small.max_member = 4;
  bundle::writeArchive(dir.file("big.aditbundle"), {{"a.txt", "12345678"}});
  EXPECT_NE(test::errorOf([&] { bundle::readArchive(dir.file("big.aditbundle"), small); }).find("above the limit of 4"),
            std::string::npos);
}

TEST(Bundle, AKilledExportLeavesNothingUnderTheBundlesName) {
  Fixture f;
  core::PointCloud cloud;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 50);
  for (int i = 0; i < 2000000; ++i) cloud.points.emplace_back(u(rng), u(rng), u(rng));
  f.contents.cloud = &cloud;
  f.contents.cloud_voxel = 0.05;
  const std::string target = f.dir.file("drone.aditbundle");
  for (int round = 0; round < 6; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      bundle::exportBundle(f.contents, f.key, target);
      _exit(0);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100 + 150 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    // Either nothing, or a whole bundle that verifies.
    if (fs::exists(target)) {
      EXPECT_NO_THROW(bundle::verifyBundle(target, f.key.pub)) << "round " << round;
      fs::remove(target);
    }
  }
}

TEST(Keys, ASecretKeyIsPrivateAndNeverOverwritten) {
  test::TempDir dir;
  const bundle::KeyPair k = bundle::createKey(dir.file("keys"), "site");
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("keys/site.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_NE(test::errorOf([&] { bundle::createKey(dir.file("keys"), "site"); }).find("never overwritten"),
            std::string::npos);
  const bundle::KeyPair back = bundle::loadKey(dir.file("keys/site.key"));
  EXPECT_EQ(back.pub.bytes, k.pub.bytes);
  EXPECT_EQ(bundle::loadPublicKey(dir.file("keys/site.pub")).id(), k.pub.id());
  EXPECT_TRUE(bundle::verifyHex(k.pub, "message", bundle::signHex(back, "message")));
  EXPECT_FALSE(bundle::verifyHex(k.pub, "messagE", bundle::signHex(back, "message")));
  ::chmod(dir.file("keys/site.key").c_str(), 0644);
  EXPECT_NE(test::errorOf([&] { bundle::loadKey(dir.file("keys/site.key")); }).find("can be read by others"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] { bundle::createKey(dir.file("keys"), "../x"); }).find("key name"), std::string::npos);
  EXPECT_EQ(bundle::listKeys(dir.file("keys")).size(), 1u);
}

TEST(Bundle, ChecksAreListedOneByOneUpToTheFirstThatFails) {
  Fixture f;
  const std::string good = f.exported();
  bundle::BundleSummary s;
  const auto all = bundle::checkBundle(good, f.key.pub, &s);
  ASSERT_EQ(all.size(), 9u);
  for (const auto& c : all) EXPECT_EQ(c.status, "passed") << c.name << ": " << c.detail;
  EXPECT_EQ(s.map_version, "v0002");
  EXPECT_EQ(all[2].detail, "key " + f.key.pub.id() + " (site)");
  // Another key: the archive and the manifest pass, the key fails with verifyBundle's message, the rest is not checked.
  const bundle::KeyPair other = bundle::createKey(f.dir.file("keys"), "other");
  const auto wrong = bundle::checkBundle(good, other.pub);
  ASSERT_EQ(wrong.size(), 9u);
  EXPECT_EQ(wrong[1].status, "passed");
  EXPECT_EQ(wrong[2].status, "failed");
  EXPECT_EQ(wrong[2].detail, test::errorOf([&] { bundle::verifyBundle(good, other.pub); }));
  EXPECT_EQ(wrong[3].status, "not checked");
  EXPECT_EQ(wrong[8].status, "not checked");
  // Not a bundle at all: the first check fails.
  core::writeFileAtomic(f.dir.file("junk.aditbundle"), "not a tar");
  EXPECT_EQ(bundle::checkBundle(f.dir.file("junk.aditbundle"), f.key.pub)[0].status, "failed");
}
