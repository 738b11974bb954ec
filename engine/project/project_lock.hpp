#pragma once
// The lock of a project opened for writing (internal to engine/project): an flock on
// <project>/project.lock, which also holds "PID HOST TIME" of the holder so that a second
// process can say who has it. The kernel drops the lock when the holder dies, so a crash
// never leaves a project locked; the file itself stays (removing it would let two
// processes lock two different files).

#include <memory>
#include <string>

namespace adit::project {

class ProjectLock {
 public:
  /// Throws core::Error("<folder>", "", "is locked by PID 123 on HOST since TIME ...") when
  /// another process (or another open of this one) holds it, and for a folder where the
  /// lock cannot be made (read-only: says so).
  static std::unique_ptr<ProjectLock> acquire(const std::string& folder);
  ~ProjectLock();
  ProjectLock(const ProjectLock&) = delete;
  ProjectLock& operator=(const ProjectLock&) = delete;

 private:
  explicit ProjectLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace adit::project
