#pragma once
// Error-controlled integration with dense output and event location, for every stage that integrates
// (SLIP stance, ideal leg, SEA leg). Wraps Boost.Odeint's Dormand–Prince 5(4) with its free interpolant and
// Boost.Math's TOMS 748 root finder, so that events are located on the interpolant to integration accuracy
// rather than at a step boundary.
//
// States are fixed-size std::array<double, N>: odeint's array algebra then allocates nothing per step.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace seareq::ode {

// Step-size control. The controller keeps the local error below abs + rel·|x| per component (odeint's norm).
// Each stage sets its own production values (slip::StanceOptions, sim::LegSetup), chosen by the accuracy
// study of bench/README.md; these defaults are the tight ones the tests compare against.
struct Tolerances {
  double abs = 1e-12;
  double rel = 1e-12;
  double initial_step_s = 1e-4;
  double max_step_s = 1e-2;
  // The step budget of one run: step() refuses to go past this many accepted steps (StepStatus::step_budget),
  // so that no parameters can make a run hang or, with a DenseHistory, grow without bound. The default is far
  // above what a stage of the paper study needs (hundreds of steps) and bounds a run at about a second of CPU
  // time and, for a 10-state SEA leg's history, about 40 MB.
  long max_steps = 20'000;
  bool operator==(const Tolerances&) const = default;  // every field (a run's inputs compared, study::run_study)
};

// step_budget: Tolerances::max_steps steps were taken without the caller's events ending the run.
enum class StepStatus { ok, non_finite, step_size_underflow, step_budget };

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
        initial_step_s_(tolerances.initial_step_s),
        max_steps_(tolerances.max_steps) {}

  void start(const State& x0, double t0) {
    stepper_.initialize(x0, t0, initial_step_s_);
    steps_ = 0;
  }

  // Advances one accepted step; once max_steps steps are taken, returns step_budget without stepping (the
  // current state is then the last good one). system(x, dxdt, t) must be callable repeatedly with no side
  // effects the caller relies on (rejected trial steps also call it).
  template <class System>
  StepStatus step(System& system) {
    if (steps_ >= max_steps_) return StepStatus::step_budget;
    ++steps_;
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
  long max_steps_;
  long steps_ = 0;
};

// The accepted steps of a finished run, kept so that the run can be interpolated anywhere afterwards (for
// output instants that depend on an event the run located at its end). One snapshot of the stepper per step.
template <std::size_t N>
class DenseHistory {
 public:
  using State = std::array<double, N>;

  void reserve(std::size_t steps) { steps_.reserve(steps); }
  void append(const DenseRun<N>& run) { steps_.push_back(run); }
  std::size_t size() const { return steps_.size(); }
  double start_time() const { return steps_.front().previous_time(); }
  double end_time() const { return steps_.back().current_time(); }

  // The interpolant of the step that covers t, t clamped to [start_time(), end_time()]. On a step boundary,
  // the step that ends there (as the live run interpolated it).
  State state_at(double t) const {
    t = std::clamp(t, start_time(), end_time());
    auto it = std::lower_bound(steps_.begin(), steps_.end(), t,
                               [](const DenseRun<N>& step, double time) { return step.current_time() < time; });
    if (it == steps_.end()) --it;
    return it->state_at(std::max(t, it->previous_time()));
  }

 private:
  std::vector<DenseRun<N>> steps_;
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

// The largest value of f on [a, b] (a local maximum inside, found by Brent's method to half the double
// precision in t, so to full precision in f; or an end value if larger). For one peak of a smooth history,
// with [a, b] bracketing a sampled maximum (see refined_maximum).
template <class F>
double locate_maximum(F&& f, double a, double b) {
  const double fa = f(a), fb = f(b);
  if (!(b > a)) return std::max(fa, fb);
  auto negated = [&f](double t) { return -f(t); };
  const int bits = std::numeric_limits<double>::digits / 2;
  const double neg_max = boost::math::tools::brent_find_minima(negated, a, b, bits).second;
  return std::max({-neg_max, fa, fb});
}

// The largest value of a smooth f over [t.front(), t.back()] from its samples f_at[i] = f(t[i]) (t ascending):
// every sampled local maximum within `margin` (relative) of the largest sample is refined by locate_maximum
// between its neighbouring instants, and the largest result is returned (never below the largest sample). A
// function with several nearly equal maxima (an underdamped response) is then not judged by the one the samples
// happened to favour.
template <class F>
double refined_maximum(const std::vector<double>& t, const std::vector<double>& f_at, F&& f, double margin = 0.01) {
  const std::size_t n = f_at.size();
  if (n == 0) return 0.0;
  const double largest = *std::max_element(f_at.begin(), f_at.end());
  double peak = largest;
  for (std::size_t i = 0; i < n; ++i) {
    // A plateau counts once, at its start (a flat history needs no refinement at every sample).
    const bool local_max = (i == 0 || f_at[i] > f_at[i - 1]) && (i + 1 == n || f_at[i] >= f_at[i + 1]);
    if (!local_max || f_at[i] < (1.0 - margin) * largest) continue;
    peak = std::max(peak, locate_maximum(f, t[i == 0 ? 0 : i - 1], t[std::min(i + 1, n - 1)]));
  }
  return peak;
}

}  // namespace seareq::ode
