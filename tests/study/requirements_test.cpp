// Stage 5 on synthetic grids with known answers (docs/method.md §6).
#include "seareq/study/requirements.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace seareq::study {
namespace {

const std::vector<double> kX{10, 20, 30, 40};  // e.g. ωn, higher is harder
const std::vector<double> kY{0.3, 0.6, 0.9};   // e.g. ξ, higher is harder

// rmse(i, j) on the 4 × 3 grid, x-major.
std::vector<double> grid(double (*f)(int, int)) {
  std::vector<double> g;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) g.push_back(f(i, j));
  return g;
}

TEST(Requirements, MonotoneGridChoosesTheLeastDemandingAdmissibleCorner) {
  // RMSE falls along both axes; x matters much more.
  const auto rmse = grid([](int i, int j) { return 10.0 / (1 + 3 * i) - 0.1 * j; });
  // Threshold 1.0: needs i ≥ 3 for j = 0 (10/10 = 1.0 ✓), i ≥ 3 for j=1,2 too; i = 2 gives 10/7 − 0.2 > 1.
  const RequirementResult r = find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 1.0);
  ASSERT_TRUE(r.chosen);
  EXPECT_EQ(r.chosen->x, 40);
  EXPECT_EQ(r.chosen->y, 0.3);
  ASSERT_EQ(r.pareto.size(), 1u);
  EXPECT_DOUBLE_EQ(r.chosen->worst_rmse_m, 1.0);
}

TEST(Requirements, ParetoSetHoldsTheTradeOff) {
  // Either a fast actuator or a well-damped one: (x ≥ 30, any y) or (x ≥ 20, y ≥ 0.9).
  const auto rmse = grid([](int i, int j) { return (i >= 2 || (i == 1 && j == 2)) ? 0.5 : 2.0; });
  const RequirementResult r = find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 1.0);
  ASSERT_EQ(r.pareto.size(), 2u);
  EXPECT_EQ(r.pareto[0].x, 20);
  EXPECT_EQ(r.pareto[0].y, 0.9);  // demand 1/3 + 1 = 4/3
  EXPECT_EQ(r.pareto[1].x, 30);
  EXPECT_EQ(r.pareto[1].y, 0.3);  // demand 2/3: chosen
  ASSERT_TRUE(r.chosen);
  EXPECT_EQ(r.chosen->x, 30);
  EXPECT_EQ(r.chosen->y, 0.3);
}

TEST(Requirements, NonMonotoneGridCountsTheWorstMoreDemandingPoint) {
  // A bad point deep in the demanding region (x = 40, y = 0.9) spoils every corner below it.
  const auto rmse = grid([](int i, int j) { return (i == 3 && j == 2) ? 5.0 : (i >= 1 ? 0.5 : 3.0); });
  const RequirementResult r = find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 1.0);
  EXPECT_FALSE(r.chosen);  // every corner's quadrant contains (40, 0.9)
  EXPECT_TRUE(r.pareto.empty());
  // A threshold above the outlier admits corners again.
  EXPECT_TRUE(find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 5.0).chosen);
}

TEST(Requirements, NoAdmissibleCornerIsReportedNotThrown) {
  const auto rmse = grid([](int, int) { return 2.0; });
  const RequirementResult r = find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 1.0);
  EXPECT_FALSE(r.chosen);
  EXPECT_DOUBLE_EQ(r.threshold_m, 1.0);
}

TEST(Requirements, TiesGoToTheSmallerDemandOnTheFirstAxis) {
  // Corners (20, 0.9) and (40, 0.3) ... use a 3 × 3 square so both have demand 1.
  const std::vector<double> x{1, 2, 3}, y{1, 2, 3};
  std::vector<double> rmse(9, 2.0);
  auto set = [&](int i, int j) { rmse[i * 3 + j] = 0.0; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i + j >= 2) set(i, j);
  const RequirementResult r = find_requirement(x, y, rmse, Demanding::higher, Demanding::higher, 1.0);
  ASSERT_EQ(r.pareto.size(), 3u);  // (1,3), (2,2), (3,1): all demand 1
  ASSERT_TRUE(r.chosen);
  EXPECT_EQ(r.chosen->x, 1);
  EXPECT_EQ(r.chosen->y, 3);
}

TEST(Requirements, LowerIsHarderFlipsTheCorner) {
  // Ks: lower is harder. RMSE grows with x; the admissible corner is an upper bound on x.
  const auto rmse = grid([](int i, int) { return 0.5 * i; });  // 0, 0.5, 1.0, 1.5
  const RequirementResult r = find_requirement(kX, kY, rmse, Demanding::lower, Demanding::higher, 1.0);
  ASSERT_TRUE(r.chosen);
  EXPECT_EQ(r.chosen->x, 30);  // Ks ≤ 30
  EXPECT_EQ(r.chosen->y, 0.3);
  EXPECT_DOUBLE_EQ(least_demanding_rmse(kX, kY, rmse, Demanding::lower, Demanding::higher), 1.5);
}

TEST(Requirements, UnknownPointsNeverVouchForACorner) {
  auto rmse = grid([](int, int) { return 0.1; });
  rmse[11] = NAN;  // (40, 0.9)
  EXPECT_FALSE(find_requirement(kX, kY, rmse, Demanding::higher, Demanding::higher, 1.0).chosen);
}

}  // namespace
}  // namespace seareq::study
