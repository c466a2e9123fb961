#pragma once
// Unit conversions. The code is SI throughout (rad, rad/s, N, N·m, m); only interfaces that take other units
// say so in their names (theta0_deg, omega_n_hz) and convert with these.

#include <numbers>

namespace seareq {

inline constexpr double kStandardGravity = 9.81;  // m/s², docs/method.md default

constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }
constexpr double hz_to_rad_s(double hz) { return 2.0 * std::numbers::pi * hz; }
constexpr double rad_s_to_hz(double rad_s) { return rad_s / (2.0 * std::numbers::pi); }

}  // namespace seareq
