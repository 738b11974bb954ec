// Fuzz target: the PNG image of a grid map, read through io::readGridMap (as `adit` loads
// every map) from a fixed YAML that names it; trinary and scale modes alternate by input.
#include <cstddef>
#include <cstdint>

#include "engine/io/grid_map_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string trinary = adit::fuzz::writeScratch(
      "trinary.yaml",
      "image: map.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  static const std::string scale =
      adit::fuzz::writeScratch("scale.yaml",
                               "image: map.png\nmode: scale\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: "
                               "0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string image = adit::fuzz::writeScratch("map.png", data, size);
  const std::string& yaml = size % 2 == 0 ? trinary : scale;
  adit::fuzz::acceptOrRefuse(image, [&] { (void)adit::io::readGridMap(yaml); });
  return 0;
}
