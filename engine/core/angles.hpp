#pragma once
// Angle constants and degree/radian conversions: the one place pi and the degree factors live.
// kRadPerDeg and kDegPerRad are factors to multiply by; deg2rad and rad2deg convert [deg] <-> [rad].

namespace adit::core {

constexpr double kPi = 3.14159265358979323846;  ///< the same double as M_PI
constexpr double kRadPerDeg = kPi / 180;        ///< [rad/deg]
constexpr double kDegPerRad = 180 / kPi;        ///< [deg/rad]

/// [deg] -> [rad], as `deg * pi / 180` (the product first, so it can differ from deg * kRadPerDeg
/// in the last bit).
inline constexpr double deg2rad(double deg) { return deg * kPi / 180; }
/// [rad] -> [deg], as `rad * 180 / pi` (the product first, so it can differ from rad * kDegPerRad
/// in the last bit).
inline constexpr double rad2deg(double rad) { return rad * 180 / kPi; }

}  // namespace adit::core
