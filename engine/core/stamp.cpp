#include "engine/core/stamp.hpp"

#include <fmt/format.h>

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
  const char* sign = negative ? "-" : "";
  if (decimals == 0) return fmt::format("{}{}", sign, whole);
  return fmt::format("{}{}.{:0{}}", sign, whole, frac, decimals);
}

}  // namespace adit::core
