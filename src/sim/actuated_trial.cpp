#include "seareq/sim/actuated_trial.hpp"

#include <algorithm>
#include <cmath>

#include "actuated_loop.hpp"
#include "seareq/core/error.hpp"

namespace seareq::sim {

std::string_view to_string(ActuatorModel model) {
  switch (model) {
    case ActuatorModel::ideal: return "ideal";
    case ActuatorModel::parametric: return "parametric";
    case ActuatorModel::physical: return "physical";
  }
  return "?";
}

const actuator::ActuatorLimits& JointActuator::limits() const {
  static const actuator::ActuatorLimits kNone{};
  switch (model) {
    case ActuatorModel::parametric: return parametric.limits;
    case ActuatorModel::physical: return physical.limits;
    case ActuatorModel::ideal: break;
  }
  return kNone;
}

void JointActuator::validate(std::string_view context) const {
  if (model == ActuatorModel::parametric) parametric.validate(context);
  if (model == ActuatorModel::physical) physical.validate(context);
}

void ActuatorSet::validate() const {
  for (int j = 0; j < 3; ++j) joints[j].validate(kJointNames[j]);
}

ActuatorSet paper_actuators(const actuator::SeaParams& ankle, const actuator::SeaParams& knee,
                            actuator::SeaInitial initial) {
  ActuatorSet set;
  set.joints[0].model = set.joints[1].model = ActuatorModel::parametric;
  set.joints[0].parametric.sea = ankle;
  set.joints[1].parametric.sea = knee;
  set.initial = initial;
  return set;
}

namespace {

using detail::ActuatedSystem;
using detail::Evaluation;
using detail::JointCoefficients;
using State = std::array<double, detail::kActuatedStateSize>;

// What joint j's actuator does at state x (for the usage of detailed runs).
struct JointReading {
  double motor_torque_nm, motor_speed_rad_s, deflection_rad;
  actuator::LimitActive active;
};

template <class Rule>
JointReading read_joint(const ActuatedSystem<Rule>& system, const State& x, int j) {
  Evaluation e;
  system.evaluate(x, e);
  const JointCoefficients& c = system.joints[j];
  const double tau_d = e.control.joint_torque_nm[j], theta_l = detail::joint_angles(x)[j];
  const double rate_l = leg::relative_joint_rates<3>(detail::rates(x))[j];
  const double tau_s = e.delivered_nm[j];
  const std::size_t k = detail::slot(j);
  if (c.model == ActuatorModel::parametric) {
    const actuator::SeaState s{x[k], x[k + 1]};
    const actuator::LimitedTorque command = actuator::sea_limited_command(c.sea, c.limits, s, tau_d, theta_l);
    const double ks = c.sea.ks;
    const double speed = ks > 0.0 ? actuator::sea_derivative(c.sea, s, command.tau_nm, theta_l).x1 / ks : rate_l;
    return {tau_s, speed, ks > 0.0 ? tau_s / ks : 0.0, command.active};
  }
  if (c.model == ActuatorModel::physical) {
    const actuator::PhysicalState s{x[k], x[k + 1], x[k + 2]};
    const double speed = actuator::physical_motor_speed(c.physical, s, tau_d, theta_l);
    const double deflection = tau_s / c.physical.ks;
    if (c.physical.omega_f > 0.0) {
      const actuator::LimitedTorque tau_m = actuator::physical_motor_torque(c.physical, s, tau_d, theta_l);
      return {tau_m.tau_nm, speed, deflection, tau_m.active};
    }
    // Unfiltered: τm contains dτd/dt, a directional derivative of the controller along the flow (central
    // difference; h is small against the stance's time scales and large against rounding).
    State dxdt{};
    system(x, dxdt, 0.0);
    constexpr double h = 1e-7;
    State ahead = x, behind = x;
    for (int i = 0; i < 6; ++i) {
      ahead[i] += h * dxdt[i];
      behind[i] -= h * dxdt[i];
    }
    Evaluation ea, eb;
    system.evaluate(ahead, ea);
    system.evaluate(behind, eb);
    const double tau_d_rate = (ea.control.joint_torque_nm[j] - eb.control.joint_torque_nm[j]) / (2.0 * h);
    const double tau_m =
        actuator::physical_motor_torque_unfiltered(c.physical, s, tau_d, theta_l, tau_d_rate, rate_l);
    return {tau_m, speed, deflection, actuator::LimitActive::none};
  }
  return {tau_d, rate_l, 0.0, actuator::LimitActive::none};
}

// Detailed runs: each joint's usage over the covered span (peaks refined as JointEnvelope's, bound times counted
// at the output instants; a failed run's held instants count with the last covered one's reading).
template <class Rule>
void record_usage(const ActuatedSystem<Rule>& system, const ode::DenseHistory<detail::kActuatedStateSize>& history,
                  const std::vector<double>& instants, double stance_time_s, ActuatedLegTrial& out) {
  const double t_end = history.end_time();
  std::vector<double> t;
  for (double time : instants) {
    if (time > t_end) break;
    t.push_back(time);
  }
  const double share_s = stance_time_s / static_cast<double>(std::max<std::size_t>(instants.size() - 1, 1));
  std::vector<double> torque(t.size()), speed(t.size()), deflection(t.size());
  for (int j = 0; j < 3; ++j) {
    if (system.joints[j].model == ActuatorModel::ideal) continue;  // the study's envelope has those
    JointUsage& u = out.usage[j];
    for (std::size_t i = 0; i < t.size(); ++i) {
      const JointReading r = read_joint(system, history.state_at(t[i]), j);
      torque[i] = std::fabs(r.motor_torque_nm);
      speed[i] = std::fabs(r.motor_speed_rad_s);
      deflection[i] = std::fabs(r.deflection_rad);
      // Each instant stands for its share of [0, T]; held instants of a failed run count as the last one.
      const double weight = i + 1 == t.size() ? share_s * static_cast<double>(instants.size() - i) : share_s;
      if (r.active == actuator::LimitActive::peak_torque) u.peak_torque_s += weight;
      if (r.active == actuator::LimitActive::torque_speed) u.torque_speed_s += weight;
    }
    auto refined = [&](const std::vector<double>& sampled, auto quantity) {
      return ode::refined_maximum(t, sampled, [&](double time) {
        return std::fabs(quantity(read_joint(system, history.state_at(time), j)));
      });
    };
    u.peak_motor_torque_nm = refined(torque, [](const JointReading& r) { return r.motor_torque_nm; });
    u.peak_motor_speed_rad_s = refined(speed, [](const JointReading& r) { return r.motor_speed_rad_s; });
    u.peak_deflection_rad = refined(deflection, [](const JointReading& r) { return r.deflection_rad; });
  }
}

template <class Rule>
ActuatedLegTrial integrate_actuated(const LegSetup& setup, const Rule& rule, const ActuatorSet& actuators,
                                    const slip::SlipParams& p, const slip::SlipRecord& record,
                                    const IdealLegTrial& ideal, bool detailed) {
  ActuatedLegTrial out;
  const leg::Reach reach = rule.reach(setup.chain);
  bool singular = false;
  detail::LastHipPosition<detail::kActuatedStateSize> last_hip;
  std::array<JointCoefficients, 3> joints;
  for (int j = 0; j < 3; ++j) joints[j] = detail::joint_coefficients(actuators.joints[j]);
  const ActuatedSystem<Rule> system{setup.chain, rule,  {record.k_opt_n_per_m, p.l0_m, setup.chain.body_mass_kg,
                                    setup.chain.gravity_m_s2}, setup.gains, joints, &singular, &last_hip};

  // The same touchdown as the ideal run; each actuator starts from the torque the controller asks for there.
  const LegSample& first = ideal.trajectory.front();
  State x0{};
  for (int i = 0; i < 6; ++i) x0[i] = ideal.touchdown_state[i];
  const auto theta0 = detail::joint_angles(x0);
  for (int j = 0; j < 3; ++j) {
    const std::size_t k = detail::slot(j);
    if (joints[j].model == ActuatorModel::parametric) {
      const auto s = actuator::sea_initial_state(joints[j].sea, actuators.initial, first.torque_nm[j], theta0[j]);
      x0[k] = s.x1;
      x0[k + 1] = s.x2;
    } else if (joints[j].model == ActuatorModel::physical) {
      const auto s =
          actuator::physical_initial_state(joints[j].physical, actuators.initial, first.torque_nm[j], theta0[j]);
      x0[k] = s.theta_m;
      x0[k + 1] = s.v;
      x0[k + 2] = s.z;
    }
  }

  ode::DenseRun<detail::kActuatedStateSize> run(setup.sea_tolerances);
  run.start(x0, 0.0);
  ode::DenseHistory<detail::kActuatedStateSize> history;  // detailed runs only
  const std::size_t n = ideal.trajectory.size();
  if (detailed) {
    out.trajectory.reserve(n);
    history.reserve(256);
  }
  std::size_t next = 0;
  double sum_sq = 0.0;
  Evaluation e;
  // The RMSE always from the hip height alone, as the study's runs compute it, so detailed runs score the same.
  auto take = [&](double t, const State& x) {
    const double dy = leg::hip_height(setup.chain, detail::angles(x)) - ideal.trajectory[next].hip_y_m;
    sum_sq += dy * dy;
    if (detailed) {
      system.evaluate(x, e);
      out.trajectory.push_back({t, e.chain.hip_position[0], e.chain.hip_position[1], e.delivered_nm[0],
                                e.delivered_nm[1]});
    }
    ++next;
  };
  auto in_workspace = [&](const State& x) {
    const Eigen::Vector2d hip = system.hip_position_at(x);
    const double r = hip.norm();
    return hip[1] > 0.0 && r >= reach.r_min_m && r < reach.r_max_m;
  };

  out.status = SeaStatus::ok;
  ode::StepStatus status = ode::StepStatus::ok;
  while (next < n) {
    status = run.step(system);
    ++out.steps;
    if (singular) out.status = SeaStatus::singular;
    else if (status != ode::StepStatus::ok) out.status = SeaStatus::integration_failed;
    else if (!in_workspace(run.current_state())) out.status = SeaStatus::left_workspace;
    if (out.status != SeaStatus::ok) break;
    if (detailed) history.append(run);
    const double t1 = run.current_time();
    while (next < n && ideal.trajectory[next].t_s <= t1) take(ideal.trajectory[next].t_s, run.state_at(ideal.trajectory[next].t_s));
  }
  if (out.status != SeaStatus::ok) {
    // As run_sea_leg: a failed leg is scored holding its last good position.
    const bool step_ended = status != ode::StepStatus::step_size_underflow;
    out.t_failed_s = step_ended ? run.previous_time() : run.current_time();
    const State x = step_ended ? run.previous_state() : run.current_state();
    while (next < n) take(ideal.trajectory[next].t_s, x);
  }
  out.rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  if (detailed && history.size() > 0) {
    std::vector<double> instants(n);
    for (std::size_t i = 0; i < n; ++i) instants[i] = ideal.trajectory[i].t_s;
    record_usage(system, history, instants, ideal.stance_time_s, out);
  }
  return out;
}

}  // namespace

ActuatedLegTrial run_actuated_leg(const LegSetup& setup, const ActuatorSet& actuators, const slip::SlipParams& params,
                                  const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed) {
  if (ideal.status != LegStatus::ok || ideal.trajectory.empty()) return ActuatedLegTrial{};
  return std::visit(
      [&](const auto& rule) { return integrate_actuated(setup, rule, actuators, params, record, ideal, detailed); },
      setup.posture);
}

}  // namespace seareq::sim
