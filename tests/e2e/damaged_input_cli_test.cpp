// End-to-end: `adit` on damaged files of every kind a user may point it at (a bag cut off
// when the vehicle lost power, a PCD or a map half written, a hand-edited map YAML, a broken
// project.json, a bundle corrupted on a USB stick): exit code 1 and a message naming the
// file, never a crash. The fuzz targets (tests/fuzz) check the readers far more widely; this
// checks that what they refuse reaches the user as bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/atomic_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_bag.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
using adit::test::writeText;
namespace fs = std::filesystem;

namespace {

class DamagedInput : public ::testing::Test {
 protected:
  adit::test::TempDir dir_;

  // `adit ARGS` exits 1 and names `file` on stderr.
  void expectRefusedNaming(const std::string& args, const std::string& file) {
    const auto r = runAdit(args);
    EXPECT_EQ(r.exit_code, 1) << "adit " << args << "\nstdout: " << r.out << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << "adit " << args << ": the message does not name " << file << ":\n"
                                                   << r.err;
  }
};

}  // namespace

TEST_F(DamagedInput, InfoOnABagCutOffMidwayExitsOneNamingTheBag) {
  const std::string whole = dir_.file("whole.bag"), cut = dir_.file("cut.bag");
  adit::test::writeSampleBag(whole);
  const std::string bytes = adit::core::readFile(whole);
  writeText(cut, bytes.substr(0, bytes.size() / 2));
  expectRefusedNaming("info " + quote(cut), cut);
}

TEST_F(DamagedInput, InfoOnABagWithAGarbledHeaderExitsOneNamingTheBag) {
  const std::string whole = dir_.file("whole.bag"), bad = dir_.file("garbled.bag");
  adit::test::writeSampleBag(whole);
  std::string bytes = adit::core::readFile(whole);
  for (std::size_t i = 13; i < 64 && i < bytes.size(); ++i) bytes[i] = '\xff';
  writeText(bad, bytes);
  expectRefusedNaming("info " + quote(bad), bad);
}

TEST_F(DamagedInput, ConvertOfATruncatedPcdExitsOneNamingTheCloud) {
  const std::string pcd = dir_.file("cut.pcd");
  writeText(pcd,
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000\nDATA binary\n\x01\x02\x03");
  expectRefusedNaming("convert " + quote(pcd) + " " + quote(dir_.file("out.ply")), pcd);
}

TEST_F(DamagedInput, ConvertOfAPcdWithAGarbledHeaderExitsOneNamingTheCloud) {
  const std::string pcd = dir_.file("garbled.pcd");
  writeText(
      pcd,
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F Q\nCOUNT 1 1 1\nWIDTH -3\nDATA ascii\n1 2 3\n");
  expectRefusedNaming("convert " + quote(pcd) + " " + quote(dir_.file("out.ply")), pcd);
}

TEST_F(DamagedInput, ConvertOfAMapYamlWithABrokenValueExitsOneNamingTheYaml) {
  const std::string yaml = dir_.file("edited.yaml");
  writeText(dir_.file("map.pgm"), "P5\n2 2\n255\n\xfe\xfe\x00\x00");
  writeText(yaml,
            "image: map.pgm\nresolution: 0.05m\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
            "free_thresh: 0.196\n");
  expectRefusedNaming("convert " + quote(yaml) + " " + quote(dir_.file("out.yaml")), yaml);
}

TEST_F(DamagedInput, ConvertOfAMapYamlCutInsideAListExitsOneNamingTheYaml) {
  const std::string yaml = dir_.file("cut.yaml");
  writeText(dir_.file("map.pgm"), "P5\n2 2\n255\n\xfe\xfe\x00\x00");
  writeText(yaml, "image: map.pgm\nresolution: 0.05\norigin: [0, 0,");
  expectRefusedNaming("convert " + quote(yaml) + " " + quote(dir_.file("out.yaml")), yaml);
}

TEST_F(DamagedInput, ConvertOfAMapWhosePgmIsCutOffExitsOneNamingThePgm) {
  const std::string pgm = dir_.file("cut.pgm");
  writeText(pgm, "P5\n64 64\n255\n" + std::string(100, '\xfe'));
  writeText(dir_.file("map.yaml"),
            "image: cut.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expectRefusedNaming("convert " + quote(dir_.file("map.yaml")) + " " + quote(dir_.file("out.yaml")), pgm);
}

TEST_F(DamagedInput, ConvertOfATumFileWithAGarbledLineExitsOneNamingTheFile) {
  const std::string tum = dir_.file("garbled.tum");
  writeText(tum, "1.0 0 0 0 0 0 0 1\n1.1 0 0 \xff\xfe 0 0 0 1\n");
  expectRefusedNaming("convert " + quote(tum) + " " + quote(dir_.file("out.kitti")), tum);
}

TEST_F(DamagedInput, ProjectShowOnAProjectJsonCutOffExitsOneNamingTheFile) {
  const std::string folder = dir_.file("site.adit");
  ASSERT_EQ(runAdit("project create " + quote(folder)).exit_code, 0);
  const std::string json = folder + "/project.json";
  const std::string text = adit::core::readFile(json);
  writeText(json, text.substr(0, text.size() / 2));
  expectRefusedNaming("project show " + quote(folder), "project.json");
}

TEST_F(DamagedInput, ProjectShowOnAProjectJsonWithAMistypedKeyExitsOneNamingTheFile) {
  const std::string folder = dir_.file("site.adit");
  ASSERT_EQ(runAdit("project create " + quote(folder)).exit_code, 0);
  const std::string json = folder + "/project.json";
  std::string text = adit::core::readFile(json);
  const auto at = text.find("\"runs\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.insert(text.find('[', at), "\"not a list\", \"x\": ");
  writeText(json, text);
  expectRefusedNaming("project show " + quote(folder), "project.json");
}

TEST_F(DamagedInput, BundleShowOnAFileThatIsNoArchiveExitsOneNamingTheBundle) {
  const std::string bundle = dir_.file("zone.aditbundle");
  writeText(bundle, std::string("\x28\xb5\x2f\xfd") + std::string(200, '\x17'));
  expectRefusedNaming("bundle show " + quote(bundle), bundle);
}
