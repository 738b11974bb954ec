#pragma once
// Wall-clock times as Adit writes them into projects and reports: ISO 8601 UTC to the
// second ("2026-01-12T08:30:12Z").

#include <ctime>
#include <string>

namespace adit::core {

std::string utcNow();
std::string utcTime(std::time_t t);

}  // namespace adit::core
