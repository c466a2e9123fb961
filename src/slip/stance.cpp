#include "seareq/slip/stance.hpp"

#include <cmath>

namespace seareq::slip {

void stance_derivative(const SlipParams& p, double k, const SlipState& x, SlipState& dxdt) {
  const double r = std::hypot(x[0], x[1]);
  const double spring_over_mr = k * (p.l0_m - r) / (p.mass_kg * r);
  dxdt[0] = x[2];
  dxdt[1] = x[3];
  dxdt[2] = spring_over_mr * x[0];
  dxdt[3] = spring_over_mr * x[1] - p.gravity_m_s2;
}

double stance_energy(const SlipParams& p, double k, const SlipState& x) {
  const double r = std::hypot(x[0], x[1]);
  const double stretch = p.l0_m - r;
  return 0.5 * p.mass_kg * (x[2] * x[2] + x[3] * x[3]) + p.mass_kg * p.gravity_m_s2 * x[1] +
         0.5 * k * stretch * stretch;
}

SlipState touchdown_state(const SlipParams& p) {
  return {-p.l0_m * std::sin(p.theta0_rad), p.l0_m * std::cos(p.theta0_rad), p.u_m_s, p.v_m_s};
}

bool leg_shorter_than(double x, double y, double length) {
  // |r|² in double is within a few ulps of the true value and hypot within one ulp, so a 1e-12 relative margin
  // decides exactly as std::hypot(x, y) < length would; only inside it is hypot called.
  if (!(length > 0.0)) return std::hypot(x, y) < length;
  const double squared = x * x + y * y, limit = length * length;
  if (squared < limit * (1.0 - 1e-12)) return true;
  if (squared > limit * (1.0 + 1e-12)) return false;
  return std::hypot(x, y) < length;
}

namespace {

double leg_length_squared_minus_rest(const SlipState& x, double l0) { return x[0] * x[0] + x[1] * x[1] - l0 * l0; }
double leg_extension_rate(const SlipState& x) { return x[0] * x[2] + x[1] * x[3]; }  // ½ d|r|²/dt

// The stance of simulate_stance; kLocateAll false: simulate_stance_to_vertical's run, which steps identically but
// does not locate what Shooting K's residual does not read (the apex, a lift-off that ends the run alone).
template <bool kLocateAll>
StanceResult run_stance(const SlipParams& p, double k, const StanceOptions& options, bool stop_at_vertical,
                        std::span<const double> output_times, std::vector<SlipState>* output_states) {
  StanceResult result;
  const SlipState x0 = touchdown_state(p);
  std::size_t next_output = 0;
  auto emit_outputs_up_to = [&](double t_limit, auto&& state_at) {
    if (output_states == nullptr) return;
    while (next_output < output_times.size() && output_times[next_output] <= t_limit) {
      output_states->push_back(state_at(output_times[next_output]));
      ++next_output;
    }
  };
  if (output_states != nullptr) output_states->clear();

  result.r_min_m = p.l0_m;
  if (leg_extension_rate(x0) >= 0.0) {
    result.end = StanceEnd::no_compression;
    result.state_end = x0;
    emit_outputs_up_to(0.0, [&](double) { return x0; });
    return result;
  }

  auto system = [&p, k](const SlipState& x, SlipState& dxdt, double) { stance_derivative(p, k, x, dxdt); };
  ode::DenseRun<4> run(options.tolerances);
  run.start(x0, 0.0);
  const double collapse_length = options.collapse_fraction * p.l0_m;

  while (true) {
    const ode::StepStatus status = run.step(system);
    ++result.steps;
    if (status != ode::StepStatus::ok) {
      const bool budget = status == ode::StepStatus::step_budget;  // no step taken: the current state is good
      result.end = budget ? StanceEnd::step_budget : StanceEnd::integration_failed;
      result.t_end_s = budget ? run.current_time() : run.previous_time();
      result.state_end = budget ? run.current_state() : run.previous_state();
      return result;
    }
    const double t0 = run.previous_time(), t1 = run.current_time();
    const SlipState& xa = run.previous_state();
    const SlipState& xb = run.current_state();
    auto component_at = [&run](int i) { return [&run, i](double t) { return run.state_at(t)[i]; }; };

    // Apex of compression: ½ d|r|²/dt crosses from − to +.
    const double ga = leg_extension_rate(xa), gb = leg_extension_rate(xb);
    if (kLocateAll && ga < 0.0 && gb >= 0.0) {
      const double t = ode::locate_crossing(
          [&run](double s) { return leg_extension_rate(run.state_at(s)); }, t0, t1, ga, gb);
      const SlipState x = run.state_at(t);
      const double r = std::hypot(x[0], x[1]);
      ++result.compressions;
      if (r < result.r_min_m) {
        result.r_min_m = r;
        result.t_r_min_s = t;
      }
    }

    // Leg vertical: x crosses 0 moving forward.
    double t_event = t1;
    bool vertical_now = false;
    if (!result.passed_vertical && xa[0] < 0.0 && xb[0] >= 0.0) {
      const double t = ode::locate_crossing(component_at(0), t0, t1, xa[0], xb[0]);
      result.passed_vertical = true;
      result.t_vertical_s = t;
      result.state_vertical = run.state_at(t);
      result.state_vertical[0] = 0.0;  // exactly vertical by definition; the root finder leaves ~1e-17 m
      vertical_now = true;
    }

    // Lift-off: |r| = l0 reached while extending. The step starting at touchdown is skipped: |r| = l0 there.
    const double la = leg_length_squared_minus_rest(xa, p.l0_m);
    const double lb = leg_length_squared_minus_rest(xb, p.l0_m);
    bool lifted = false;
    if (t0 > 0.0 && la < 0.0 && lb >= 0.0) {
      lifted = true;
      // Without the vertical in this step the residual run needs no instant: the stance ends, +∞ either way.
      if (kLocateAll || vertical_now) {
        t_event = ode::locate_crossing(
            [&run, &p](double s) { return leg_length_squared_minus_rest(run.state_at(s), p.l0_m); }, t0, t1, la, lb);
      }
    }

    if (vertical_now && stop_at_vertical && (!lifted || result.t_vertical_s <= t_event)) {
      result.end = StanceEnd::reached_vertical;
      result.t_end_s = result.t_vertical_s;
      result.state_end = result.state_vertical;
      emit_outputs_up_to(result.t_end_s, [&run](double t) { return run.state_at(t); });
      return result;
    }
    if (lifted) {
      result.end = StanceEnd::lifted_off;
      if (!kLocateAll) return result;
      result.t_end_s = t_event;
      result.state_end = run.state_at(t_event);
      // Instants a hair past the event (a caller's own stance time) still lie in this step.
      emit_outputs_up_to(t1, [&run](double t) { return run.state_at(t); });
      return result;
    }
    emit_outputs_up_to(t1, [&run](double t) { return run.state_at(t); });
    // A CoM at or below the foot's level is a collapsed leg too (docs/method.md §3).
    if (leg_shorter_than(xb[0], xb[1], collapse_length) || xb[1] <= 0.0) {
      result.end = StanceEnd::collapsed;
      result.t_end_s = t1;
      result.state_end = xb;
      return result;
    }
    if (t1 >= options.t_max_s) {
      result.end = StanceEnd::timed_out;
      result.t_end_s = t1;
      result.state_end = xb;
      return result;
    }
  }
}

}  // namespace

StanceResult simulate_stance(const SlipParams& p, double k, const StanceOptions& options, bool stop_at_vertical,
                             std::span<const double> output_times, std::vector<SlipState>* output_states) {
  return run_stance<true>(p, k, options, stop_at_vertical, output_times, output_states);
}

StanceResult simulate_stance_to_vertical(const SlipParams& p, double k, const StanceOptions& options) {
  return run_stance<false>(p, k, options, /*stop_at_vertical=*/true, {}, nullptr);
}

}  // namespace seareq::slip
