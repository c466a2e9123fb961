// Cost of drawing the study's design: IHS of the SLIP box (4 dims, D = 5) for growing n (bench/README.md has the
// figures); plain LHS and scrambled Sobol' for scale. The spacing metrics are not part of a draw (the study never
// computes them), so they are not timed here.
#include <benchmark/benchmark.h>

#include "seareq/sampling/draw.hpp"

namespace {

namespace sp = seareq::sampling;

void draw(benchmark::State& state, sp::SamplingMethod method) {
  const sp::SamplingSpec spec{method, static_cast<int>(state.range(0)), 17, 5, false};
  const sp::ParameterBox box = sp::slip_box();
  for (auto _ : state) benchmark::DoNotOptimize(sp::draw_samples(spec, box));
}

void BM_IhsSlipBox(benchmark::State& state) { draw(state, sp::SamplingMethod::ihs); }
BENCHMARK(BM_IhsSlipBox)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_LhsSlipBox(benchmark::State& state) { draw(state, sp::SamplingMethod::lhs); }
BENCHMARK(BM_LhsSlipBox)->Arg(300)->Unit(benchmark::kMicrosecond);

void BM_SobolSlipBox(benchmark::State& state) { draw(state, sp::SamplingMethod::sobol); }
BENCHMARK(BM_SobolSlipBox)->Arg(300)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
