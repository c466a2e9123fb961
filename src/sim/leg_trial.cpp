#include "seareq/sim/leg_trial.hpp"

#include <algorithm>
#include <cmath>

#include "closed_loop.hpp"

namespace seareq::sim {

std::string_view to_string(LegStatus status) {
  switch (status) {
    case LegStatus::ok: return "ok";
    case LegStatus::unreachable: return "unreachable";
    case LegStatus::singular: return "singular";
    case LegStatus::integration_failed: return "integration_failed";
    case LegStatus::step_budget: return "step_budget";
  }
  return "?";
}

std::string_view to_string(SeaStatus status) {
  switch (status) {
    case SeaStatus::ok: return "ok";
    case SeaStatus::left_workspace: return "left_workspace";
    case SeaStatus::singular: return "singular";
    case SeaStatus::integration_failed: return "integration_failed";
    case SeaStatus::step_budget: return "step_budget";
  }
  return "?";
}

std::vector<double> output_instants(double stance_time_s, int points) {
  std::vector<double> t(std::max(points, 2));
  const int last = static_cast<int>(t.size()) - 1;
  for (int i = 0; i <= last; ++i) t[i] = stance_time_s * i / last;
  t[last] = stance_time_s;
  return t;
}

namespace {

using detail::Evaluation;
using detail::LegSystem;

control::SpringTask spring_task(const LegSetup& setup, const slip::SlipRecord& record, const slip::SlipParams& p) {
  return {record.k_opt_n_per_m, p.l0_m, setup.chain.body_mass_kg, setup.chain.gravity_m_s2};
}

// Touchdown: IK of the SLIP touchdown position, joint rates from J⁻¹ (u, v[, 0]).
template <int N, class Rule>
std::optional<std::array<double, 2 * N>> touchdown(const leg::ChainModel<N>& model, const Rule& rule,
                                                   const slip::SlipParams& p) {
  const slip::SlipState x0 = slip::touchdown_state(p);
  const auto phi = rule.inverse_kinematics(model, Eigen::Vector2d(x0[0], x0[1]));
  if (!phi) return std::nullopt;
  leg::ChainTerms<N> chain;
  leg::compute_chain_terms(model, *phi, leg::Vec<N>::Zero(), chain);
  leg::TaskTerms<N> task;
  leg::compute_task_terms(rule, chain, *phi, leg::Vec<N>::Zero(), task);
  const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(task.jacobian);
  if (!lu.isInvertible()) return std::nullopt;
  leg::Vec<N> target = leg::Vec<N>::Zero();
  target[0] = x0[2];
  target[1] = x0[3];
  const leg::Vec<N> phidot = lu.solve(target);
  std::array<double, 2 * N> out;
  for (int i = 0; i < N; ++i) {
    out[i] = (*phi)[i];
    out[N + i] = phidot[i];
  }
  return out;
}

template <int N, std::size_t S>
LegSample make_sample(double t, const std::array<double, S>& x, const Evaluation<N>& e) {
  LegSample s{};
  s.t_s = t;
  s.hip_x_m = e.chain.hip_position[0];
  s.hip_y_m = e.chain.hip_position[1];
  for (int i = 0; i < N; ++i) s.phi_rad[joint_slot(N, i)] = x[i];
  const leg::Vec<N> omega = leg::relative_joint_rates<N>(detail::rates<N>(x));
  for (int j = 0; j < N; ++j) {
    const int k = joint_slot(N, j);
    s.joint_rate_rad_s[k] = omega[j];
    s.torque_nm[k] = e.delivered_nm[j];
    s.power_w[k] = e.delivered_nm[j] * omega[j];
  }
  return s;
}

// Integrates the ideal leg to lift-off (|p_hip| = l0 rising), keeping every accepted step in `history`.
template <int N, class Rule>
LegStatus integrate_to_liftoff(const LegSetup& setup, const LegSystem<N, Rule, false>& system, const bool& singular,
                               double l0, const std::array<double, 2 * N>& x0, ode::DenseHistory<2 * N>& history,
                               IdealLegTrial& out) {
  ode::DenseRun<2 * N> run(setup.tolerances);
  run.start(x0, 0.0);
  auto length_squared_minus_rest = [&](const std::array<double, 2 * N>& x) {
    return system.hip_position_at(x).squaredNorm() - l0 * l0;
  };
  double la = length_squared_minus_rest(x0);  // at the step's start: the last one's end
  out.steps = 0;
  while (true) {
    const ode::StepStatus status = run.step(system);
    ++out.steps;
    if (singular) return LegStatus::singular;
    if (status == ode::StepStatus::step_budget) return LegStatus::step_budget;
    if (status != ode::StepStatus::ok) return LegStatus::integration_failed;
    history.append(run);
    const double t0 = run.previous_time(), t1 = run.current_time();
    const double lb = length_squared_minus_rest(run.current_state());
    if (t0 > 0.0 && la < 0.0 && lb >= 0.0) {
      auto lift = [&](double t) { return length_squared_minus_rest(run.state_at(t)); };
      out.stance_time_s = ode::locate_crossing(lift, t0, t1, la, lb);
      return LegStatus::ok;
    }
    la = lb;
    if (t1 >= setup.t_max_s) return LegStatus::integration_failed;
  }
}

// One of the envelope's peak quantities of a sample: |τ|, |ω| or |τ ω| of joint slot j.
using PeakQuantity = double (*)(const LegSample&, int j);
double abs_torque(const LegSample& s, int j) { return std::fabs(s.torque_nm[j]); }
double abs_speed(const LegSample& s, int j) { return std::fabs(s.joint_rate_rad_s[j]); }
double abs_power(const LegSample& s, int j) { return std::fabs(s.power_w[j]); }

// The histories at the output instants of [0, T]; each peak of the envelope is refined on the interpolant
// around the sampled maxima (ode::refined_maximum), so it does not depend on the step sizes. Slots of joints
// the leg does not have stay 0.
template <int N, class Rule>
void record_histories(const LegSetup& setup, const LegSystem<N, Rule, false>& system,
                      const ode::DenseHistory<2 * N>& history, IdealLegTrial& out) {
  const std::vector<double> instants = output_instants(out.stance_time_s, setup.rmse_points);
  Evaluation<N> e;
  auto sample_at = [&](double t) {
    const auto x = history.state_at(t);
    system.evaluate(x, e);
    return make_sample<N>(t, x, e);
  };
  out.trajectory.reserve(instants.size());
  for (double t : instants) out.trajectory.push_back(sample_at(t));

  std::vector<double> sampled(instants.size());
  auto peak = [&](PeakQuantity q, int j) {
    for (std::size_t i = 0; i < instants.size(); ++i) sampled[i] = q(out.trajectory[i], j);
    return ode::refined_maximum(instants, sampled, [&](double t) { return q(sample_at(t), j); });
  };
  for (int j = joint_slot(N, 0); j < 3; ++j) {
    out.envelope.peak_torque_nm[j] = peak(abs_torque, j);
    out.envelope.peak_speed_rad_s[j] = peak(abs_speed, j);
    out.envelope.peak_power_w[j] = peak(abs_power, j);
  }
}

void finish_envelope(IdealLegTrial& trial) {
  for (int j = 0; j < 3; ++j) {
    double sum = 0.0;
    for (const LegSample& s : trial.trajectory) sum += s.torque_nm[j] * s.torque_nm[j];
    trial.envelope.rms_torque_nm[j] = std::sqrt(sum / static_cast<double>(trial.trajectory.size()));
  }
}

template <int N, class Rule>
IdealLegTrial run_ideal(const LegSetup& setup, const leg::ChainModel<N>& model, const Rule& rule,
                        const slip::SlipParams& p, const slip::SlipRecord& record) {
  IdealLegTrial trial;
  const leg::Reach reach = rule.reach(model);
  trial.r_reach_min_m = reach.r_min_m;
  trial.r_reach_max_m = reach.r_max_m;
  if (record.status != slip::SlipStatus::ok) return trial;
  if (record.r_min_m < reach.r_min_m || p.l0_m >= reach.r_max_m) {
    trial.status = LegStatus::unreachable;
    return trial;
  }
  const auto x0 = touchdown<N>(model, rule, p);
  if (!x0) {
    trial.status = LegStatus::unreachable;
    return trial;
  }
  for (int i = 0; i < 2 * N; ++i) trial.touchdown_state[i] = (*x0)[i];
  bool singular = false;
  detail::LastHipPosition<detail::kIdealStateSize<N>> last_hip;
  const LegSystem<N, Rule, false> system{
      model, rule, spring_task(setup, record, p), setup.gains, {}, &singular, false, &last_hip};
  ode::DenseHistory<2 * N> history;
  history.reserve(256);  // ~95 steps at the default tolerance; more grow the buffer
  trial.status = integrate_to_liftoff<N>(setup, system, singular, p.l0_m, *x0, history, trial);
  if (trial.status == LegStatus::ok) {
    record_histories<N>(setup, system, history, trial);
    finish_envelope(trial);
  }
  return trial;
}

}  // namespace

leg::Reach leg_reach(const LegSetup& setup) {
  return detail::visit_leg(setup, [](const auto& model, const auto& rule) { return rule.reach(model); });
}

IdealLegTrial run_ideal_leg(const LegSetup& setup, const slip::SlipParams& p, const slip::SlipRecord& record) {
  return detail::visit_leg(setup, [&](const auto& model, const auto& rule) {
    return run_ideal(setup, model, rule, p, record);
  });
}

}  // namespace seareq::sim
