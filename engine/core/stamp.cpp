#include "engine/core/stamp.hpp"

#include <cstdio>
#include <cstdlib>

namespace adit::core {

std::string formatSeconds(Stamp s, int decimals) {
  const bool negative = s.ns < 0;
  const std::uint64_t mag = negative ? static_cast<std::uint64_t>(-(s.ns + 1)) + 1 : static_cast<std::uint64_t>(s.ns);
  std::uint64_t whole = mag / 1000000000ULL;
  std::uint64_t frac = mag % 1000000000ULL;
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  // Round the fraction to the requested number of decimals.
  std::uint64_t scale = 1;
  for (int i = decimals; i < 9; ++i) scale *= 10;
  frac = (frac + scale / 2) / scale;
  std::uint64_t limit = 1;
  for (int i = 0; i < decimals; ++i) limit *= 10;
  if (frac >= limit) {
    frac -= limit;
    ++whole;
  }
  char buf[64];
  if (decimals == 0) {
    std::snprintf(buf, sizeof buf, "%s%llu", negative ? "-" : "", static_cast<unsigned long long>(whole));
  } else {
    std::snprintf(buf, sizeof buf, "%s%llu.%0*llu", negative ? "-" : "", static_cast<unsigned long long>(whole),
                  decimals, static_cast<unsigned long long>(frac));
  }
  return buf;
}

}  // namespace adit::core
