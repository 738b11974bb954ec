// A project open for writing is locked: a second writer (in this process or another) is
// told who holds it, a reader is not stopped, and a dead holder leaves no lock behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "engine/project/project.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;

TEST(ProjectLock, ASecondWriterInTheSameProcessIsToldWhoHoldsTheProject) {
  test::TempDir dir;
  const Project holder = Project::create(dir.file("zone"), "zone");
  const std::string msg = test::errorOf([&] { Project::open(dir.file("zone")); });
  EXPECT_NE(msg.find("is locked by PID " + std::to_string(getpid()) + " (this process) on "), std::string::npos) << msg;
  EXPECT_NE(msg.find(" since 20"), std::string::npos) << msg;
  // Reading is never locked out.
  EXPECT_EQ(Project::open(dir.file("zone"), Project::Access::ReadOnly).name(), "zone");
}

TEST(ProjectLock, ASecondProcessGetsTheHoldersPidAndTheLockGoesWithTheHolder) {
  test::TempDir dir;
  Project::create(dir.file("zone"), "zone");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The other process: holds the project until it is killed.
    const Project p = Project::open(dir.file("zone"));
    const char ok = 1;
    [[maybe_unused]] const auto n = write(ready[1], &ok, 1);
    pause();
    _exit(0);
  }
  char ok = 0;
  ASSERT_EQ(read(ready[0], &ok, 1), 1);
  const std::string msg = test::errorOf([&] { Project::open(dir.file("zone")); });
  EXPECT_NE(msg.find("is locked by PID " + std::to_string(child) + " on "), std::string::npos) << msg;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  // The kernel dropped the dead holder's lock: the project opens for writing again.
  EXPECT_EQ(Project::open(dir.file("zone")).name(), "zone");
  close(ready[0]);
  close(ready[1]);
}

// A read-only project folder: ProjectFaults.AReadOnlyProjectFolderIsSaidAsSuchEvenToRoot.
