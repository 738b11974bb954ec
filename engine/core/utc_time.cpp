#include "engine/core/utc_time.hpp"

namespace adit::core {

std::string utcTime(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string utcNow() { return utcTime(std::time(nullptr)); }

}  // namespace adit::core
