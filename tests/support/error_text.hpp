#pragma once
// The message of the core::Error a callable throws, or "no error": for tests that check
// what a user would read.

#include <string>

#include "engine/core/error.hpp"

namespace adit::test {

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace adit::test
