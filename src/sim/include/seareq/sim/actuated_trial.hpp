#pragma once
// Stage 4 with the actuators a designer holds (docs/method.md §5): each joint of the leg (ankle, knee, hip) is
// ideal, a parametric SEA (Eq. 10) or a physical SEA (Eq. 4 realised with motor states), each with its limits
// (peak torque and torque–speed line, spring travel). It generalises run_sea_leg (leg_trial.hpp): with the
// paper's actuators (parametric SEA at ankle and knee, ideal hip, no limits) it gives the same RMSE bit for bit.
//
// State: φ (3), φ̇ (3), then 3 slots per joint (ankle, knee, hip): parametric (x1, x2, 0), physical (θm, q or
// θ̇m, z), ideal (0, 0, 0). Unused slots stay 0 and do not change the step-size control (the error norm is a
// maximum over the components). Each derivative evaluation switches on each joint's model: one predictable
// branch per joint, chosen so that any mix of models needs no instantiation of its own.

#include <array>
#include <string_view>
#include <vector>

#include "seareq/actuator/limits.hpp"
#include "seareq/actuator/physical_dynamics.hpp"
#include "seareq/actuator/sensors.hpp"
#include "seareq/sim/leg_trial.hpp"

namespace seareq::sim {

enum class ActuatorModel { ideal, parametric, physical };
std::string_view to_string(ActuatorModel model);

// One joint's actuator. Only the member that `model` names is used.
struct JointActuator {
  ActuatorModel model = ActuatorModel::ideal;
  actuator::ParametricActuator parametric{};
  actuator::PhysicalActuator physical{};

  const actuator::ActuatorLimits& limits() const;
  // Throws seareq::InputError naming "<context>.<key>" (the model's validate()).
  void validate(std::string_view context) const;
};

// The impedance controller sampled at rate_hz (0: continuous, reading the true state at every instant, today's
// behaviour). At each sample instant t_k = k/rate_hz it reads the joint angles through the sensors (encoder
// resolution, then Gaussian noise drawn by actuator::counter_gaussian for (key, k, joint)), estimates the joint
// rates by a backward difference of the measured angles through a first-order filter (the touchdown rates at
// k = 0, as if the sensors had run before), computes Eq. 3 at the measured state, and holds the command
// computed delay_samples samples earlier (the touchdown command before that) until t_{k+1} (zero-order hold).
// The integration restarts at every sample instant, so no step straddles the jump of the command.
struct ControllerSampling {
  double rate_hz = 0.0;
  int delay_samples = 0;  // ≥ 0, ≤ kMaxDelaySamples
  actuator::SensorSpec sensors{};
  static constexpr int kMaxDelaySamples = 64;
  bool sampled() const { return rate_hz > 0.0; }
  // Throws seareq::InputError naming "controller.<key>" for a value out of range.
  void validate() const;
};

struct ActuatorSet {
  std::array<JointActuator, 3> joints{};  // ankle, knee, hip (kJointNames)
  actuator::SeaInitial initial = actuator::SeaInitial::steady;
  ControllerSampling controller{};
  void validate() const;  // each joint, with its name as the context, and the controller
};

// The paper's actuators: the SEA of Eq. 10 with `sea` at ankle and knee, no limits, the hip ideal.
ActuatorSet paper_actuators(const actuator::SeaParams& ankle, const actuator::SeaParams& knee,
                            actuator::SeaInitial initial = actuator::SeaInitial::steady);

// What one joint's SEA did over the run (joint side of the gearbox). Detailed runs only; all 0 for an ideal joint
// (its torque and speed are the ideal leg's, in the study's joint envelopes).
struct JointUsage {
  // Peaks, refined around the sampled maxima at the output instants as JointEnvelope's (ode::refined_maximum).
  double peak_motor_torque_nm = 0.0;    // physical: |τm| (the torque loop's output, after the limits);
                                        // parametric: |τs| (it has no motor torque)
  double peak_motor_speed_rad_s = 0.0;  // |θ̇m| (parametric θ̇m = θ̇l + τ̇s/Ks; θ̇l when Ks = 0)
  double peak_deflection_rad = 0.0;     // |θm − θl| = |τs|/Ks; 0 for Ks = 0
  double peak_spring_torque_nm = 0.0;   // |τs|, what the joint receives
  double rms_spring_torque_nm = 0.0;    // over the output instants (a motor's continuous rating is chosen by it)
  // Both SEA models start with the motor at rest (sea.hpp's and physical_dynamics.hpp's initial states), so the
  // peak motor torque includes accelerating the rotor to the joint's touchdown speed.
  // Time a bound acted, counted at the output instants (N_pts) as the instant's share of [0, T].
  double peak_torque_s = 0.0;   // at the peak torque
  double torque_speed_s = 0.0;  // on the torque–speed line below the peak
};

struct ActuatedLegTrial {
  SeaStatus status = SeaStatus::integration_failed;
  double t_failed_s = 0.0;  // as SeaLegTrial
  double rmse_m = 0.0;      // as SeaLegTrial: hip height against the ideal run at its output instants
  std::array<JointUsage, 3> usage{};  // detailed runs only
  std::vector<SeaLegSample> trajectory;  // detailed runs only (tau_* are the delivered torques)
  int steps = 0;
};

// Runs the leg with `actuators` (validated) over the ideal trial's stance time T from the same touchdown.
// The RMSE alone allocates nothing; `detailed` adds the trajectory and the usage.
// `noise` keys the sensors' noise draws (the study seed, the sample's id, the grid point).
// A sampled run's usage is refined on the stored steps, whose last one in a sample period may reach past the
// period's end (the part past it is discarded for the motion and the RMSE, not for the usage's refinement).
ActuatedLegTrial run_actuated_leg(const LegSetup& setup, const ActuatorSet& actuators, const slip::SlipParams& params,
                                  const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed = false,
                                  const actuator::NoiseKey& noise = {});

}  // namespace seareq::sim
