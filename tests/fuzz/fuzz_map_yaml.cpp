// Fuzz target: the YAML of a map_server / nav2 grid map (io::readGridMap, as `adit` loads
// every map), next to a valid 4 x 3 PGM named map.pgm that the seeds' `image:` points to.
#include <cstddef>
#include <cstdint>

#include "engine/io/grid_map_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string image =
      adit::fuzz::writeScratch("map.pgm", std::string("P5\n4 3\n255\n") + std::string(12, '\xfe'));
  const std::string path = adit::fuzz::writeScratch("map.yaml", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] { (void)adit::io::readGridMap(path); });
  return 0;
}
