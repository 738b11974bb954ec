#include "tests/support/fault_injection.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <exception>

#include "engine/core/error.hpp"

namespace adit::test {
namespace {

// The child reports through a pipe: one byte (E for core::Error, O for another exception,
// N for none), then the message.
ChildOutcome inChild(const std::function<void()>& setup, const std::function<void()>& work) {
  int fds[2];
  if (pipe(fds) != 0) return {false, std::string("pipe: ") + std::strerror(errno)};
  const pid_t child = fork();
  if (child < 0) return {false, std::string("fork: ") + std::strerror(errno)};
  if (child == 0) {
    close(fds[0]);
    std::string report = "N";
    try {
      setup();
      work();
    } catch (const core::Error& e) {
      report = std::string("E") + e.what();
    } catch (const std::exception& e) {
      report = std::string("O") + e.what();
    }
    const ssize_t n = write(fds[1], report.data(), report.size());
    _exit(n == static_cast<ssize_t>(report.size()) ? 0 : 1);
  }
  close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (got.empty()) return {false, "the child ended without a word (status " + std::to_string(status) + ")"};
  if (got[0] == 'E') return {true, got.substr(1)};
  if (got[0] == 'O') return {false, "another exception: " + got.substr(1)};
  return {false, "no error"};
}

}  // namespace

ChildOutcome withFileSizeLimit(std::size_t bytes, const std::function<void()>& work) {
  return inChild(
      [bytes] {
        std::signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of killing the child
        const rlimit limit{static_cast<rlim_t>(bytes), static_cast<rlim_t>(bytes)};
        if (setrlimit(RLIMIT_FSIZE, &limit) != 0) throw std::runtime_error("setrlimit failed");
      },
      work);
}

ChildOutcome asUnprivilegedUser(const std::function<void()>& work) {
  return inChild(
      [] {
        if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))
          throw std::runtime_error("cannot become nobody");
      },
      work);
}

}  // namespace adit::test
