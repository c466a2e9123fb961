// Cost of drawing the study's design: IHS of the SLIP box (4 dims, D = 5) for growing n (bench/README.md has the
// figures); plain LHS and scrambled Sobol' for scale. The spacing metrics are not part of a draw (the study never
// computes them), so they are not timed here. IHS's second argument is the thread count (0: oneTBB's default,
// all cores); its CPU column is every thread's, its real time the wall time.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cstddef>
#include <optional>

#include "seareq/sampling/draw.hpp"

namespace {

namespace sp = seareq::sampling;

void draw(benchmark::State& state, sp::SamplingMethod method) {
  const sp::SamplingSpec spec{method, static_cast<int>(state.range(0)), 17, 5, false};
  const sp::ParameterBox box = sp::slip_box();
  for (auto _ : state) benchmark::DoNotOptimize(sp::draw_samples(spec, box));
}

void BM_IhsSlipBox(benchmark::State& state) {
  std::optional<tbb::global_control> threads;
  if (state.range(1) > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(1)));
  draw(state, sp::SamplingMethod::ihs);
}
BENCHMARK(BM_IhsSlipBox)
    ->ArgsProduct({{300, 1000, 3000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_IhsSlipBox)
    ->ArgsProduct({{10000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

void BM_LhsSlipBox(benchmark::State& state) { draw(state, sp::SamplingMethod::lhs); }
BENCHMARK(BM_LhsSlipBox)->Arg(300)->Unit(benchmark::kMicrosecond);

void BM_SobolSlipBox(benchmark::State& state) { draw(state, sp::SamplingMethod::sobol); }
BENCHMARK(BM_SobolSlipBox)->Arg(300)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
