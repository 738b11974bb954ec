#pragma once
// Time stamps: signed 64-bit nanoseconds since the Unix epoch (or since any fixed
// origin a log uses). All engine time arithmetic happens in integer nanoseconds; seconds
// as double appear only at the edges (file formats, printing).

#include <cmath>
#include <cstdint>
#include <string>

namespace adit::core {

struct Stamp {
  std::int64_t ns = 0;

  static constexpr Stamp fromNanoseconds(std::int64_t n) { return Stamp{n}; }
  /// Rounds to the nearest nanosecond.
  static Stamp fromSeconds(double s) { return Stamp{static_cast<std::int64_t>(std::llround(s * 1e9))}; }
  /// ROS header time: unsigned seconds + nanoseconds.
  static constexpr Stamp fromSecNsec(std::uint32_t sec, std::uint32_t nsec) {
    return Stamp{static_cast<std::int64_t>(sec) * 1000000000LL + nsec};
  }

  double seconds() const { return static_cast<double>(ns) * 1e-9; }
  std::uint32_t rosSec() const { return static_cast<std::uint32_t>(ns / 1000000000LL); }
  std::uint32_t rosNsec() const { return static_cast<std::uint32_t>(ns % 1000000000LL); }

  friend constexpr bool operator==(Stamp a, Stamp b) { return a.ns == b.ns; }
  friend constexpr bool operator!=(Stamp a, Stamp b) { return a.ns != b.ns; }
  friend constexpr bool operator<(Stamp a, Stamp b) { return a.ns < b.ns; }
  friend constexpr bool operator<=(Stamp a, Stamp b) { return a.ns <= b.ns; }
  friend constexpr bool operator>(Stamp a, Stamp b) { return a.ns > b.ns; }
  friend constexpr bool operator>=(Stamp a, Stamp b) { return a.ns >= b.ns; }
};

/// Signed duration in nanoseconds.
struct Duration {
  std::int64_t ns = 0;
  static Duration fromSeconds(double s) { return Duration{static_cast<std::int64_t>(std::llround(s * 1e9))}; }
  double seconds() const { return static_cast<double>(ns) * 1e-9; }
};

constexpr Duration operator-(Stamp a, Stamp b) { return Duration{a.ns - b.ns}; }
constexpr Stamp operator+(Stamp a, Duration d) { return Stamp{a.ns + d.ns}; }
constexpr Stamp operator-(Stamp a, Duration d) { return Stamp{a.ns - d.ns}; }

/// "1700000000.123456789": exact decimal seconds, as TUM files and logs print them.
std::string formatSeconds(Stamp s, int decimals = 9);

}  // namespace adit::core
