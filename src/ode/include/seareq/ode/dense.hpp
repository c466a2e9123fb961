#pragma once
// Error-controlled integration with dense output and event location, for every stage that integrates
// (SLIP stance, ideal leg, SEA leg). Wraps Boost.Odeint's Dormand–Prince 5(4) with its free interpolant and
// Boost.Math's TOMS 748 root finder, so that events are located on the interpolant to integration accuracy
// rather than at a step boundary.
//
// States are fixed-size std::array<double, N>: odeint's array algebra then allocates nothing per step.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace seareq::ode {

// Step-size control. The controller keeps the local error below abs + rel·|x| per component (odeint's norm).
struct Tolerances {
  double abs = 1e-12;
  double rel = 1e-12;
  double initial_step_s = 1e-4;
  double max_step_s = 1e-2;
};

enum class StepStatus { ok, non_finite, step_size_underflow };

// One integration run: start(), then step() until the caller's events say stop; in between, state_at(t)
// interpolates anywhere in the last step [previous_time(), current_time()].
template <std::size_t N>
class DenseRun {
 public:
  using State = std::array<double, N>;

  explicit DenseRun(const Tolerances& tolerances)
      : stepper_(boost::numeric::odeint::make_dense_output(
            tolerances.abs, tolerances.rel, tolerances.max_step_s,
            boost::numeric::odeint::runge_kutta_dopri5<State>())),
        initial_step_s_(tolerances.initial_step_s) {}

  void start(const State& x0, double t0) { stepper_.initialize(x0, t0, initial_step_s_); }

  // Advances one accepted step. system(x, dxdt, t) must be callable repeatedly with no side effects the
  // caller relies on (rejected trial steps also call it).
  template <class System>
  StepStatus step(System& system) {
    try {
      stepper_.do_step(std::ref(system));
    } catch (const boost::numeric::odeint::step_adjustment_error&) {
      return StepStatus::step_size_underflow;
    }
    for (double v : stepper_.current_state()) {
      if (!std::isfinite(v)) return StepStatus::non_finite;
    }
    return StepStatus::ok;
  }

  double previous_time() const { return stepper_.previous_time(); }
  double current_time() const { return stepper_.current_time(); }
  const State& current_state() const { return stepper_.current_state(); }
  const State& previous_state() const { return stepper_.previous_state(); }

  // Dense output: the 4th-order free interpolant of the last step, t in [previous_time(), current_time()].
  State state_at(double t) const {
    State x;
    stepper_.calc_state(t, x);
    return x;
  }

 private:
  using Stepper = decltype(boost::numeric::odeint::make_dense_output(
      1.0, 1.0, 1.0, boost::numeric::odeint::runge_kutta_dopri5<std::array<double, N>>()));
  Stepper stepper_;
  double initial_step_s_;
};

// Locates the crossing of g through zero in [a, b] given g(a) and g(b) of opposite signs (or one of them 0),
// with TOMS 748 until the bracket is narrower than time_tol; returns the bracket's midpoint.
template <class G>
double locate_crossing(G&& g, double a, double b, double ga, double gb, double time_tol = 1e-14) {
  if (ga == 0.0) return a;
  if (gb == 0.0) return b;
  std::uintmax_t max_iter = 200;
  auto close_enough = [time_tol](double lo, double hi) { return std::fabs(hi - lo) <= time_tol; };
  auto [lo, hi] = boost::math::tools::toms748_solve(g, a, b, ga, gb, close_enough, max_iter);
  return 0.5 * (lo + hi);
}

}  // namespace seareq::ode
