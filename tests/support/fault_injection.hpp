#pragma once
// Faults for robustness tests, each run in a forked child so that the test process is not
// touched: a full disk (the file-size limit RLIMIT_FSIZE, under which a write past the limit
// fails with EFBIG as it fails with ENOSPC on a full disk) and an unprivileged user (root
// writes into read-only folders, so the check drops to "nobody" first).

#include <cstddef>
#include <functional>
#include <string>

namespace adit::test {

/// How the work ended in the child.
struct ChildOutcome {
  bool threw_error = false;  ///< a core::Error
  std::string message;       ///< its what(), or a description of any other ending
};

/// Runs `work` in a child whose writes may not make a file larger than `bytes`.
ChildOutcome withFileSizeLimit(std::size_t bytes, const std::function<void()>& work);

/// Runs `work` in a child running as the user nobody (uid and gid 65534) when this process is
/// root, as this user otherwise.
ChildOutcome asUnprivilegedUser(const std::function<void()>& work);

}  // namespace adit::test
