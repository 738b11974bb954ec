// Fuzz target: a simulation scenario YAML through sim::loadScenario, as `adit simulate`
// reads it (every key, range and the geometry checked before anything is simulated).
#include <cstddef>
#include <cstdint>

#include "engine/sim/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("scenario.yaml", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::sim::loadScenario(path); });
  return 0;
}
