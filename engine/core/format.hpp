#pragma once
// printf-style formatting into a std::string, for messages and report tables. The
// arguments go through C varargs, so each must be the type its conversion names (%f a
// double, %zu a size_t, %s a const char*).

#include <cstdio>
#include <string>

namespace adit::core {

template <class... Args>
std::string formatf(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return {};
  std::string out(static_cast<std::size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

}  // namespace adit::core
