#include "engine/project/project.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/sha256.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
using project::RunStatus;
namespace fs = std::filesystem;

namespace {

using Access = Project::Access;
using test::errorOf;

// "x": what the little test files hold, and its SHA-256.
const std::string kX = "2d711642b726b04401627ca9fbac32f5c8530fb1903cc4db02258717921a4881";

}  // namespace

TEST(Project, CreateMakesANameDotAditFolderThatOpensBackWithItsName) {
  test::TempDir dir;
  const std::string folder = Project::create(dir.file("mine"), "Level 3 commissioning").folder();
  EXPECT_EQ(folder, fs::weakly_canonical(dir.file("mine.adit")).string());
  EXPECT_TRUE(fs::exists(dir.file("mine.adit/project.json")));
  EXPECT_TRUE(fs::is_directory(dir.file("mine.adit/runs")));
  const Project p = Project::open(dir.file("mine"));  // the suffix may be left out
  EXPECT_EQ(p.name(), "Level 3 commissioning");
  EXPECT_TRUE(std::regex_match(p.created(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << p.created();
  EXPECT_TRUE(p.logs().empty());
  EXPECT_TRUE(p.runs().empty());
  EXPECT_TRUE(p.maps().empty());
  // The project file itself opens too (read-only: `p` holds the lock).
  EXPECT_EQ(Project::open(dir.file("mine.adit/project.json"), Access::ReadOnly).folder(), p.folder());
}

TEST(Project, AnEmptyFolderIsUsedAsItIs) {
  test::TempDir dir;
  fs::create_directories(dir.file("empty"));
  EXPECT_EQ(Project::create(dir.file("empty"), "e").folder(), fs::weakly_canonical(dir.file("empty")).string());
}

TEST(Project, CreateRefusesAFolderThatHoldsAProjectOrOtherFiles) {
  test::TempDir dir;
  Project::create(dir.file("a"), "a");
  EXPECT_NE(errorOf([&] { Project::create(dir.file("a.adit"), "again"); }).find("holds a project already"),
            std::string::npos);
  fs::create_directories(dir.file("b.adit"));
  test::writeText(dir.file("b.adit/b.txt"), "x");
  EXPECT_NE(errorOf([&] { Project::create(dir.file("b"), "b"); }).find("not an empty folder"), std::string::npos);
}

TEST(Project, LogsRecordTheirSizeAndSha256AndInsideTheFolderArePathsRelative) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  fs::create_directories(dir.file("proj.adit/logs"));
  test::writeText(dir.file("proj.adit/logs/a.bag"), "x");
  test::writeText(dir.file("outside.bag"), "x");
  EXPECT_TRUE(p.addLog(dir.file("proj.adit/logs/a.bag")));
  EXPECT_TRUE(p.addLog(dir.file("outside.bag")));
  EXPECT_FALSE(p.addLog(dir.file("proj.adit/logs/../logs/a.bag")));  // the same file
  EXPECT_TRUE(p.modified());
  p.save();
  EXPECT_FALSE(p.modified());
  const Project back = Project::open(dir.file("proj"), Access::ReadOnly);
  ASSERT_EQ(back.logs().size(), 2u);
  EXPECT_EQ(back.logs()[0].path, "logs/a.bag");
  EXPECT_EQ(back.logs()[0].size, 1u);
  EXPECT_EQ(back.logs()[0].sha256, kX);
  EXPECT_EQ(back.logs()[1].path, fs::weakly_canonical(dir.file("outside.bag")).string());
  EXPECT_EQ(back.absolutePath(back.logs()[0].path), fs::weakly_canonical(dir.file("proj.adit/logs/a.bag")).string());
  EXPECT_NE(back.logWithHash(kX), nullptr);
}

TEST(Project, ALogIsCopiedInOnlyWhenAsked) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  test::writeText(dir.file("drive.bag"), "x");
  EXPECT_TRUE(p.addLog(dir.file("drive.bag"), /*copy=*/true));
  EXPECT_EQ(p.logs().at(0).path, "logs/drive.bag");
  EXPECT_TRUE(fs::exists(dir.file("proj.adit/logs/drive.bag")));
  EXPECT_TRUE(fs::exists(dir.file("drive.bag")));
}

TEST(Project, AMovedProjectFolderKeepsItsLogs) {
  test::TempDir dir;
  {
    Project p = Project::create(dir.file("proj"), "p");
    test::writeText(dir.file("proj.adit/a.bag"), "x");
    p.addLog(dir.file("proj.adit/a.bag"));
    p.save();
  }
  fs::rename(dir.file("proj.adit"), dir.file("moved.adit"));
  const Project back = Project::open(dir.file("moved.adit"));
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
  test::writeText(dir.file("proj.adit/a.bag"), "x");
  p.addLog(dir.file("proj.adit/a.bag"));
  EXPECT_TRUE(p.removeLog(dir.file("proj.adit/a.bag")));
  EXPECT_FALSE(p.removeLog(dir.file("proj.adit/a.bag")));
  EXPECT_TRUE(p.logs().empty());
  EXPECT_TRUE(fs::exists(dir.file("proj.adit/a.bag")));
}

TEST(Project, RunsGetSequentialIdsAndTheirOwnOutputFolders) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  const auto a = p.beginRun("simulate", "name: a\n", {}, {});
  const auto b = p.beginRun("simulate", "name: b\n", {}, {});
  EXPECT_EQ(a.id, "0001");
  EXPECT_EQ(b.id, "0002");
  EXPECT_EQ(a.output, "runs/0001-simulate");
  EXPECT_EQ(p.outputFolder(a), (fs::path(p.folder()) / "runs/0001-simulate").string());
  EXPECT_EQ(p.run("0002")->params, "name: b\n");
  EXPECT_EQ(p.run("0002")->status, RunStatus::Running);
  EXPECT_EQ(p.run("0002")->tool.rfind("adit ", 0), 0u);
  EXPECT_EQ(p.run("0003"), nullptr);
}

TEST(Project, AFinishedRunRecordsItsNamedInputsWithHashesStatusErrorAndTimes) {
  test::TempDir dir;
  std::string id;
  {
    Project p = Project::create(dir.file("proj"), "p");
    test::writeText(dir.file("in.bag"), "x");
    const auto r = p.beginRun("slam", "{}\n", {{"log", dir.file("in.bag")}, {"note", "a value"}}, {"log"});
    id = r.id;
    p.finishRun(r.id, {RunStatus::Failed, "in.bag: message 3: truncated", "", 1.5, ""});
    p.save();
    EXPECT_NE(errorOf([&] { p.finishRun(r.id, {}); }).find("finished already"), std::string::npos);
  }
  const Project back = Project::open(dir.file("proj"));
  const auto* run = back.run(id);
  ASSERT_NE(run, nullptr);
  EXPECT_EQ(run->status, RunStatus::Failed);
  EXPECT_EQ(run->error, "in.bag: message 3: truncated");
  EXPECT_FALSE(run->finished.empty());
  EXPECT_DOUBLE_EQ(run->duration_s, 1.5);
  ASSERT_EQ(run->inputs.size(), 2u);
  EXPECT_EQ(run->inputs[0].name, "log");
  EXPECT_EQ(run->inputs[0].value, fs::weakly_canonical(dir.file("in.bag")).string());
  EXPECT_EQ(run->inputs[0].sha256, kX);
  EXPECT_EQ(run->inputs[1].value, "a value");
  EXPECT_EQ(run->inputs[1].sha256, "");
  EXPECT_TRUE(back.outputs(*run).empty());
}

TEST(Project, ASucceededRunRecordsItsOutputsWithHashesAndAddsTheLogsItWrote) {
  test::TempDir dir;
  Project p = Project::create(dir.file("proj"), "p");
  const auto r = p.beginRun("simulate", "", {}, {});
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
  const auto& recorded = p.run(r.id)->outputs;
  ASSERT_EQ(recorded.size(), 5u);
  EXPECT_EQ(recorded[0].path, "runs/0001-simulate/log.bag");
  EXPECT_EQ(recorded[0].sha256, kX);
  // A map's hash covers its YAML and its image: another image, another hash.
  const std::string mapHash = recorded[3].sha256;
  EXPECT_NE(mapHash, core::sha256OfFile(out + "/truth_map.yaml"));
  ASSERT_EQ(p.logs().size(), 1u);
  EXPECT_EQ(p.logs()[0].path, "runs/0001-simulate/log.bag");
  EXPECT_EQ(p.producerOf(out + "/log.bag", "")->id, r.id);
}

TEST(Project, RunsLeftRunningByADeadProcessOpenAsInterrupted) {
  test::TempDir dir;
  {
    Project p = Project::create(dir.file("proj"), "p");
    p.beginRun("simulate", "", {}, {});
    p.save();
  }
  const Project back = Project::open(dir.file("proj"));
  EXPECT_EQ(back.runs().at(0).status, RunStatus::Interrupted);
}

TEST(Project, OpeningNamesTheFileAndKeyOfWhatIsWrong) {
  test::TempDir dir;
  const std::string f = dir.file("project.json");
  EXPECT_NE(errorOf([&] { Project::open(dir.path()); }).find("no such project file"), std::string::npos);
  test::writeText(f, "{ not json");
  EXPECT_NE(errorOf([&] { Project::open(f); }).find("not valid JSON"), std::string::npos);
  test::writeText(f, R"({"format": "adit-project", "format_version": 2, "name": "x", "created": "t", "logs": []})");
  EXPECT_NE(errorOf([&] { Project::open(f); }).find("key 'runs': missing"), std::string::npos);
  test::writeText(
      f,
      R"({"format": "adit-project", "format_version": 2, "name": "x", "created": "t", "logs": [{"path": 3, "added": "t"}], "runs": []})");
  const std::string typed = errorOf([&] { Project::open(f); });
  EXPECT_NE(typed.find("key 'logs[0].path': expected a string, found number"), std::string::npos) << typed;
  EXPECT_NE(typed.find(f), std::string::npos) << typed;
}

TEST(Project, AProjectFromANewerFormatIsRefusedNotMisread) {
  test::TempDir dir;
  test::writeText(
      dir.file("project.json"),
      R"({"format": "adit-project", "format_version": 3, "name": "x", "created": "t", "logs": [], "runs": []})");
  const std::string msg = errorOf([&] { Project::open(dir.path()); });
  EXPECT_NE(msg.find("format version 3 is not supported"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a newer Adit wrote it"), std::string::npos) << msg;
}

TEST(Project, SavingIsAtomicAndLeavesNoTemporaryFiles) {
  test::TempDir dir;
  {
    Project p = Project::create(dir.file("proj"), "p");
    for (int i = 0; i < 5; ++i) p.beginRun("simulate", "", {}, {});
    p.save();
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.file("proj.adit"))) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"project.json", "project.lock", "runs"}));
  EXPECT_EQ(Project::open(dir.file("proj")).runs().size(), 5u);
}

TEST(Project, AReadOnlyProjectCannotBeSaved) {
  test::TempDir dir;
  Project::create(dir.file("proj"), "p");
  Project ro = Project::open(dir.file("proj"), Access::ReadOnly);
  EXPECT_TRUE(ro.readOnly());
  EXPECT_NE(errorOf([&] { ro.save(); }).find("read-only"), std::string::npos);
}
