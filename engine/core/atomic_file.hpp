#pragma once
// Atomic writes: the content goes to a temporary file next to the target, is flushed to
// disk, and is renamed over the target only when complete. A crash or an error midway
// leaves the previous file untouched and no half-written file behind.

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace adit::core {

/// Writes through a stream. Throws core::Error naming `path` on any I/O failure.
void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomic(const std::string& path, std::string_view bytes);

/// For libraries that want a file name (PCL, rosbag): `write` receives a temporary
/// path in the target's folder with the target's extension; on success it is renamed
/// to `path`, on an exception it is removed and the exception propagates.
void writeViaTempPath(const std::string& path, const std::function<void(const std::string& tmp)>& write);

/// For writers that keep a file open over many calls (the bag writer): a temporary path
/// next to `path` with its extension kept, and the step that fsyncs it and renames it over
/// `path` (removing it and throwing core::Error naming `path` on failure).
std::string tempPathFor(const std::string& path);
void commitTempFile(const std::string& tmp, const std::string& path);

/// Creates a folder and its parents (nothing when it exists); throws core::Error naming it
/// and the system's reason when it cannot.
void createFolder(const std::string& path);

/// Reads a whole file; throws core::Error naming `path` if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace adit::core
