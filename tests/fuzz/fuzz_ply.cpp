// Fuzz target: a PLY point cloud file through io::readPointCloud (as `adit` reads survey
// maps, clouds to convert and bundle clouds).
#include <cstddef>
#include <cstdint>

#include "engine/io/point_cloud_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("input.ply", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] {
    std::size_t dropped = 0;
    (void)adit::io::readPointCloud(path, &dropped);
  });
  return 0;
}
