#include "engine/core/report_header.hpp"

#include <nlohmann/json.hpp>

#include "adit_version.hpp"
#include "engine/core/error.hpp"
#include "engine/core/utc_time.hpp"

namespace adit::core {

std::string toolVersion() { return std::string("adit ") + ADIT_VERSION_STRING; }

nlohmann::json reportHeader(const std::string& format, int formatVersion) {
  return {{"format", format}, {"format_version", formatVersion}, {"tool", toolVersion()}, {"created", utcNow()}};
}

int checkReportHeader(const nlohmann::json& j, const std::string& format, int newestKnown, const std::string& file) {
  if (!j.is_object()) throw Error(file, "", "is not an Adit " + format + " file (expected a JSON object)");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != format)
    throw Error(file, "key 'format'", "is not an Adit " + format + " file");
  if (!j.contains("format_version") || !j["format_version"].is_number_integer())
    throw Error(file, "key 'format_version'", "missing or not an integer");
  const int v = j["format_version"].get<int>();
  if (v < 1 || v > newestKnown)
    throw Error(file, "key 'format_version'",
                "format version " + std::to_string(v) + " is not supported (this Adit reads versions 1 to " +
                    std::to_string(newestKnown) + "; a newer Adit wrote it)");
  return v;
}

}  // namespace adit::core
