// Fuzz target: a review's JSON (the reviews of project.json, a findings run's findings.json)
// through review::reviewFromJson.
#include <cstddef>
#include <cstdint>

#include "engine/review/review.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string where = "findings.json";
  const std::string text(reinterpret_cast<const char*>(data), size);
  adit::fuzz::acceptOrRefuse(where, [&] { (void)adit::review::reviewFromJson(text, where); });
  return 0;
}
