// Fuzz target: a pipeline recipe through pipeline::loadRecipe, as `adit pipeline` reads it
// (keys, tasks, references, every step's parameters checked before anything runs).
#include <cstddef>
#include <cstdint>

#include "engine/pipeline/recipe.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("recipe.yaml", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::pipeline::loadRecipe(path); });
  return 0;
}
