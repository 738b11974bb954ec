// Fuzz target: a zones file (keepout / speed zones, target poses) through
// bundle::readZoneSet, as `adit zones --import FILE` reads it.
#include <cstddef>
#include <cstdint>

#include "engine/bundle/zones.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string where = "zones.json";
  const std::string text(reinterpret_cast<const char*>(data), size);
  adit::fuzz::acceptOrRefuse(where, [&] { (void)adit::bundle::readZoneSet(text, where); });
  return 0;
}
