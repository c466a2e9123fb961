#pragma once
// The ideal actuator (docs/method.md §4, and the hip in stage 4): it delivers exactly the torque it is asked
// for, τ = τd, at every instant. It has no state and no parameters, so a leg with ideal actuators integrates
// only the joint coordinates; it is also the limit of the SEA of sea.hpp as ωn → ∞ with Ks → 0.

namespace seareq::actuator {

struct IdealActuator {
  static constexpr int kStateSize = 0;  // states per joint
};

// τ = τd (N·m).
constexpr double ideal_output_torque(const IdealActuator&, double tau_d_nm) { return tau_d_nm; }

}  // namespace seareq::actuator
