#include "engine/core/outcome.hpp"

#include "engine/core/error.hpp"

namespace adit::core {

Outcome outcomeOf(const std::exception_ptr& e) noexcept {
  if (!e) return {};
  try {
    std::rethrow_exception(e);
  } catch (const Cancelled&) {
    return {OutcomeKind::Cancelled, "cancelled"};
  } catch (const Error& err) {
    return {OutcomeKind::Failed, err.what()};
  } catch (const std::exception& err) {
    return {OutcomeKind::InternalError, std::string("internal error: ") + err.what()};
  } catch (...) {
    return {OutcomeKind::InternalError, "internal error"};
  }
}

Outcome runCatching(const std::function<void()>& work) noexcept {
  try {
    work();
    return {};
  } catch (...) {
    return outcomeOf(std::current_exception());
  }
}

int exitCodeOf(OutcomeKind kind) {
  switch (kind) {
    case OutcomeKind::Succeeded: return 0;
    case OutcomeKind::Failed:
    case OutcomeKind::Cancelled: return 1;
    case OutcomeKind::InternalError: return 3;
  }
  return 3;
}

}  // namespace adit::core
