// Fuzz target: a whole ROS1 bag file as `adit info` and the steps read it: open (layout
// check, index, topic summaries), the static transforms, then every record of every topic
// Adit decodes, in bag-time order.
#include <cstddef>
#include <cstdint>

#include "engine/io/bag_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = adit::fuzz::writeScratch("input.bag", data, size);
  adit::fuzz::acceptOrRefuse(path, [&] {
    const adit::io::LogReader log(path);
    (void)log.staticTransforms();
    std::vector<std::string> topics;
    for (const auto& t : log.topics())
      if (t.kind != adit::io::MessageKind::Other) topics.push_back(t.name);
    if (topics.empty()) return;
    adit::io::LogStream stream = log.stream(topics);
    while (stream.next()) {
    }
  });
  return 0;
}
