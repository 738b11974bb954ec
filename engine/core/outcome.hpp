#pragma once
// How a piece of engine work ended, in one place for the CLI (exit codes), the project
// (run status) and the studio (job state): core::Error is bad input (the engine's
// message), core::Cancelled a cancel request, anything else a bug in Adit (an internal
// error, said plainly).

#include <exception>
#include <functional>
#include <string>

namespace adit::core {

enum class OutcomeKind { Succeeded, Failed, Cancelled, InternalError };

struct Outcome {
  OutcomeKind kind = OutcomeKind::Succeeded;
  /// "" when succeeded; the engine's message when failed; "cancelled"; "internal error: ..."
  std::string message;
  bool ok() const { return kind == OutcomeKind::Succeeded; }
};

/// The outcome of an exception in flight (call inside a catch block, or with any
/// exception_ptr). Never throws.
Outcome outcomeOf(const std::exception_ptr& e) noexcept;

/// Runs `work` and says how it ended. Never throws.
Outcome runCatching(const std::function<void()>& work) noexcept;

/// The `adit` exit code of an outcome: 0 succeeded, 1 failed or cancelled, 3 internal error.
int exitCodeOf(OutcomeKind kind);

}  // namespace adit::core
