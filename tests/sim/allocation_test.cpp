// The inner loop allocates nothing per step or per derivative evaluation (issue 7 item 2). Every heap
// allocation of this test executable goes through the replaced operator new below, which counts those made
// on the calling thread while a Counting guard is alive.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "seareq/core/units.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "support/worked_gait.hpp"

namespace {

thread_local bool counting = false;
thread_local long allocations = 0;

struct Counting {
  Counting() {
    allocations = 0;
    counting = true;
  }
  ~Counting() { counting = false; }
  long count() const { return allocations; }
};

}  // namespace

// Not inlined: GCC would otherwise see free() on a pointer from operator new at the call sites and warn
// (-Wmismatched-new-delete), although the replacement pair matches.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) { return operator new(size); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace seareq::sim {
namespace {

using test::kWorked4;  // docs/method.md §4 worked example
const actuator::SeaParams kSea{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};

LegSetup with_tolerances(double ideal, double sea) {
  LegSetup setup;
  setup.tolerances.abs = setup.tolerances.rel = ideal;
  setup.sea_tolerances.abs = setup.sea_tolerances.rel = sea;
  return setup;
}

TEST(Allocation, TheCounterSeesAnAllocation) {  // so that a zero below means something
  const Counting guard;
  auto* p = new std::vector<double>(10);
  delete p;
  EXPECT_EQ(guard.count(), 2);
}

TEST(Allocation, AnSeaTrialAllocatesNothingWhateverItsStepCount) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  for (double tolerance : {1e-6, 1e-9}) {
    SCOPED_TRACE("SEA tolerance " + std::to_string(tolerance));
    const LegSetup setup = with_tolerances(1e-11, tolerance);
    const IdealLegTrial ideal = run_ideal_leg(setup, kWorked4, record);
    ASSERT_EQ(ideal.status, LegStatus::ok);
    SeaLegTrial trial;
    long count = -1;
    {
      const Counting guard;
      trial = run_sea_leg(setup, {kSea, kSea}, kWorked4, record, ideal);
      count = guard.count();
    }
    ASSERT_EQ(trial.status, SeaStatus::ok);
    EXPECT_GT(trial.steps, 50);
    EXPECT_EQ(count, 0) << trial.steps << " steps";
  }
}

TEST(Allocation, TheIdealLegAllocatesTheSameWhateverItsStepCount) {
  const slip::SlipRecord record = slip::shoot_k(kWorked4);
  long counts[2] = {-1, -1};
  int steps[2] = {0, 0};
  const double tolerances[2] = {1e-9, 1e-12};
  for (int k = 0; k < 2; ++k) {
    const LegSetup setup = with_tolerances(tolerances[k], 1e-6);
    IdealLegTrial trial;
    {
      const Counting guard;
      trial = run_ideal_leg(setup, kWorked4, record);
      counts[k] = guard.count();
    }
    ASSERT_EQ(trial.status, LegStatus::ok);
    steps[k] = trial.steps;
  }
  EXPECT_GT(steps[1], 2 * steps[0]);  // the two runs differ in step count ...
  EXPECT_EQ(counts[0], counts[1]);    // ... not in allocations: the step history, the instants, the trajectory
  EXPECT_LE(counts[0], 4);
  // The step history is reserved for 256 steps (a longer run grows it, logarithmically in its steps).
  EXPECT_LT(steps[1], 256);
}

}  // namespace
}  // namespace seareq::sim
