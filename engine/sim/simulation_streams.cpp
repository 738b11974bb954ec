#include "engine/sim/simulation_streams.hpp"

#include <queue>

namespace adit::sim {

void mergeStreams(std::vector<std::unique_ptr<Stream>>& streams, io::LogWriter& writer,
                  const std::function<void(const Stream&)>& onEmit) {
  using Entry = std::pair<std::int64_t, std::size_t>;  // (receive ns, stream index), earliest first
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    core::Stamp t;
    if (streams[i]->peek(t)) queue.emplace(t.ns, i);
  }
  while (!queue.empty()) {
    const std::size_t i = queue.top().second;
    queue.pop();
    streams[i]->emit(writer);
    onEmit(*streams[i]);
    core::Stamp t;
    if (streams[i]->peek(t)) queue.emplace(t.ns, i);
  }
}

}  // namespace adit::sim
