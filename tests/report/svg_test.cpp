// The report's SVG helpers: tick choice, scales, the colour map's ends, escaping and labels.
#include <gtest/gtest.h>

#include <cmath>

#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

TEST(NiceTicks, UnitIntervalInFifths) {
  const std::vector<double> t = nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], 0.2 * static_cast<double>(k), 1e-12);
}

TEST(NiceTicks, PaperOmegaRangeStepsByTen) {
  EXPECT_EQ(nice_ticks(10.0, 60.0, 5), (std::vector<double>{10, 20, 30, 40, 50, 60}));
}

TEST(NiceTicks, StaysInsideAndUsesNiceSteps) {
  for (auto [lo, hi] : {std::pair{-3.7, 12.2}, std::pair{0.013, 0.087}, std::pair{250.0, 251.0}, std::pair{-1e4, -3.0}}) {
    const std::vector<double> t = nice_ticks(lo, hi, 5);
    ASSERT_GE(t.size(), 2u) << lo << ' ' << hi;
    EXPECT_LE(t.size(), 12u);
    for (double v : t) {
      EXPECT_GE(v, lo - 1e-9 * (hi - lo));
      EXPECT_LE(v, hi + 1e-9 * (hi - lo));
    }
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << step;
  }
}

TEST(NiceTicks, DegenerateRangeIsOneTick) { EXPECT_EQ(nice_ticks(3.0, 3.0), std::vector<double>{3.0}); }

TEST(NiceRange, WidensOutwardToTicks) {
  const auto r = nice_range(0.13, 0.87, 5);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 1.0, 1e-12);
  const auto d = nice_range(2.0, 2.0);
  EXPECT_LT(d[0], 2.0);
  EXPECT_GT(d[1], 2.0);
}

TEST(Scale, MapsEndsAndInverts) {
  const Scale y{0.0, 10.0, 300.0, 100.0};  // data up = pixels down
  EXPECT_DOUBLE_EQ(y(0.0), 300.0);
  EXPECT_DOUBLE_EQ(y(10.0), 100.0);
  EXPECT_DOUBLE_EQ(y(5.0), 200.0);
  EXPECT_DOUBLE_EQ((Scale{1.0, 1.0, 0.0, 50.0})(1.0), 25.0);
}

TEST(Viridis, EndsAreMatplotlibsAndClamped) {
  EXPECT_EQ(viridis(0.0), "#440154");
  EXPECT_EQ(viridis(1.0), "#fde725");
  EXPECT_EQ(viridis(-3.0), "#440154");
  EXPECT_EQ(viridis(7.0), "#fde725");
  EXPECT_EQ(viridis(std::nan("")), "#440154");
  EXPECT_EQ(viridis(0.5), "#21908d");  // the middle stop
}

TEST(Text, EscapesMarkupAndUsesTrueMinus) {
  EXPECT_EQ(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
  EXPECT_EQ(label(-2.5), "−2.5");
  EXPECT_EQ(label(1e-15), "0");
  EXPECT_EQ(label(0.123456, 3), "0.123");
  EXPECT_EQ(attr(0.1), "0.1");
}

TEST(Axes, DrawsEveryTickLabelAndBothTitles) {
  const Frame f = make_frame(50, 10, 200, 100, {0.0, 1.0}, {0.0, 2.0});
  const std::string s = axes(f, {0.0, 0.5, 1.0}, {0.0, 1.0, 2.0}, "x [m]", "y [N]");
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("x-tick"), 3u);
  EXPECT_EQ(count("y-tick"), 3u);
  EXPECT_EQ(count(">x [m]<"), 1u);
  EXPECT_EQ(count(">y [N]<"), 1u);
}

}  // namespace
}  // namespace seareq::report
