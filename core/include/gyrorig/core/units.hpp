#pragma once
// Angles are degrees in files and on screen, radians inside the physics: every conversion
// goes through these, so no file keeps its own pi. Plain C++17 (no <numbers>): sim/ and
// renders/ include it from Simbody code, which builds as C++17.

namespace gyrorig::core {

inline constexpr double kPi = 3.141592653589793238462643383279502884;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

}  // namespace gyrorig::core
