#pragma once
// The header every JSON report and record Adit writes starts from, so that any file can
// say what it is and who wrote it:
//   { "format": "adit-slam", "format_version": 1, "tool": "adit 0.1.0",
//     "created": "2026-01-12T08:30:12Z", ... }
// Readers check "format" and refuse a "format_version" newer than they know.

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace adit::core {

/// "adit 0.1.0": the tool and its version, as recorded in reports and projects.
std::string toolVersion();

/// A JSON object holding the four header keys; the writer adds its own keys to it.
nlohmann::json reportHeader(const std::string& format, int formatVersion);

/// Throws core::Error naming `file` unless `j` is an object whose "format" is `format`
/// and whose "format_version" is an integer from 1 to `newestKnown`. Returns the version.
int checkReportHeader(const nlohmann::json& j, const std::string& format, int newestKnown, const std::string& file);

}  // namespace adit::core
