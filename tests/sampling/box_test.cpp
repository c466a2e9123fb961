// The parameter box and the level → value mappings (cell centre, jitter, unit points).
#include "seareq/sampling/box.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "seareq/core/error.hpp"

namespace seareq::sampling {
namespace {

TEST(SlipBox, IsThePapersTableOneInDimensionOrder) {
  const ParameterBox box = slip_box();
  ASSERT_EQ(box.dims(), 4);
  const std::vector<std::string> names{"l0", "u", "v", "theta0_deg"};
  const std::vector<double> lo{0.35, 1.5, -1.75, 35.0}, hi{0.40, 3.0, 0.5, 45.0};
  for (int d = 0; d < 4; ++d) {
    EXPECT_EQ(box.ranges[d].name, names[d]);
    EXPECT_EQ(box.ranges[d].lo, lo[d]);
    EXPECT_EQ(box.ranges[d].hi, hi[d]);
    EXPECT_FALSE(box.ranges[d].unit.empty());
  }
  EXPECT_NO_THROW(validate_box(box));
}

TEST(UnitCube, HasNamedDimensionlessUnitRanges) {
  const ParameterBox box = unit_cube(3);
  ASSERT_EQ(box.dims(), 3);
  EXPECT_EQ(box.ranges[2].name, "x3");
  EXPECT_EQ(box.ranges[2].lo, 0.0);
  EXPECT_EQ(box.ranges[2].hi, 1.0);
  EXPECT_THROW(unit_cube(0), InputError);
}

TEST(ValidateBox, NamesTheOffendingRange) {
  const auto key_of = [](const ParameterBox& box) {
    try {
      validate_box(box);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of(ParameterBox{}), "dims");
  EXPECT_EQ(key_of({{{"a", 0, 1, ""}, {"b", 2, 2, ""}}}), "box.b");
  EXPECT_EQ(key_of({{{"a", 1, 0, ""}}}), "box.a");
  EXPECT_EQ(key_of({{{"a", 0, std::numeric_limits<double>::infinity(), ""}}}), "box.a");
  EXPECT_EQ(key_of({{{"", 0, 1, ""}}}), "box[0].name");
}

TEST(MapLevelsToCentres, UsesTheCellCentreFormula) {
  const ParameterBox box = slip_box();
  const int n = 10;
  const std::vector<int> levels{1, 10, 3, 7};
  const auto values = map_levels_to_centres(levels, n, box);
  ASSERT_EQ(values.size(), 4u);
  for (int d = 0; d < 4; ++d) {
    const auto& r = box.ranges[d];
    EXPECT_EQ(values[d], r.lo + (levels[d] - 0.5) * (r.hi - r.lo) / n) << r.name;
  }
  EXPECT_DOUBLE_EQ(values[0], 0.3525);  // l0, first cell of ten over [0.35, 0.40]
  EXPECT_DOUBLE_EQ(values[1], 2.925);   // u, last cell of ten over [1.5, 3.0]
}

TEST(MapLevelsJittered, StaysInItsCellAndContinuesTheGenerator) {
  const ParameterBox box = unit_cube(2);
  const int n = 5;
  const std::vector<int> levels{1, 5, 2, 4, 3, 3, 4, 2, 5, 1};
  MinimalStandardRng rng(17), replay(17);
  const auto values = map_levels_jittered(levels, n, box, rng);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    // Slot-major, dimension 1 first: the i-th draw belongs to the i-th value.
    EXPECT_DOUBLE_EQ(values[i], (levels[i] - 1 + replay.next_unit()) / n) << "value " << i;
    EXPECT_GT(values[i], (levels[i] - 1) / double(n));
    EXPECT_LT(values[i], levels[i] / double(n));
  }
  EXPECT_EQ(rng.seed(), replay.seed());
}

TEST(MapUnitPoints, ScalesEachDimension) {
  const ParameterBox box{{{"a", -1.0, 1.0, ""}, {"b", 10.0, 20.0, ""}}};
  EXPECT_EQ(map_unit_points(std::vector<double>{0.25, 0.5, 1.0, 0.0}, box),
            (std::vector<double>{-0.5, 15.0, 1.0, 10.0}));
}

}  // namespace
}  // namespace seareq::sampling
