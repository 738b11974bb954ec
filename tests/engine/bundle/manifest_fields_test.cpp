// A bundle's manifest with keys of the wrong type or a number no double holds: `adit bundle
// show` and `verify` refuse it with a core::Error naming the bundle, the member and the key,
// where nlohmann's type_error / out_of_range used to escape the readers.
#include <gtest/gtest.h>

#include "engine/bundle/archive.hpp"
#include "engine/bundle/bundle.hpp"
#include "engine/bundle/manifest_fields.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using nlohmann::json;

namespace {

// A bundle holding only `manifest` (enough for readBundleSummary).
std::string bundleWith(const test::TempDir& dir, const std::string& manifest) {
  const std::string file = dir.file("zone.aditbundle");
  bundle::writeArchive(file, {{"manifest.json", manifest}});
  return file;
}

}  // namespace

TEST(ManifestFields, AKeyOfAnotherTypeIsRefusedNamingTheMemberAndTheKey) {
  const bundle::ManifestFields f("zone.aditbundle", "manifest.json");
  const json j = json::parse(R"({"map": {"width": "wide", "id": 7}, "files": [{"size": -1}], "forced": 1})");
  EXPECT_EQ(test::errorOf([&] { f.integer(j["map"], "map.", "width"); }),
            "zone.aditbundle: manifest.json: map.width: expected an integer, found string");
  EXPECT_EQ(test::errorOf([&] { f.text(j["map"], "map.", "id"); }),
            "zone.aditbundle: manifest.json: map.id: expected text, found 7");
  EXPECT_EQ(test::errorOf([&] { f.size(j["files"][0], "files[0].", "size"); }),
            "zone.aditbundle: manifest.json: files[0].size: expected a size in bytes, found -1");
  EXPECT_EQ(test::errorOf([&] { f.flag(j, "", "forced"); }),
            "zone.aditbundle: manifest.json: forced: expected true or false, found 1");
  EXPECT_EQ(test::errorOf([&] { f.text(j["files"], "files.", "path"); }),
            "zone.aditbundle: manifest.json: files: expected an object, found array");
  EXPECT_EQ(f.text(j["map"], "map.", "version", "none"), "none");
  EXPECT_EQ(f.integer(j, "", "height"), 0);
}

TEST(ManifestFields, BundleShowOfAManifestWithAMistypedMapSizeNamesTheKey) {
  test::TempDir dir;
  const std::string file = bundleWith(dir, R"({"map": {"id": "zone", "width": "200"}})");
  EXPECT_EQ(test::errorOf([&] { bundle::readBundleSummary(file); }),
            file + ": manifest.json: map.width: expected an integer, found string");
}

TEST(ManifestFields, BundleShowOfAManifestWhoseFilesAreNotObjectsNamesTheEntry) {
  test::TempDir dir;
  const std::string file = bundleWith(dir, R"({"map": {"id": "zone"}, "files": ["map.yaml"]})");
  EXPECT_EQ(test::errorOf([&] { bundle::readBundleSummary(file); }),
            file + ": manifest.json: files[0]: expected an object, found string");
}

TEST(ManifestFields, BundleShowOfAManifestWithANumberNoDoubleHoldsIsRefusedNamingTheMember) {
  test::TempDir dir;
  const std::string file = bundleWith(dir, R"({"map": {"id": "zone", "resolution": 5e999}})");
  EXPECT_EQ(
      test::errorOf([&] { bundle::readBundleSummary(file); }),
      file + ": manifest.json: not valid JSON: [json.exception.out_of_range.406] number overflow parsing '5e999'");
}
