#pragma once
// Locale-independent text helpers for the line-based file formats of engine/io (TUM,
// KITTI, times files): splitting into data lines with their line numbers, exact number
// parsing (std::from_chars, unaffected by the C locale a GUI may set), exact decimal
// seconds -> nanoseconds, shortest round-trip number printing, and the values users type
// (number lists, "x,y,yaw_deg" poses) for the steps.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"

namespace adit::io::text {

/// Calls `line(number, fields)` for every line of `text` that is not blank and does not
/// start with '#' (after leading blanks); fields are split on spaces, tabs and '\r'.
/// Line numbers start at 1.
void forEachDataLine(std::string_view text,
                     const std::function<void(int number, const std::vector<std::string_view>& fields)>& line);

/// The whole token as a double ("1.5", "-2e-3", "+4", "nan", "inf"); nullopt if it is not a number.
std::optional<double> parseDouble(std::string_view token);

/// Comma-separated numbers ("1.5, -2,3e-1"), blanks around each allowed; nullopt if any item
/// is not a number (callers check the count and finiteness they need).
std::optional<std::vector<double>> parseNumberList(std::string_view text);

/// Exactly `count` finite comma-separated numbers; throws core::Error(source, what, "'TEXT'
/// is not FORMAT (COUNT numbers)") otherwise. `format` says what they are ("x,y,yaw_deg").
std::vector<double> parseFiniteNumbers(std::string_view text, std::size_t count, const std::string& format,
                                       const std::string& source, const std::string& what);

/// A planar pose typed as "x,y,yaw_deg" (a start pose, a merge's initial guess): yaw
/// returned in radians. Throws core::Error as parseFiniteNumbers.
core::Pose2 parsePose2Deg(std::string_view text, const std::string& what, const std::string& source = "");

/// Decimal seconds to nanoseconds. Plain decimals ("1700000000.123456789") are converted
/// exactly (digits past the ninth decimal are rounded); exponent forms ("1.5e+09") go
/// through double. nullopt if not a finite number within the int64 nanosecond range.
std::optional<core::Stamp> parseSeconds(std::string_view token);

/// Shortest text that reads back to exactly `v` ("0.1", "-1.25e-10").
std::string formatDouble(double v);
/// `v` with at most `digits` significant digits, for messages ("1.002", "0.01").
std::string formatDouble(double v, int digits);

}  // namespace adit::io::text
