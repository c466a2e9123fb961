#pragma once
// Stages 3 and 4 of the pipeline (docs/method.md §4–5): the leg performing one SLIP stance under the
// impedance controller, first with ideal actuators, then with the knee and ankle torques passing through the
// parametric SEA of Eq. 10 (the hip stays ideal). Failures are statuses, never exceptions or NaNs.
//
// The leg has three links (foot, shin, thigh; joints ankle, knee, hip) or two (shank, thigh; joints knee, hip;
// the knee the only SEA). Each entry point dispatches once on the chain's size and the posture rule and runs
// fixed-size code for that leg. Per-joint results keep the three-link slots (kJointNames: ankle, knee, hip):
// a two-link leg fills the knee and hip slots and leaves the ankle's at 0 (the writers leave a joint the leg
// does not have out, see has_joint), and its link angles fill phi_rad[1] (shank) and [2] (thigh).

#include <array>
#include <string_view>
#include <vector>

#include "seareq/actuator/sea.hpp"
#include "seareq/control/impedance.hpp"
#include "seareq/leg/chain.hpp"
#include "seareq/leg/leg_chain.hpp"
#include "seareq/leg/posture.hpp"
#include "seareq/ode/dense.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::sim {

// Everything about the robot and its controller a trial needs; immutable and shared by threads.
struct LegSetup {
  leg::LegChain chain{};                     // two or three links; the paper's leg by default
  leg::PostureRule posture = leg::Pantograph{};  // with two links only its knee branch and fold margin count
  control::ImpedanceGains gains{};
  // The ideal leg (stage 3) and the SEA leg (stage 4), chosen by the accuracy study of bench/README.md. The ideal
  // trajectory is every SEA run's reference, so it is integrated tightly; the SEA run's steps are set by the
  // SEA's own fast modes, which makes its trajectory accurate at a far looser tolerance.
  // max_steps: the step budget of one run (a few hundred steps suffice on the paper study; see ode::Tolerances).
  ode::Tolerances tolerances{.abs = 1e-10, .rel = 1e-10};
  ode::Tolerances sea_tolerances{.abs = 1e-6, .rel = 1e-6};
  double t_max_s = 2.0;  // an ideal stance that has not lifted off by then has failed
  int rmse_points = 200;  // N_pts of Eq. 11: instants uniformly spaced on [0, T], both ends included
};

enum class LegStatus {
  ok,
  unreachable,         // the SLIP stance needs a leg shorter than the posture rule's reach (or longer than the chain)
  singular,            // the task Jacobian became singular
  integration_failed,  // non-finite state, step-size underflow, or no lift-off by t_max
  step_budget,         // tolerances.max_steps steps without lift-off
};
std::string_view to_string(LegStatus status);

// Joint order everywhere: ankle, knee, hip.
inline constexpr std::array<std::string_view, 3> kJointNames{"ankle", "knee", "hip"};
using PerJoint = std::array<double, 3>;

// The slot of kJointNames (and of every per-joint array) that joint j (0 = the lowest) of a leg with `links`
// links fills: a two-link leg's knee and hip are slots 1 and 2. Link k fills phi_rad[joint_slot(links, k)].
constexpr int joint_slot(int links, int j) { return j + 3 - links; }
// Whether a leg with `links` links has the joint in slot `slot` (a two-link leg has no ankle).
constexpr bool has_joint(int links, int slot) { return slot >= 3 - links; }

// The state of the leg at one output instant.
struct LegSample {
  double t_s;
  double hip_x_m, hip_y_m;
  std::array<double, 3> phi_rad;   // absolute link angles (foot, shin, thigh) from +x; two links: (0, shank, thigh)
  PerJoint joint_rate_rad_s;       // relative joint rates: φ̇2−φ̇1, φ̇3−φ̇2, −φ̇3 (the body does not rotate)
  PerJoint torque_nm;              // the torque each joint delivers
  PerJoint power_w;                // torque × relative joint rate
};

struct JointEnvelope {
  // Peaks over the stance: every sampled maximum at the output instants within 1 % of the largest, refined by
  // Brent's method on the interpolant between its neighbouring instants (ode::refined_maximum); the largest.
  PerJoint peak_torque_nm{};  // max |τ|
  PerJoint rms_torque_nm{};   // over the uniformly spaced output instants
  PerJoint peak_speed_rad_s{};
  PerJoint peak_power_w{};    // max |τ ω|
};

// Stage 3's result for one sample. trajectory holds setup.rmse_points samples when status == ok.
struct IdealLegTrial {
  LegStatus status = LegStatus::integration_failed;
  double stance_time_s = 0.0;
  double r_reach_min_m = 0.0;  // the posture rule's shortest reachable leg
  double r_reach_max_m = 0.0;
  JointEnvelope envelope{};
  // (φ, φ̇) at t = 0: IK of the touchdown, rates from J⁻¹ (u, v, 0); a two-link leg's 4 values first, then 0, 0.
  std::array<double, 6> touchdown_state{};
  std::vector<LegSample> trajectory;
  int steps = 0;
};

// The paw→hip distances the leg reaches: its posture rule's (three links) or its knee's fold margin's (two).
leg::Reach leg_reach(const LegSetup& setup);

// Runs the ideal leg for the SLIP sample (stage 2's record must be ok) until lift-off (|p_hip| = l0 rising).
IdealLegTrial run_ideal_leg(const LegSetup& setup, const slip::SlipParams& params, const slip::SlipRecord& record);

enum class SeaStatus {
  ok,
  left_workspace,      // the hip left the posture rule's reach (or went below the paw)
  singular,
  integration_failed,  // non-finite state or step-size underflow
  step_budget,         // sea_tolerances.max_steps steps before the stance time (a stiff loop): bounds time and,
                       // in detailed runs, the memory of the step history
};
std::string_view to_string(SeaStatus status);

struct SeaConfig {
  actuator::SeaParams ankle;  // unused by a two-link leg
  actuator::SeaParams knee;
  actuator::SeaInitial initial = actuator::SeaInitial::steady;
  // Diagnostic: run the SEA machinery with ideal knee and ankle (delivered = commanded), integrated at the
  // ideal leg's tolerance (LegSetup::tolerances); RMSE must then be 0 to integration accuracy.
  bool ideal_actuators = false;
};

struct SeaLegSample {
  double t_s;
  double hip_x_m, hip_y_m;
  double tau_ankle_nm, tau_knee_nm;  // what the SEAs deliver (a two-link leg's ankle: 0)
};

// Stage 4's result for one sample at one SEA point.
struct SeaLegTrial {
  SeaStatus status = SeaStatus::integration_failed;
  double t_failed_s = 0.0;  // when a failed run stopped; later instants hold its last position
  double rmse_m = 0.0;      // RMSE of the hip's height against the ideal run over the ideal's output instants
  // Detailed runs only (else 0): the largest |τs|, refined around the sampled maxima at the output instants as
  // JointEnvelope's peaks, within the span the run covered (a failed run's held position counts as sampled).
  double peak_torque_ankle_nm = 0.0, peak_torque_knee_nm = 0.0;
  std::vector<SeaLegSample> trajectory;  // detailed runs only: at the ideal's output instants
  int steps = 0;
};

// Runs the SEA leg for the ideal trial's stance time T (whatever the SEA leg does), from the same touchdown.
// A study needs the RMSE alone, which allocates nothing; `detailed` adds the trajectory and the peak torques.
SeaLegTrial run_sea_leg(const LegSetup& setup, const SeaConfig& sea, const slip::SlipParams& params,
                        const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed = false);

// The N_pts instants of Eq. 11 on [0, T].
std::vector<double> output_instants(double stance_time_s, int points);

}  // namespace seareq::sim
