#include "engine/project/project_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "engine/core/error.hpp"
#include "engine/core/utc_time.hpp"

namespace adit::project {
namespace {

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

std::string readAll(int fd) {
  std::string out;
  char buf[512];
  if (lseek(fd, 0, SEEK_SET) < 0) return out;
  for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

std::unique_ptr<ProjectLock> ProjectLock::acquire(const std::string& folder) {
  const std::string path = folder + "/project.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int e = errno;
    if (e == EROFS || e == EACCES || e == EPERM)
      throw core::Error(folder, "",
                        "is read-only here (" + std::string(std::strerror(e)) +
                            "); open the project read-only or copy it somewhere writable");
    throw core::Error(path, "", std::string("cannot create the project lock: ") + std::strerror(e));
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    // Who holds it: "PID HOST TIME" as the holder wrote it.
    std::string holder = readAll(fd);
    ::close(fd);
    if (e != EWOULDBLOCK) throw core::Error(path, "", std::string("cannot lock the project: ") + std::strerror(e));
    std::string pid = "?", host = "?", since = "?";
    if (!holder.empty()) {
      const auto a = holder.find(' '), b = holder.find(' ', a == std::string::npos ? a : a + 1);
      pid = holder.substr(0, a);
      if (a != std::string::npos) host = holder.substr(a + 1, b == std::string::npos ? b : b - a - 1);
      if (b != std::string::npos) since = holder.substr(b + 1);
    }
    if (pid == std::to_string(getpid())) pid += " (this process)";
    throw core::Error(folder, "",
                      "is locked by PID " + pid + " on " + host + " since " + since +
                          " (another Adit has the project open; close it there, or open it read-only)");
  }
  const std::string me = std::to_string(getpid()) + " " + hostName() + " " + core::utcNow() + "\n";
  if (ftruncate(fd, 0) != 0 || pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    const int e = errno;
    ::close(fd);
    throw core::Error(path, "", std::string("cannot write the project lock: ") + std::strerror(e));
  }
  return std::unique_ptr<ProjectLock>(new ProjectLock(fd));
}

ProjectLock::~ProjectLock() {
  // Empty the holder line before letting go, so a reader never names a holder that left.
  [[maybe_unused]] const int truncated = ftruncate(fd_, 0);
  flock(fd_, LOCK_UN);
  ::close(fd_);
}

}  // namespace adit::project
