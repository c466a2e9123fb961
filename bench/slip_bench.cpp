// Stage 2: one Shooting K (scan and refinement) of docs/method.md §3's worked example. Issue 2 target: < 2 ms.
#include <benchmark/benchmark.h>

#include "seareq/slip/shooting.hpp"

namespace {

void BM_ShootingK_WorkedExample(benchmark::State& state) {
  const seareq::slip::SlipParams params{0.375, 2.25, -0.6, seareq::deg_to_rad(40.0)};
  for (auto _ : state) {
    auto record = seareq::slip::shoot_k(params);
    benchmark::DoNotOptimize(record);
  }
}
BENCHMARK(BM_ShootingK_WorkedExample)->Unit(benchmark::kMicrosecond);

void BM_SlipStance_WorkedExample(benchmark::State& state) {
  const seareq::slip::SlipParams params{0.375, 2.25, -0.6, seareq::deg_to_rad(40.0)};
  for (auto _ : state) {
    auto result = seareq::slip::simulate_stance(params, 473.45, {});
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_SlipStance_WorkedExample)->Unit(benchmark::kMicrosecond);

}  // namespace
