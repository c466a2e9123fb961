#include "seareq/sampling/sobol.hpp"

#include <array>
#include <cstdint>
#include <string>

#include <boost/random/sobol.hpp>

#include "validate.hpp"

namespace seareq::sampling {

namespace {

std::uint32_t random_word(MinimalStandardRng& rng) {
  const auto high = static_cast<std::uint32_t>(rng.next_int(0, 65535));
  const auto low = static_cast<std::uint32_t>(rng.next_int(0, 65535));
  return (high << 16) | low;
}

// One dimension's scramble: columns[b] is the image of digit bit b (bit 31 = the most significant digit).
struct DigitScramble {
  std::array<std::uint32_t, 32> columns{};
  std::uint32_t shift = 0;

  std::uint32_t apply(std::uint32_t x) const {
    std::uint32_t y = shift;
    for (int b = 0; b < 32; ++b) {
      if ((x >> b) & 1u) y ^= columns[static_cast<std::size_t>(b)];
    }
    return y;
  }
};

DigitScramble draw_scramble(MinimalStandardRng& rng) {
  DigitScramble s;
  for (int b = 31; b >= 0; --b) {
    // Unit diagonal, random entries only towards less significant digits (lower triangular in digit order).
    const std::uint32_t below = b == 0 ? 0u : (std::uint32_t{1} << b) - 1u;
    s.columns[static_cast<std::size_t>(b)] = (std::uint32_t{1} << b) | (random_word(rng) & below);
  }
  s.shift = random_word(rng);
  return s;
}

}  // namespace

std::vector<double> sobol_unit_points(int dims, int n, MinimalStandardRng& rng) {
  detail::require_at_least_one("dims", dims);
  detail::require_at_least_one("n", n);
  if (dims > kSobolMaxDims) {
    throw InputError("dims", std::to_string(dims), "an integer in [1, " + std::to_string(kSobolMaxDims) +
                                                       "] for Sobol' points (the direction numbers' table)");
  }
  std::vector<DigitScramble> scrambles;
  scrambles.reserve(static_cast<std::size_t>(dims));
  for (int d = 0; d < dims; ++d) scrambles.push_back(draw_scramble(rng));

  constexpr double kScale = 1.0 / 4294967296.0;  // 2⁻³²
  std::vector<double> x(static_cast<std::size_t>(n) * dims);
  boost::random::sobol_engine<std::uint32_t, 32> engine(static_cast<std::size_t>(dims));
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dims; ++d) {
      const std::uint32_t digits = i == 0 ? 0u : engine();  // point 0 is the origin; Boost starts at point 1
      const std::uint32_t y = scrambles[static_cast<std::size_t>(d)].apply(digits);
      x[static_cast<std::size_t>(i) * dims + d] = (static_cast<double>(y) + 0.5) * kScale;
    }
  }
  return x;
}

}  // namespace seareq::sampling
