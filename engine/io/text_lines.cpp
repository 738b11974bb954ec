#include "engine/io/text_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"

namespace adit::io::text {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

// "[+-]digits[.digits]" (at least one digit in total) converted exactly.
std::optional<core::Stamp> parsePlainDecimal(std::string_view s) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  const std::size_t dot = s.find('.');
  const std::string_view whole = s.substr(0, dot);
  const std::string_view frac = dot == std::string_view::npos ? std::string_view{} : s.substr(dot + 1);
  if (whole.empty() && frac.empty()) return std::nullopt;
  for (char c : whole)
    if (!isDigit(c)) return std::nullopt;
  for (char c : frac)
    if (!isDigit(c)) return std::nullopt;
  constexpr std::int64_t kMaxSeconds = std::numeric_limits<std::int64_t>::max() / 1000000000LL - 1;
  std::int64_t sec = 0;
  for (char c : whole) {
    sec = sec * 10 + (c - '0');
    if (sec > kMaxSeconds) return std::nullopt;
  }
  std::int64_t ns = 0;
  for (std::size_t i = 0; i < 9; ++i) ns = ns * 10 + (i < frac.size() ? frac[i] - '0' : 0);
  if (frac.size() > 9 && frac[9] >= '5') ++ns;  // round half away from zero on the magnitude
  const std::int64_t total = sec * 1000000000LL + ns;
  return core::Stamp::fromNanoseconds(negative ? -total : total);
}

}  // namespace

void forEachDataLine(std::string_view text,
                     const std::function<void(int number, const std::vector<std::string_view>& fields)>& line) {
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    std::size_t first = 0;
    while (first < raw.size() && isBlank(raw[first])) ++first;
    if (first == raw.size() || raw[first] == '#') continue;
    line(number, split(raw));
  }
}

std::optional<double> parseDouble(std::string_view token) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty() || token[0] == '+') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> parseNumberList(std::string_view text) {
  std::vector<double> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string_view item = text.substr(start, comma - start);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    const auto v = parseDouble(item);
    if (!v) return std::nullopt;
    out.push_back(*v);
    if (comma == text.size()) return out;
    start = comma + 1;
  }
}

std::optional<core::Stamp> parseSeconds(std::string_view token) {
  if (auto exact = parsePlainDecimal(token)) return exact;
  const auto v = parseDouble(token);
  if (!v || !std::isfinite(*v) || std::abs(*v) > 9.2e9) return std::nullopt;
  return core::Stamp::fromSeconds(*v);
}

std::string formatDouble(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;  // 64 characters always suffice for a double
  return std::string(buf, end);
}

std::string formatDouble(double v, int digits) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  (void)ec;
  return std::string(buf, end);
}

std::vector<double> parseFiniteNumbers(std::string_view text, std::size_t count, const std::string& format,
                                       const std::string& source, const std::string& what) {
  const auto v = parseNumberList(text);
  if (!v || v->size() != count || !std::all_of(v->begin(), v->end(), [](double d) { return std::isfinite(d); }))
    throw core::Error(source, what,
                      "'" + std::string(text) + "' is not " + format + " (" + std::to_string(count) + " numbers)");
  return *v;
}

core::Pose2 parsePose2Deg(std::string_view text, const std::string& what, const std::string& source) {
  const std::vector<double> v = parseFiniteNumbers(text, 3, "x,y,yaw_deg", source, what);
  return core::Pose2(v[0], v[1], core::deg2rad(v[2]));
}

}  // namespace adit::io::text
