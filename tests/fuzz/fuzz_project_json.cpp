// Fuzz target: project.json through project::Project::open, read-only, as `adit project
// show` and every command given --project open a project folder.
#include <cstddef>
#include <cstdint>

#include "engine/project/project.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("demo.adit/project.json", data, size);
  const std::string folder = adit::fuzz::scratchPath("demo.adit");
  adit::fuzz::acceptOrRefuse(
      path, [&] { (void)adit::project::Project::open(folder, adit::project::Project::Access::ReadOnly); });
  return 0;
}
