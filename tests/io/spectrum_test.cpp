// The torque spectrum of the report's frequency figure (io/spectrum.hpp) against closed forms: a sinusoid with a
// whole number of cycles reads its amplitude at its frequency, a constant reads nothing, and two tones are told
// apart.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "seareq/io/spectrum.hpp"

namespace seareq::io {
namespace {

std::vector<double> tone(double amplitude, double f_hz, double duration_s, int points, double offset = 0.0) {
  std::vector<double> v(static_cast<std::size_t>(points));
  for (int k = 0; k < points; ++k)
    v[static_cast<std::size_t>(k)] =
        offset + amplitude * std::sin(2.0 * std::numbers::pi * f_hz * duration_s * k / (points - 1) + 0.3);
  return v;
}

TEST(Spectrum, ASinusoidReadsItsAmplitudeAtItsFrequency) {
  // 10 cycles of 25 Hz over 0.4 s at 200 instants, on a 7 N·m offset (removed with the mean).
  const std::vector<double> a = amplitude_spectrum(tone(2.0, 25.0, 0.4, 200, 7.0), 0.4, {25.0, 5.0, 60.0});
  EXPECT_NEAR(a[0], 2.0, 0.02);
  // Far from the tone the Hann window's leakage is small.
  EXPECT_LT(a[1], 0.02);
  EXPECT_LT(a[2], 0.02);
}

TEST(Spectrum, AConstantHasNoContent) {
  const std::vector<double> a = amplitude_spectrum(std::vector<double>(100, 3.5), 0.3, {1.0, 10.0, 100.0});
  for (double v : a) EXPECT_LT(v, 1e-12);
}

TEST(Spectrum, TwoTonesAreToldApart) {
  std::vector<double> v = tone(1.0, 20.0, 0.5, 400);
  const std::vector<double> w = tone(0.25, 120.0, 0.5, 400);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] += w[k];
  const std::vector<double> a = amplitude_spectrum(v, 0.5, {20.0, 120.0});
  EXPECT_NEAR(a[0], 1.0, 0.01);
  EXPECT_NEAR(a[1], 0.25, 0.01);
}

}  // namespace
}  // namespace seareq::io
