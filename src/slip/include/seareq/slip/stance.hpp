#pragma once
// Stage 2 of the pipeline (docs/method.md §3): the stance phase of the spring-loaded inverted pendulum (SLIP).
//
// A point mass m on a massless spring leg of stiffness k and rest length l0, foot pinned at the origin:
//     m r̈ = k (l0 − |r|) r/|r| − m g ŷ,   r = CoM − foot,  y up, running towards +x.
// Touchdown at t = 0: r(0) = (−l0 sin θ0, l0 cos θ0), ṙ(0) = (u, v). Lift-off is the first instant after
// t = 0 at which |r| = l0 with |r|' > 0. Events are located on the integrator's interpolant.

#include <array>
#include <span>
#include <vector>

#include "seareq/core/units.hpp"
#include "seareq/ode/dense.hpp"

namespace seareq::slip {

// Touchdown conditions of one gait sample and the body it carries. Angles in radians from the vertical,
// positive with the foot ahead of the CoM (the CoM behind the foot at touchdown).
struct SlipParams {
  double l0_m;
  double u_m_s;          // horizontal touchdown velocity (positive forward)
  double v_m_s;          // vertical touchdown velocity (positive up)
  double theta0_rad;     // leg angle from the vertical at touchdown
  double mass_kg = 3.0;  // the body mass (paper Table 2)
  double gravity_m_s2 = kStandardGravity;
};

struct StanceOptions {
  double t_max_s = 2.0;             // a stance that has not lifted off by then has failed
  double collapse_fraction = 0.05;  // a leg shorter than this fraction of l0 has collapsed
  // bench/README.md: k_opt changes by < 1e-8 relative against a 100× tighter tolerance.
  ode::Tolerances tolerances{.abs = 1e-9, .rel = 1e-9};
  bool operator==(const StanceOptions&) const = default;
};

// State (x, y, ẋ, ẏ) of the CoM relative to the foot.
using SlipState = std::array<double, 4>;

enum class StanceEnd {
  lifted_off,          // |r| returned to l0 while extending
  reached_vertical,    // only when asked to stop there (Shooting K's residual)
  no_compression,      // the leg extends from touchdown on: no stance at all
  collapsed,           // |r| < collapse_fraction · l0, or the CoM down at the foot's level (y ≤ 0)
  timed_out,           // t_max reached
  integration_failed,  // non-finite state or step-size underflow
  step_budget,         // StanceOptions::tolerances.max_steps steps without an ending event
};

struct StanceResult {
  StanceEnd end = StanceEnd::integration_failed;
  double t_end_s = 0.0;          // instant of the terminating event
  SlipState state_end{};         // state there
  bool passed_vertical = false;  // the leg passed x = 0 (leg vertical) during the run
  double t_vertical_s = 0.0;
  SlipState state_vertical{};    // CoM state when the leg was vertical: ẏ there is Shooting K's residual
  double r_min_m = 0.0;          // shortest leg length (apex of compression) ...
  double t_r_min_s = 0.0;        // ... and when
  int compressions = 0;          // local minima of |r|: 1 for the single-compression branch
  int steps = 0;                 // accepted integration steps
};

// The right-hand side of the stance ODE.
void stance_derivative(const SlipParams& params, double k_n_per_m, const SlipState& x, SlipState& dxdt);

// Total mechanical energy ½ m |ṙ|² + m g y + ½ k (l0 − |r|)²: conserved during stance.
double stance_energy(const SlipParams& params, double k_n_per_m, const SlipState& x);

SlipState touchdown_state(const SlipParams& params);

// Integrates one stance with stiffness k from touchdown to lift-off (or failure), or only to the instant
// the leg is vertical when stop_at_vertical is set. If output_times is not empty, output_states receives the
// state at each of those instants (ascending; filled up to the end of the last integration step, which
// covers t_end and a hair beyond, so a stance time computed by another run can be sampled too).
StanceResult simulate_stance(const SlipParams& params, double k_n_per_m, const StanceOptions& options,
                             bool stop_at_vertical = false, std::span<const double> output_times = {},
                             std::vector<SlipState>* output_states = nullptr);

// Shooting K's residual run (shooting_residual): simulate_stance(params, k, options, /*stop_at_vertical=*/true)
// stepped identically, with the same end, passed_vertical, t_vertical_s, state_vertical and steps bit for bit,
// but without locating what the residual does not read: r_min, t_r_min and compressions stay at their start
// values, and a lift-off (the leg back at l0 before it was vertical) ends the run with t_end and state_end unset.
// Most of the scan's stiff springs end so (the residual +∞), and locating their apex and lift-off cost about a
// tenth of Shooting K's time (bench/README.md).
StanceResult simulate_stance_to_vertical(const SlipParams& params, double k_n_per_m, const StanceOptions& options);

// std::hypot(x, y) < length, decided exactly as that expression decides it, mostly without calling hypot.
bool leg_shorter_than(double x, double y, double length);

}  // namespace seareq::slip
