#pragma once
// What a sampled impedance controller reads (docs/check.md): joint encoders of finite resolution, Gaussian angle
// noise, and velocity from the measured angles by a backward difference through a first-order filter.
//
// The noise is counter-based (STYLE.md): each draw is a pure function of (seed, sample id, grid point, instant,
// channel), hashed with SplitMix64's finaliser, so a result never depends on which thread ran which trial, nor in
// which order. Header functions, no state, no allocation.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace seareq::actuator {

// SplitMix64's output function (Steele, Lea, Flood 2014): a bijective 64-bit mix.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Which trial a draw belongs to.
struct NoiseKey {
  std::uint64_t seed = 0;
  std::uint64_t sample_id = 0;
  std::uint64_t grid_point = 0;
};

// A standard normal draw for (key, instant, channel): two uniforms in (0, 1] from two hashes, Box–Muller.
inline double counter_gaussian(const NoiseKey& key, std::uint64_t instant, std::uint64_t channel) {
  std::uint64_t h = splitmix64(key.seed);
  h = splitmix64(h ^ key.sample_id);
  h = splitmix64(h ^ key.grid_point);
  h = splitmix64(h ^ instant);
  h = splitmix64(h ^ channel);
  const std::uint64_t g = splitmix64(h);
  constexpr double kUnit = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = static_cast<double>((h >> 11) + 1) * kUnit;  // (0, 1]: log is finite
  const double u2 = static_cast<double>(g >> 11) * kUnit;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// An encoder of `counts_per_rev` counts: the angle rounded to the nearest count; 0 = infinite resolution
// (the angle itself, bit for bit).
inline double quantize_angle(double angle_rad, double counts_per_rev) {
  if (!(counts_per_rev > 0.0)) return angle_rad;
  const double count_rad = 2.0 * std::numbers::pi / counts_per_rev;
  return std::round(angle_rad / count_rad) * count_rad;
}

// The sensors of one sampled controller, the same at every joint.
struct SensorSpec {
  double encoder_counts_per_rev = 0.0;  // 0 = infinite resolution
  double angle_noise_rad = 0.0;         // standard deviation of the Gaussian angle noise; 0 = none
  double velocity_filter_hz = 0.0;      // corner of the velocity estimate's first-order filter; 0 = unfiltered
};

// The filter's gain per sample for a corner f (Hz) at sample period dt (s): 1 − e^(−2π f dt), the exact
// discretisation of a first-order low-pass on a held input; 1 (no filtering) for f = 0.
inline double velocity_filter_gain(double filter_hz, double dt_s) {
  return filter_hz > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * filter_hz * dt_s) : 1.0;
}

}  // namespace seareq::actuator
