// The leg layer's inner-loop kernels (STYLE.md: a derivative evaluation of the 3-DOF leg, ~100 ns budget).
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "seareq/leg/chain.hpp"
#include "seareq/leg/posture.hpp"

namespace {

using seareq::leg::ChainTerms;
using seareq::leg::Vec;

void BM_LegChainTerms(benchmark::State& state) {
  const auto leg = seareq::leg::paper_leg();
  Vec<3> phi(2.1, 0.9, 2.1);
  const Vec<3> phidot(0.5, -1.5, 0.5);
  ChainTerms<3> terms;
  for (auto _ : state) {
    benchmark::DoNotOptimize(phi);
    seareq::leg::compute_chain_terms(leg, phi, phidot, terms);
    benchmark::DoNotOptimize(terms);
  }
}
BENCHMARK(BM_LegChainTerms);

void BM_LegPantographIk(benchmark::State& state) {
  const auto leg = seareq::leg::paper_leg();
  const seareq::leg::Pantograph rule;
  Eigen::Vector2d hip(0.1, 0.33);
  for (auto _ : state) {
    benchmark::DoNotOptimize(hip);
    auto phi = rule.inverse_kinematics(leg, hip);
    benchmark::DoNotOptimize(phi);
  }
}
BENCHMARK(BM_LegPantographIk);

}  // namespace
