#include "seareq/sim/actuated_trial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "actuated_loop.hpp"
#include "torque_loop.hpp"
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

void ControllerSampling::validate() const {
  auto check = [](bool ok, const char* key, double value, const char* allowed) {
    if (!ok) throw InputError(std::string("controller.") + key, format_number(value), allowed);
  };
  check(std::isfinite(rate_hz) && rate_hz >= 0.0, "rate_hz", rate_hz, "a rate >= 0 Hz (0: continuous)");
  check(delay_samples >= 0 && delay_samples <= kMaxDelaySamples, "delay_samples", delay_samples,
        "an integer in [0, 64]");
  check(std::isfinite(sensors.encoder_counts_per_rev) && sensors.encoder_counts_per_rev >= 0.0,
        "encoder_counts_per_rev", sensors.encoder_counts_per_rev, "a count >= 0 (0: infinite resolution)");
  check(std::isfinite(sensors.angle_noise_rad) && sensors.angle_noise_rad >= 0.0, "angle_noise_rad",
        sensors.angle_noise_rad, "a standard deviation >= 0 rad");
  check(std::isfinite(sensors.velocity_filter_hz) && sensors.velocity_filter_hz >= 0.0, "velocity_filter_hz",
        sensors.velocity_filter_hz, "a corner >= 0 Hz (0: unfiltered)");
  const bool sensing = sensors.encoder_counts_per_rev > 0.0 || sensors.angle_noise_rad > 0.0 ||
                       sensors.velocity_filter_hz > 0.0 || delay_samples > 0;
  check(sampled() || !sensing, "rate_hz", rate_hz, "a rate > 0 when sensors or a delay are given");
}

void ActuatorSet::validate() const {
  for (int j = 0; j < 3; ++j) joints[j].validate(kJointNames[j]);
  controller.validate();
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
template <int N>
using State = std::array<double, detail::kActuatedStateSize<N>>;

// What joint j's actuator does at state x (for the usage of detailed runs).
struct JointReading {
  double motor_torque_nm, motor_speed_rad_s, deflection_rad;
  actuator::LimitActive active;
  double spring_torque_nm;  // what the joint receives
};

// j is the leg's own joint (0 = the lowest).
template <int N, class Rule>
JointReading read_joint(const ActuatedSystem<N, Rule>& system, const State<N>& x, int j,
                        const detail::HeldCommands<N>* held_motor = nullptr, double t = 0.0) {
  Evaluation<N> e;
  system.evaluate(x, e);
  const JointCoefficients& c = system.joints[j];
  const double tau_d = e.control.joint_torque_nm[j], theta_l = detail::joint_angles<N>(x)[j];
  const double rate_l = leg::relative_joint_rates<N>(detail::rates<N>(x))[j];
  const double tau_s = e.delivered_nm[j];
  const std::size_t k = detail::slot<N>(j);
  if (c.model == ActuatorModel::parametric) {
    const actuator::SeaState s{x[k], x[k + 1]};
    const actuator::LimitedTorque command = actuator::sea_limited_command(c.sea, c.limits, s, tau_d, theta_l);
    const double ks = c.sea.ks;
    const double speed = ks > 0.0 ? actuator::sea_derivative(c.sea, s, command.tau_nm, theta_l).x1 / ks : rate_l;
    return {tau_s, speed, ks > 0.0 ? tau_s / ks : 0.0, command.active, tau_s};
  }
  if (c.model == ActuatorModel::physical) {
    const actuator::PhysicalState s{x[k], x[k + 1], x[k + 2]};
    const double speed = actuator::physical_motor_speed(c.physical, s, tau_d, theta_l);
    const double deflection = tau_s / c.physical.ks;
    if (c.physical.loop_rate_hz > 0.0 && held_motor != nullptr) {  // the held command, limited at the speed
      const actuator::LimitedTorque tau_m = actuator::limit_torque(c.limits, held_motor->at(t)[j], s.v);
      return {tau_m.tau_nm, speed, deflection, tau_m.active, tau_s};
    }
    if (c.physical.omega_f > 0.0) {
      const actuator::LimitedTorque tau_m = actuator::physical_motor_torque(c.physical, s, tau_d, theta_l);
      return {tau_m.tau_nm, speed, deflection, tau_m.active, tau_s};
    }
    // Unfiltered: τm contains dτd/dt, a directional derivative of the controller along the flow (central
    // difference; h is small against the stance's time scales and large against rounding).
    State<N> dxdt{};
    system(x, dxdt, 0.0);
    constexpr double h = 1e-7;
    State<N> ahead = x, behind = x;
    for (int i = 0; i < 2 * N; ++i) {
      ahead[i] += h * dxdt[i];
      behind[i] -= h * dxdt[i];
    }
    Evaluation<N> ea, eb;
    system.evaluate(ahead, ea);
    system.evaluate(behind, eb);
    const double tau_d_rate = (ea.control.joint_torque_nm[j] - eb.control.joint_torque_nm[j]) / (2.0 * h);
    const double tau_m =
        actuator::physical_motor_torque_unfiltered(c.physical, s, tau_d, theta_l, tau_d_rate, rate_l);
    return {tau_m, speed, deflection, actuator::LimitActive::none, tau_s};
  }
  return {tau_d, rate_l, 0.0, actuator::LimitActive::none, tau_d};
}

// Detailed runs: each joint's usage over the covered span (peaks refined as JointEnvelope's, bound times counted
// at the output instants; a failed run's held instants count with the last covered one's reading).
template <int N, class Rule>
void record_usage(const ActuatedSystem<N, Rule>& system,
                  const ode::DenseHistory<detail::kActuatedStateSize<N>>& history, const std::vector<double>& instants,
                  double stance_time_s, const detail::HeldCommands<N>* held_motor, ActuatedLegTrial& out) {
  const double t_end = history.end_time();
  std::vector<double> t;
  for (double time : instants) {
    if (time > t_end) break;
    t.push_back(time);
  }
  const double share_s = stance_time_s / static_cast<double>(std::max<std::size_t>(instants.size() - 1, 1));
  std::vector<double> torque(t.size()), speed(t.size()), deflection(t.size()), spring(t.size());
  for (int j = 0; j < N; ++j) {
    if (system.joints[j].model == ActuatorModel::ideal) continue;  // the study's envelope has those
    JointUsage& u = out.usage[joint_slot(N, j)];
    for (std::size_t i = 0; i < t.size(); ++i) {
      const JointReading r = read_joint<N>(system, history.state_at(t[i]), j, held_motor, t[i]);
      torque[i] = std::fabs(r.motor_torque_nm);
      speed[i] = std::fabs(r.motor_speed_rad_s);
      deflection[i] = std::fabs(r.deflection_rad);
      spring[i] = std::fabs(r.spring_torque_nm);
      // Each instant stands for its share of [0, T]; held instants of a failed run count as the last one.
      const double count = i + 1 == t.size() ? static_cast<double>(instants.size() - i) : 1.0;
      const double weight = share_s * count;
      u.rms_spring_torque_nm += count * spring[i] * spring[i];
      if (r.active == actuator::LimitActive::peak_torque) u.peak_torque_s += weight;
      if (r.active == actuator::LimitActive::torque_speed) u.torque_speed_s += weight;
    }
    auto refined = [&](const std::vector<double>& sampled, auto quantity) {
      return ode::refined_maximum(t, sampled, [&](double time) {
        return std::fabs(quantity(read_joint<N>(system, history.state_at(time), j, held_motor, time)));
      });
    };
    u.peak_motor_torque_nm = refined(torque, [](const JointReading& r) { return r.motor_torque_nm; });
    u.peak_motor_speed_rad_s = refined(speed, [](const JointReading& r) { return r.motor_speed_rad_s; });
    u.peak_deflection_rad = refined(deflection, [](const JointReading& r) { return r.deflection_rad; });
    u.peak_spring_torque_nm = refined(spring, [](const JointReading& r) { return r.spring_torque_nm; });
    u.rms_spring_torque_nm = std::sqrt(u.rms_spring_torque_nm / static_cast<double>(instants.size()));
  }
}

// The sampled impedance controller of ControllerSampling: sensors, velocity estimate, Eq. 3 at the measured
// state, the delay line. Inert (and never asked for a command) when the controller is continuous.
// The noise draw of joint j is keyed by its slot (kJointNames), so a two-link leg's knee draws the three-link
// leg's knee noise.
template <int N, class Rule>
class SampledController {
 public:
  using Torques = leg::Vec<N>;
  State<N> state;  // the leg's state at the current sample instant (where the next period's integration starts)

  SampledController(const leg::ChainModel<N>& model, const Rule& rule,
                    const ActuatedSystem<N, Rule>& system, const ControllerSampling& sampling,
                    const actuator::NoiseKey& key, const LegSample& first, const State<N>& x0)
      : state(x0), model_(model), rule_(rule), system_(system), sampling_(sampling), key_(key) {
    if (!sampling.sampled()) return;
    period_s_ = 1.0 / sampling.rate_hz;
    gain_ = actuator::velocity_filter_gain(sampling.sensors.velocity_filter_hz, period_s_);
    for (int j = 0; j < N; ++j) touchdown_[j] = first.torque_nm[joint_slot(N, j)];
    const leg::Vec<N> omega = leg::relative_joint_rates<N>(detail::rates<N>(x0));
    for (int j = 0; j < N; ++j) rate_estimate_[j] = omega[j];
  }

  // The command held over sample period k (from t_k = k/rate): measures at `state`, then reads the delay line.
  Torques command(long k, bool& singular) {
    const actuator::SensorSpec& sensors = sampling_.sensors;
    const auto theta = detail::joint_angles<N>(state);
    std::array<double, N> measured{};
    for (int j = 0; j < N; ++j) {
      measured[j] = actuator::quantize_angle(theta[j], sensors.encoder_counts_per_rev);
      if (sensors.angle_noise_rad > 0.0) {
        measured[j] += sensors.angle_noise_rad *
                       actuator::counter_gaussian(key_, static_cast<std::uint64_t>(k),
                                                  static_cast<std::uint64_t>(joint_slot(N, j)));
      }
      if (k > 0) {  // backward difference through the filter; at k = 0 the touchdown rates
        const double raw = (measured[j] - previous_[j]) / period_s_;
        rate_estimate_[j] = gain_ == 1.0 ? raw : rate_estimate_[j] + gain_ * (raw - rate_estimate_[j]);
      }
    }
    previous_ = measured;
    // Absolute link angles from the relative joint angles (θ = (φ2 − φ1, φ3 − φ2, −φ3)), from the hip down.
    leg::Vec<N> phi, phidot;
    phi[N - 1] = -measured[N - 1];
    phidot[N - 1] = -rate_estimate_[N - 1];
    for (int i = N - 2; i >= 0; --i) {
      phi[i] = phi[i + 1] - measured[i];
      phidot[i] = phidot[i + 1] - rate_estimate_[i];
    }
    leg::ChainTerms<N> chain;
    leg::compute_chain_terms(model_, phi, phidot, chain);
    control::ControlOutput<N> out;
    control::impedance_control(rule_, system_.task, system_.gains, chain, phi, phidot, out);
    if (out.singular) singular = true;
    const int line = sampling_.delay_samples + 1;
    ring_[static_cast<std::size_t>(k % line)] = out.joint_torque_nm;
    if (k < sampling_.delay_samples) return touchdown_;
    return ring_[static_cast<std::size_t>((k - sampling_.delay_samples) % line)];
  }

 private:
  const leg::ChainModel<N>& model_;
  const Rule& rule_;
  const ActuatedSystem<N, Rule>& system_;
  const ControllerSampling& sampling_;
  actuator::NoiseKey key_;
  double period_s_ = 0.0, gain_ = 1.0;
  Torques touchdown_ = Torques::Zero();
  std::array<double, N> previous_{}, rate_estimate_{};
  std::array<Torques, ControllerSampling::kMaxDelaySamples + 1> ring_{};
};

template <int N, class Rule>
ActuatedLegTrial integrate_actuated(const LegSetup& setup, const leg::ChainModel<N>& model, const Rule& rule,
                                    const ActuatorSet& actuators, const slip::SlipParams& p,
                                    const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed,
                                    const actuator::NoiseKey& noise) {
  constexpr std::size_t kSize = detail::kActuatedStateSize<N>;
  ActuatedLegTrial out;
  const leg::Reach reach = rule.reach(model);
  bool singular = false;
  detail::LastHipPosition<kSize> last_hip;
  std::array<JointCoefficients, N> joints;
  for (int j = 0; j < N; ++j) joints[j] = detail::joint_coefficients(actuators.joints[joint_slot(N, j)]);
  leg::Vec<N> held = leg::Vec<N>::Zero();        // a sampled controller's command
  detail::SampledTorqueLoops<N> loops(joints, noise);  // the physical SEAs' sampled torque loops
  const ActuatedSystem<N, Rule> system{model, rule,  {record.k_opt_n_per_m, p.l0_m, setup.chain.body_mass_kg,
                                       setup.chain.gravity_m_s2}, setup.gains, joints, &singular, &last_hip,
                                       actuators.controller.sampled() ? &held : nullptr,
                                       loops.any() ? &loops.held_nm : nullptr};

  // The same touchdown as the ideal run; each actuator starts from the torque the controller asks for there.
  const LegSample& first = ideal.trajectory.front();
  State<N> x0{};
  for (int i = 0; i < 2 * N; ++i) x0[i] = ideal.touchdown_state[i];
  const auto theta0 = detail::joint_angles<N>(x0);
  for (int j = 0; j < N; ++j) {
    const std::size_t k = detail::slot<N>(j);
    const double tau0 = first.torque_nm[joint_slot(N, j)];
    if (joints[j].model == ActuatorModel::parametric) {
      const auto s = actuator::sea_initial_state(joints[j].sea, actuators.initial, tau0, theta0[j]);
      x0[k] = s.x1;
      x0[k + 1] = s.x2;
    } else if (joints[j].model == ActuatorModel::physical) {
      const auto s = actuator::physical_initial_state(joints[j].physical, actuators.initial, tau0, theta0[j]);
      x0[k] = s.theta_m;
      x0[k + 1] = s.v;
      x0[k + 2] = s.z;
    }
  }

  // A sampled controller or torque loop restarts the integration at every sample instant (of either), each
  // period's steps at most one period long (so most periods take one step); a continuous one integrates in one
  // piece.
  const ControllerSampling& sampling = actuators.controller;
  ode::Tolerances tolerances = setup.sea_tolerances;
  const double period_s = sampling.sampled() ? 1.0 / sampling.rate_hz : 0.0;
  const double shortest_s = std::min(sampling.sampled() ? period_s : std::numeric_limits<double>::infinity(),
                                     loops.shortest_period_s());
  if (std::isfinite(shortest_s)) tolerances.initial_step_s = tolerances.max_step_s = std::min(tolerances.max_step_s, shortest_s);
  // Instants of two rates closer than this are one (k/r computed for two rates with a common multiple may differ
  // in the last bits).
  const double same_instant_s = 1e-9 * shortest_s;
  ode::DenseRun<kSize> run(tolerances);
  run.start(x0, 0.0);
  ode::DenseHistory<kSize> history;  // detailed runs only
  detail::HeldCommands<N> held_motor;  // detailed runs with a sampled torque loop only
  const std::size_t n = ideal.trajectory.size();
  if (detailed) {
    out.trajectory.reserve(n);
    history.reserve(256);
  }
  std::size_t next = 0;
  double sum_sq = 0.0;
  Evaluation<N> e;
  // The RMSE always from the hip height alone, as the study's runs compute it, so detailed runs score the same.
  auto take = [&](double t, const State<N>& x) {
    const double dy = leg::hip_height(model, detail::angles<N>(x)) - ideal.trajectory[next].hip_y_m;
    sum_sq += dy * dy;
    if (detailed) {
      system.evaluate(x, e);
      const double ankle = N == 3 ? e.delivered_nm[0] : 0.0;  // a two-link leg has no ankle
      out.trajectory.push_back({t, e.chain.hip_position[0], e.chain.hip_position[1], ankle,
                                e.delivered_nm[N - 2]});
    }
    ++next;
  };
  auto in_workspace = [&](const State<N>& x) {
    const Eigen::Vector2d hip = system.hip_position_at(x);
    const double r = hip.norm();
    return hip[1] > 0.0 && r >= reach.r_min_m && r < reach.r_max_m;
  };

  out.status = SeaStatus::ok;
  ode::StepStatus status = ode::StepStatus::ok;
  SampledController<N, Rule> controller(model, rule, system, sampling, noise, first, x0);
  State<N> at_instant = x0;  // the state at the current sample instant, where the next period's integration starts
  double t_instant = 0.0;
  for (long k = 0; next < n && out.status == SeaStatus::ok;) {
    // At a sample instant: the controller if it samples now, then the torque loops that do, reading its command.
    if (sampling.sampled() && static_cast<double>(k) * period_s <= t_instant + same_instant_s) {
      controller.state = at_instant;
      held = controller.command(k, singular);
      ++k;
    }
    if (loops.any()) {
      const leg::Vec<N>* tau_d = &held;
      if (!sampling.sampled()) {  // a continuous controller's command at this instant
        system.evaluate(at_instant, e);
        tau_d = &e.control.joint_torque_nm;
      }
      loops.sample(t_instant, same_instant_s, joints, at_instant, *tau_d, detailed ? &held_motor : nullptr);
    }
    const double period_end =
        std::min(sampling.sampled() ? static_cast<double>(k) * period_s : std::numeric_limits<double>::infinity(),
                 loops.next_instant_s());
    if (t_instant > 0.0) run.start(at_instant, t_instant);
    while (next < n) {
      status = run.step(system);
      ++out.steps;
      if (singular) out.status = SeaStatus::singular;
      else if (status != ode::StepStatus::ok) out.status = SeaStatus::integration_failed;
      else if (!in_workspace(run.current_state())) out.status = SeaStatus::left_workspace;
      if (out.status != SeaStatus::ok) break;
      if (detailed) history.append(run);
      const double t1 = std::min(run.current_time(), period_end);
      while (next < n && ideal.trajectory[next].t_s <= t1) take(ideal.trajectory[next].t_s, run.state_at(ideal.trajectory[next].t_s));
      if (run.current_time() >= period_end) {
        at_instant = run.state_at(period_end);
        t_instant = period_end;
        break;
      }
    }
  }
  if (out.status != SeaStatus::ok) {
    // As run_sea_leg: a failed leg is scored holding its last good position.
    const bool step_ended = status != ode::StepStatus::step_size_underflow;
    out.t_failed_s = step_ended ? run.previous_time() : run.current_time();
    const State<N> x = step_ended ? run.previous_state() : run.current_state();
    while (next < n) take(ideal.trajectory[next].t_s, x);
  }
  out.rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  if (detailed && history.size() > 0) {
    std::vector<double> instants(n);
    for (std::size_t i = 0; i < n; ++i) instants[i] = ideal.trajectory[i].t_s;
    record_usage<N>(system, history, instants, ideal.stance_time_s, loops.any() ? &held_motor : nullptr, out);
  }
  return out;
}

}  // namespace

ActuatedLegTrial run_actuated_leg(const LegSetup& setup, const ActuatorSet& actuators, const slip::SlipParams& params,
                                  const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed,
                                  const actuator::NoiseKey& noise) {
  if (ideal.status != LegStatus::ok || ideal.trajectory.empty()) return ActuatedLegTrial{};
  return detail::visit_leg(setup, [&](const auto& model, const auto& rule) {
    return integrate_actuated(setup, model, rule, actuators, params, record, ideal, detailed, noise);
  });
}

}  // namespace seareq::sim
