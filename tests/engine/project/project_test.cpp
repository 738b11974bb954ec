#include "engine/project/project.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
using project::RunStatus;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Project, CreateWritesAProjectFileThatOpensBackWithItsName) {
  test::TempDir dir;
  Project::create(dir.file("mine"), "Level 3 commissioning");
  EXPECT_TRUE(fs::exists(dir.file("mine/project.json")));
  EXPECT_TRUE(fs::is_directory(dir.file("mine/runs")));
  const Project p = Project::open(dir.file("mine"));
  EXPECT_EQ(p.name(), "Level 3 commissioning");
  EXPECT_TRUE(std::regex_match(p.created(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << p.created();
  EXPECT_TRUE(p.logs().empty());
  EXPECT_TRUE(p.runs().empty());
  // The project file itself opens too.
  EXPECT_EQ(Project::open(dir.file("mine/project.json")).folder(), p.folder());
}

TEST(Project, CreateRefusesAFolderThatHoldsAProjectOrOtherFiles) {
  test::TempDir dir;
  Project::create(dir.file("a"), "a");
  EXPECT_NE(errorOf([&] { Project::create(dir.file("a"), "again"); }).find("holds a project already"),
            std::string::npos);
  test::writeText(dir.file("b.txt"), "x");
  EXPECT_NE(errorOf([&] { Project::create(dir.path(), "b"); }).find("not an empty folder"), std::string::npos);
}

TEST(Project, LogsInsideTheFolderAreStoredRelativeAndOutsideAbsolute) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  fs::create_directories(dir.file("proj/logs"));
  test::writeText(dir.file("proj/logs/a.bag"), "x");
  test::writeText(dir.file("outside.bag"), "x");
  EXPECT_TRUE(p.addLog(dir.file("proj/logs/a.bag")));
  EXPECT_TRUE(p.addLog(dir.file("outside.bag")));
  EXPECT_FALSE(p.addLog(dir.file("proj/logs/../logs/a.bag")));  // the same file
  EXPECT_TRUE(p.modified());
  p.save();
  EXPECT_FALSE(p.modified());
  const Project back = Project::open(dir.file("proj"));
  ASSERT_EQ(back.logs().size(), 2u);
  EXPECT_EQ(back.logs()[0].path, "logs/a.bag");
  EXPECT_EQ(back.logs()[1].path, fs::weakly_canonical(dir.file("outside.bag")).string());
  EXPECT_EQ(back.absolutePath(back.logs()[0].path), fs::weakly_canonical(dir.file("proj/logs/a.bag")).string());
}

TEST(Project, AMovedProjectFolderKeepsItsLogs) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  test::writeText(dir.file("proj/a.bag"), "x");
  p.addLog(dir.file("proj/a.bag"));
  p.save();
  fs::rename(dir.file("proj"), dir.file("moved"));
  const Project back = Project::open(dir.file("moved"));
  EXPECT_TRUE(fs::exists(back.absolutePath(back.logs().at(0).path)));
}

TEST(Project, AddingAMissingLogNamesTheFile) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  const std::string msg = errorOf([&] { p.addLog(dir.file("nope.bag")); });
  EXPECT_NE(msg.find("nope.bag"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no such log file"), std::string::npos) << msg;
}

TEST(Project, RemovingALogForgetsTheReferenceButKeepsTheFile) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  test::writeText(dir.file("proj/a.bag"), "x");
  p.addLog(dir.file("proj/a.bag"));
  EXPECT_TRUE(p.removeLog(dir.file("proj/a.bag")));
  EXPECT_FALSE(p.removeLog(dir.file("proj/a.bag")));
  EXPECT_TRUE(p.logs().empty());
  EXPECT_TRUE(fs::exists(dir.file("proj/a.bag")));
}

TEST(Project, RunsGetSequentialIdsAndTheirOwnOutputFolders) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  const auto a = p.beginRun("simulate", "name: a\n", {});
  const auto b = p.beginRun("simulate", "name: b\n", {});
  EXPECT_EQ(a.id, "0001");
  EXPECT_EQ(b.id, "0002");
  EXPECT_EQ(a.output, "runs/0001-simulate");
  EXPECT_EQ(p.outputFolder(a), (fs::path(p.folder()) / "runs/0001-simulate").string());
  EXPECT_EQ(p.run("0002")->params, "name: b\n");
  EXPECT_EQ(p.run("0002")->status, RunStatus::Running);
  EXPECT_EQ(p.run("0003"), nullptr);
}

TEST(Project, AFinishedRunRecordsStatusErrorAndTimesAndSurvivesReopening) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  test::writeText(dir.file("in.bag"), "x");
  const auto r = p.beginRun("simulate", "name: a\n", {dir.file("in.bag")});
  p.finishRun(r.id, {RunStatus::Failed, "scenario.yaml: line 3: key 'seed': expected an integer"});
  p.save();
  const Project back = Project::open(dir.file("proj"));
  const auto* run = back.run(r.id);
  ASSERT_NE(run, nullptr);
  EXPECT_EQ(run->status, RunStatus::Failed);
  EXPECT_EQ(run->error, "scenario.yaml: line 3: key 'seed': expected an integer");
  EXPECT_FALSE(run->finished.empty());
  EXPECT_EQ(run->inputs, std::vector<std::string>{fs::weakly_canonical(dir.file("in.bag")).string()});
  EXPECT_TRUE(back.outputs(*run).empty());
  EXPECT_NE(errorOf([&] { p.finishRun(r.id, {}); }).find("finished already"), std::string::npos);
}

TEST(Project, ASucceededRunListsItsOutputsAndAddsTheLogsItWrote) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  const auto r = p.beginRun("simulate", "", {});
  const std::string out = p.outputFolder(r);
  fs::create_directories(out);
  for (const char* f : {"log.bag", "truth_front_body.tum", "world_truth.pcd", "truth_map.pgm", "manifest.json"})
    test::writeText(out + "/" + f, "x");
  test::writeText(out + "/truth_map.yaml", "image: truth_map.pgm\nresolution: 0.2\norigin: [0, 0, 0]\n");
  p.finishRun(r.id, {});
  const auto outputs = p.outputs(*p.run(r.id));
  std::vector<std::string> kinds;
  for (const auto& a : outputs) kinds.push_back(fs::path(a.path).filename().string() + "=" + toString(a.kind));
  EXPECT_EQ(kinds, (std::vector<std::string>{"log.bag=log", "manifest.json=manifest", "truth_front_body.tum=trajectory",
                                             "truth_map.yaml=grid_map", "world_truth.pcd=cloud"}));
  ASSERT_EQ(p.logs().size(), 1u);
  EXPECT_EQ(p.logs()[0].path, "runs/0001-simulate/log.bag");
}

TEST(Project, RunsLeftRunningByADeadProcessOpenAsInterrupted) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  p.beginRun("simulate", "", {});
  p.save();
  const Project back = Project::open(dir.file("proj"));
  EXPECT_EQ(back.runs().at(0).status, RunStatus::Interrupted);
}

TEST(Project, OpeningNamesTheFileAndKeyOfWhatIsWrong) {
  test::TempDir dir;
  const std::string f = dir.file("project.json");
  EXPECT_NE(errorOf([&] { Project::open(dir.path()); }).find("no such project file"), std::string::npos);
  test::writeText(f, "{ not json");
  EXPECT_NE(errorOf([&] { Project::open(f); }).find("not valid JSON"), std::string::npos);
  test::writeText(f, R"({"format": "adit-project", "format_version": 1, "name": "x", "created": "t", "logs": []})");
  EXPECT_NE(errorOf([&] { Project::open(f); }).find("key 'runs': missing"), std::string::npos);
  test::writeText(
      f,
      R"({"format": "adit-project", "format_version": 1, "name": "x", "created": "t", "logs": [{"path": 3, "added": "t"}], "runs": []})");
  const std::string typed = errorOf([&] { Project::open(f); });
  EXPECT_NE(typed.find("key 'logs[0].path': expected a string, found number"), std::string::npos) << typed;
  EXPECT_NE(typed.find(f), std::string::npos) << typed;
}

TEST(Project, AProjectFromANewerFormatIsRefusedNotMisread) {
  test::TempDir dir;
  test::writeText(
      dir.file("project.json"),
      R"({"format": "adit-project", "format_version": 2, "name": "x", "created": "t", "logs": [], "runs": []})");
  const std::string msg = errorOf([&] { Project::open(dir.path()); });
  EXPECT_NE(msg.find("format version 2 is not supported"), std::string::npos) << msg;
}

TEST(Project, SavingIsAtomicAndLeavesNoTemporaryFiles) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  for (int i = 0; i < 5; ++i) p.beginRun("simulate", "", {});
  p.save();
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.file("proj"))) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"project.json", "runs"}));
  EXPECT_EQ(Project::open(dir.file("proj")).runs().size(), 5u);
}
