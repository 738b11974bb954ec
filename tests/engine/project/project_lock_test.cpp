// A project open for writing is locked: a second writer (in this process or another) is
// told who holds it, a reader is not stopped, and a dead holder leaves no lock behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <thread>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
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

// Threads of one process take turns writing a project (as two studio windows or the studio
// and a pipeline might): exactly one holds it at a time, the others are told it is locked,
// and readers in other threads only ever read a whole project.json. Also run under
// ThreadSanitizer (tests/concurrency).
TEST(ProjectLock, ThreadsRacingForAProjectHoldItOneAtATimeAndReadersSeeWholeFiles) {
  test::TempDir dir;
  Project::create(dir.file("zone"), "zone");
  const std::string log = dir.file("drive.bag");
  core::writeFileAtomic(log, "not read, only hashed");
  std::atomic<int> holders{0}, most{0}, writes{0}, refused{0}, bad{0};
  std::atomic<bool> stop{false};
  auto writer = [&] {
    for (int i = 0; i < 40; ++i) {
      try {
        Project p = Project::open(dir.file("zone"));
        const int now = ++holders;
        for (int m = most.load(); now > m && !most.compare_exchange_weak(m, now);) {
        }
        if (!p.removeLog(log)) p.addLog(log);  // a change for save() to write
        p.save();
        ++writes;
        --holders;
      } catch (const core::Error& e) {
        if (std::string(e.what()).find("is locked by PID") == std::string::npos) ++bad;
        ++refused;
      }
    }
  };
  auto reader = [&] {
    while (!stop.load()) {
      try {
        (void)Project::open(dir.file("zone"), Project::Access::ReadOnly).name();
      } catch (const core::Error&) {
        ++bad;
      }
    }
  };
  std::vector<std::thread> threads;
  threads.emplace_back(reader);
  for (int t = 0; t < 3; ++t) threads.emplace_back(writer);
  for (std::size_t t = 1; t < threads.size(); ++t) threads[t].join();
  stop.store(true);
  threads[0].join();
  EXPECT_EQ(most.load(), 1);
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(writes.load() + refused.load(), 120);
  EXPECT_GT(writes.load(), 0);
  EXPECT_EQ(Project::open(dir.file("zone")).name(), "zone");
}

// A read-only project folder: ProjectFaults.AReadOnlyProjectFolderIsSaidAsSuchEvenToRoot.
