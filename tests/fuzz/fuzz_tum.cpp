// Fuzz target: a TUM trajectory file through io::readTrajectory (as `adit eval`,
// `convert` and the steps read trajectories; the extension picks the format).
#include <cstddef>
#include <cstdint>

#include "engine/io/trajectory_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("input.tum", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::io::readTrajectory(path); });
  return 0;
}
