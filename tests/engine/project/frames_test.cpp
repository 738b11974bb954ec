// The frames of a project's files and the transforms its runs establish: a SLAM run's files in
// its own map frame, a simulator folder's in the world, a grid aligned to the truth in the world,
// an eval run's alignment linking the SLAM map to the world.
#include "engine/project/frames.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/project/project.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::project {
namespace {

struct SlamProject {
  test::TempDir dir;
  Project p;
  std::string sim, slam, grid, gridFree, eval;
  SlamProject() : p(Project::create(dir.file("p.adit"), "frames")) {
    sim = dir.file("sim");
    core::createFolder(sim);
    test::writeText(sim + "/manifest.json", R"({"format": "adit-simulation-manifest/1"})");
    test::writeText(sim + "/log.bag", "not read");
    test::writeText(sim + "/truth_front_body.tum", "1 0 0 0 0 0 0 1\n");
    slam = run("slam", {{"log", sim + "/log.bag"}}, {"map.pcd", "optimised.tum"});
    // The eval's alignment: the SLAM map is the world turned by 90 deg and moved by (10, 5, 1).
    eval = run("eval", {{"ref", sim}, {"est", slam + "/optimised.tum"}}, {});
    test::writeText(eval + "/eval.json", R"({"alignment": {"mode": "se3", "scale": 1.0,
        "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "translation": [10, 5, 1]}})");
    grid = run("grid", {{"log", sim + "/log.bag"}, {"trajectory", slam + "/optimised.tum"}, {"align-to", sim}},
               {"map.yaml"});
    test::writeText(grid + "/grid.json", R"({"alignment": {"x": 10, "y": 5, "yaw": 1.5707963267948966}})");
    gridFree = run("grid", {{"log", sim + "/log.bag"}, {"trajectory", slam + "/optimised.tum"}}, {"map.yaml"});
  }
  std::string run(const std::string& step, const std::vector<std::pair<std::string, std::string>>& inputs,
                  const std::vector<std::string>& outputs) {
    std::vector<std::string> files;
    for (const auto& [name, value] : inputs) files.push_back(name);
    const RunRecord r = p.beginRun(step, "", inputs, files);
    const std::string out = p.outputFolder(r);
    core::createFolder(out);
    for (const std::string& f : outputs) test::writeText(out + "/" + f, "x");
    p.finishRun(r.id, {});
    return out;
  }
};

}  // namespace

TEST(FrameBook, FilesAreInTheFrameOfWhatMadeThem) {
  SlamProject s;
  const FrameBook book(&s.p);
  EXPECT_EQ(book.frameOf(s.sim + "/truth_front_body.tum"), "world");
  EXPECT_EQ(book.frameOf(s.slam + "/map.pcd"), "slam:0001");
  EXPECT_EQ(book.frameOf(s.slam + "/optimised.tum"), "slam:0001");
  EXPECT_EQ(book.frameOf(s.grid + "/map.yaml"), "world");          // aligned to the truth
  EXPECT_EQ(book.frameOf(s.gridFree + "/map.yaml"), "slam:0001");  // in its trajectory's frame
  EXPECT_EQ(book.frameOf(s.dir.file("elsewhere/x.pcd")), "folder:" + s.dir.file("elsewhere"));
  EXPECT_EQ(FrameBook::describe("slam:0001"), "the SLAM map of run 0001");
}

TEST(FrameBook, TheEvalAlignmentTakesTheSlamMapIntoTheWorldAndBack) {
  SlamProject s;
  const FrameBook book(&s.p);
  std::string how;
  const auto w_T_s = book.transform("slam:0001", "world", &how);
  ASSERT_TRUE(w_T_s);
  EXPECT_NE(how.find("run 0002"), std::string::npos) << how;  // the first link found: the eval's
  const Eigen::Vector3d p = *w_T_s * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR((p - Eigen::Vector3d(10, 6, 1)).norm(), 0, 1e-9);
  const auto s_T_w = book.transform("world", "slam:0001");
  ASSERT_TRUE(s_T_w);
  EXPECT_NEAR((*s_T_w * p - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-9);
  EXPECT_TRUE(book.transform("world", "world")->isApprox(core::Pose3::Identity()));
  EXPECT_FALSE(book.transform("world", "folder:/somewhere"));
}

TEST(FrameBook, WithoutAnAlignmentRunTheFramesStayApart) {
  test::TempDir dir;
  Project p = Project::create(dir.file("p.adit"), "no eval");
  const FrameBook book(&p);
  EXPECT_FALSE(book.transform("slam:0001", "world"));
  const FrameBook none(nullptr);
  EXPECT_EQ(none.frameOf(dir.file("a/b.tum")), "folder:" + dir.file("a"));
}

}  // namespace adit::project
