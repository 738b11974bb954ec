// Fuzz target: a parameter YAML (`adit <step> --params FILE`, a run's params.yaml), loaded
// into the parameters of every step of the registry as the CLI and the studio load it
// (StepParams::loadYaml: unknown keys, types, ranges and lists of structs checked).
#include <cstddef>
#include <cstdint>

#include "engine/core/atomic_file.hpp"
#include "engine/project/step_registry.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("params.yaml", data, size);
  const std::string yaml = adit::core::readFile(path);
  for (const adit::project::Step& step : adit::project::steps()) {
    const auto params = step.makeParams();
    adit::fuzz::acceptOrRefuse(path, [&] { params->loadYaml(yaml, path); });
  }
  return 0;
}
