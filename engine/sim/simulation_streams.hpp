#pragma once
// The sensor streams of a simulated log, merged in receive-time order into the bag.
// Each stream knows when its next message arrives and how to produce and write it.

#include <functional>
#include <memory>
#include <vector>

#include "engine/core/stamp.hpp"

namespace adit::io {
class LogWriter;
}

namespace adit::sim {

class Stream {
 public:
  virtual ~Stream() = default;
  /// Receive time of the next message; false when the stream is exhausted.
  virtual bool peek(core::Stamp& receive) const = 0;
  /// Produces and writes the next message.
  virtual void emit(io::LogWriter& writer) = 0;
};

/// Writes every stream's messages in receive-time order; `onEmit` is called after each
/// message with the stream that wrote it (for progress and cancellation).
void mergeStreams(std::vector<std::unique_ptr<Stream>>& streams, io::LogWriter& writer,
                  const std::function<void(const Stream&)>& onEmit);

}  // namespace adit::sim
