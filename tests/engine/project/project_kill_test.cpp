// A writer killed at any moment leaves project.json readable at a state it saved: never a
// partial file under the final name. The writer's leftover temporary file is cleared by the
// next writer.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <thread>

#include "engine/project/project.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
namespace fs = std::filesystem;

TEST(ProjectKill, AWriterKilledAtRandomPointsLeavesTheLastSavedProjectReadable) {
  test::TempDir dir;
  Project::create(dir.file("zone"), "zone");
  std::mt19937 rng(42);
  std::size_t before = 0;
  for (int round = 0; round < 25; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Save after every new run, as fast as it can, until killed.
      Project p = Project::open(dir.file("zone"));
      for (int i = 0; i < 100000; ++i) {
        p.beginRun("simulate", std::string(static_cast<std::size_t>(i % 7) * 300, 'p'), {}, {});
        p.save();
      }
      _exit(0);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(200, 40000)(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    // Readable, and at a state the writer saved: never fewer runs than before.
    const Project p = Project::open(dir.file("zone"), Project::Access::ReadOnly);
    EXPECT_GE(p.runs().size(), before) << "round " << round;
    before = p.runs().size();
    for (const auto& e : fs::directory_iterator(dir.file("zone.adit"))) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "project.json" || name == "project.lock" || name == "runs" ||
                  name.find(".tmp-") != std::string::npos)
          << name;
    }
  }
  EXPECT_GT(before, 0u) << "the writer never got to save";
  // The next writer clears what a killed one left.
  { const Project p = Project::open(dir.file("zone")); }
  for (const auto& e : fs::directory_iterator(dir.file("zone.adit")))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}
