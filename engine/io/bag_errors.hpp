#pragma once
// Internal to engine/io. Turns whatever rosbag, roscpp serialization, lz4/bz2 or our
// decoders throw into one core::Error naming the file and the record.

#include <new>
#include <stdexcept>
#include <string>

#include "engine/core/error.hpp"

namespace adit::io::detail {

/// Call inside a catch block: rethrows the active exception as core::Error(path, record, ...).
/// Our decoders' core::Error keeps its reason (one that names a file already passes through
/// unchanged); anything else reads "truncated or corrupt bag (...)".
[[noreturn]] inline void rethrowAsError(const std::string& path, const std::string& record) {
  try {
    throw;
  } catch (const core::Error& e) {
    if (!e.file().empty()) throw;  // already names its file and record
    throw core::Error(path, record, e.reason());
  } catch (const std::bad_alloc&) {
    throw core::Error(path, record, "truncated or corrupt bag (a length field asks for more memory than there is)");
  } catch (const std::exception& e) {
    throw core::Error(path, record, std::string("truncated or corrupt bag (") + e.what() + ")");
  } catch (...) {
    throw core::Error(path, record, "truncated or corrupt bag (unknown error)");
  }
}

}  // namespace adit::io::detail
