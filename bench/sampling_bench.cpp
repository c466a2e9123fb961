// Cost of drawing the study's design: IHS of the SLIP box (4 dims, D = 5) for growing n; plain LHS for scale.
#include <benchmark/benchmark.h>

#include "seareq/sampling/draw.hpp"

namespace {

namespace sp = seareq::sampling;

void BM_IhsSlipBox(benchmark::State& state) {
  const sp::SamplingSpec spec{sp::SamplingMethod::ihs, static_cast<int>(state.range(0)), 17, 5, false};
  const sp::ParameterBox box = sp::slip_box();
  for (auto _ : state) benchmark::DoNotOptimize(sp::draw_samples(spec, box));
}
BENCHMARK(BM_IhsSlipBox)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_LhsSlipBox(benchmark::State& state) {
  const sp::SamplingSpec spec{sp::SamplingMethod::lhs, static_cast<int>(state.range(0)), 17, 5, false};
  const sp::ParameterBox box = sp::slip_box();
  for (auto _ : state) benchmark::DoNotOptimize(sp::draw_samples(spec, box));
}
BENCHMARK(BM_LhsSlipBox)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
