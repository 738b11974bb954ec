// What faults do to a project: a full disk while saving, exporting or importing gives a clear
// message and loses nothing; an import killed at random points leaves every recorded version
// whole and never blocks the next import; a read-only project folder is said as such, also
// when the tests run as root (the check drops to an unprivileged user).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <thread>

#include "engine/bundle/keys.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/grid_map.hpp"
#include "engine/core/sha256.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/project/map_workflow.hpp"
#include "engine/project/project.hpp"
#include "tests/support/fault_injection.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
namespace fs = std::filesystem;

namespace {

// A 400 x 400 room: its PGM is 160 kB, more than the limit the tests set.
void writeRoom(const std::string& yaml) {
  core::GridMap m(400, 400, 0.05, core::Pose2(0, 0, 0), core::GridMap::kUnknown);
  for (int y = 10; y < 390; ++y)
    for (int x = 10; x < 390; ++x) m.at(x, y) = (x == 10 || y == 10 || x == 389 || y == 389) ? 100 : 0;
  io::writeGridMap(yaml, m);
}

}  // namespace

TEST(ProjectFaults, AFullDiskWhileSavingSaysSoAndTheSavedProjectStays) {
  test::TempDir dir;
  {
    Project p = Project::create(dir.file("zone"), "zone");
    p.beginRun("simulate", "", {}, {});
    p.save();
  }
  const test::ChildOutcome o = test::withFileSizeLimit(4096, [&] {
    Project p = Project::open(dir.file("zone"));
    for (int i = 0; i < 40; ++i) p.beginRun("simulate", std::string(200, 'p'), {}, {});
    p.save();
  });
  ASSERT_TRUE(o.threw_error) << o.message;
  EXPECT_NE(o.message.find("project.json: write failed: File too large (is the disk full?)"), std::string::npos)
      << o.message;
  const Project p = Project::open(dir.file("zone"), Project::Access::ReadOnly);
  EXPECT_EQ(p.runs().size(), 1u);
}

TEST(ProjectFaults, AFullDiskWhileImportingOrExportingLeavesNoVersionOrBundleBehind) {
  test::TempDir dir;
  writeRoom(dir.file("room.yaml"));
  {
    Project p = Project::create(dir.file("zone"), "zone");
    p.save();
  }
  const test::ChildOutcome imported = test::withFileSizeLimit(64 * 1024, [&] {
    Project p = Project::open(dir.file("zone"));
    p.importMap("room", dir.file("room.yaml"));
  });
  ASSERT_TRUE(imported.threw_error) << imported.message;
  EXPECT_NE(imported.message.find("cannot be copied into the project"), std::string::npos) << imported.message;
  EXPECT_FALSE(fs::exists(dir.file("zone.adit/maps/room/v0001")));
  EXPECT_FALSE(fs::exists(dir.file("zone.adit/maps/room/v0001.partial")));
  // With room, the import works, and a bundle that does not fit is not written at all.
  Project p = Project::open(dir.file("zone"));
  p.importMap("room", dir.file("room.yaml"));
  p.save();
  const bundle::KeyPair key = bundle::createKey(dir.file("keys"), "site");
  const test::ChildOutcome exported = test::withFileSizeLimit(8 * 1024, [&] {
    project::ExportOptions o;
    o.force = true, o.force_reason = "a test of a full disk";
    project::exportVersion(p, "room", "v0001", key, dir.file("room.aditbundle"), o);
  });
  ASSERT_TRUE(exported.threw_error) << exported.message;
  EXPECT_NE(exported.message.find("disk full"), std::string::npos) << exported.message;
  EXPECT_FALSE(fs::exists(dir.file("room.aditbundle")));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(ProjectFaults, AnImportKilledAtRandomPointsLeavesWholeVersionsAndTheNextImportWorks) {
  test::TempDir dir;
  writeRoom(dir.file("room.yaml"));
  { Project::create(dir.file("zone"), "zone"); }
  std::mt19937 rng(7);
  for (int round = 0; round < 15; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      Project p = Project::open(dir.file("zone"));
      for (int i = 0; i < 1000; ++i) {
        p.importMap("room", dir.file("room.yaml"));
        p.save();
      }
      _exit(0);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(500, 30000)(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    // Every version the project records is whole: its content hash is the room's.
    Project p = Project::open(dir.file("zone"));
    if (const project::MapRecord* m = p.map("room")) {
      for (const project::MapVersion& v : m->versions)
        EXPECT_EQ(p.hashOf(p.absolutePath(v.path)), v.sha256) << "round " << round << " " << v.id;
    }
    // And the next import is not blocked by what the killed one left.
    p.importMap("room", dir.file("room.yaml"));
    p.save();
  }
  const Project p = Project::open(dir.file("zone"), Project::Access::ReadOnly);
  ASSERT_NE(p.map("room"), nullptr);
  EXPECT_GE(p.map("room")->versions.size(), 15u);
}

TEST(ProjectFaults, AReadOnlyProjectFolderIsSaidAsSuchEvenToRoot) {
  test::TempDir dir;
  { Project::create(dir.file("zone"), "zone"); }
  fs::remove(dir.file("zone.adit/project.lock"));
  // The unprivileged user may enter the test's folder but not write into the project's.
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir.file("zone.adit"), fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir.file("zone.adit/project.json"),
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
  const test::ChildOutcome o = test::asUnprivilegedUser([&] { Project::open(dir.file("zone")); });
  ASSERT_TRUE(o.threw_error) << o.message;
  EXPECT_NE(o.message.find("is read-only here"), std::string::npos) << o.message;
  // Read-only access still works for that user.
  const test::ChildOutcome readOnly =
      test::asUnprivilegedUser([&] { Project::open(dir.file("zone"), Project::Access::ReadOnly); });
  EXPECT_FALSE(readOnly.threw_error) << readOnly.message;
}
