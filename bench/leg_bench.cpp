// The leg layer's inner-loop kernels (STYLE.md: a derivative evaluation of the 3-DOF leg, ~100 ns budget).
#include <benchmark/benchmark.h>

#include <cmath>

#include <Eigen/Core>

#include "seareq/control/impedance.hpp"
#include "seareq/core/units.hpp"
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

// What one derivative evaluation of the ideal closed loop costs: chain terms, then the impedance controller
// (task Jacobian, its inverse, M φ̈_des + h + G), at the touchdown of docs/method.md §4's worked example.
void BM_LegChainTermsAndImpedanceControl(benchmark::State& state) {
  const auto leg = seareq::leg::paper_leg();
  const seareq::leg::Pantograph rule;
  const double l0 = 0.363, theta0 = seareq::deg_to_rad(35.9);
  const auto touchdown = rule.inverse_kinematics(leg, Eigen::Vector2d(-l0 * std::sin(theta0), l0 * std::cos(theta0)));
  if (!touchdown) {
    state.SkipWithError("the worked example's touchdown is not reachable");
    return;
  }
  Vec<3> phi = *touchdown;
  const Vec<3> phidot(-4.5, 0.0, -4.5);
  const seareq::control::SpringTask task{544.72, l0, leg.body_mass_kg, leg.gravity_m_s2};
  const seareq::control::ImpedanceGains gains;
  ChainTerms<3> terms;
  seareq::control::ControlOutput out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(phi);
    seareq::leg::compute_chain_terms(leg, phi, phidot, terms);
    seareq::control::impedance_control(rule, task, gains, terms, phi, phidot, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_LegChainTermsAndImpedanceControl);

}  // namespace
