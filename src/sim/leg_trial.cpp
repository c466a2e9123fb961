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
  }
  return "?";
}

std::string_view to_string(SeaStatus status) {
  switch (status) {
    case SeaStatus::ok: return "ok";
    case SeaStatus::left_workspace: return "left_workspace";
    case SeaStatus::singular: return "singular";
    case SeaStatus::integration_failed: return "integration_failed";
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

// Touchdown: IK of the SLIP touchdown position, joint rates from J⁻¹ (u, v, 0).
template <class Rule>
std::optional<std::array<double, 6>> touchdown(const LegSetup& setup, const Rule& rule, const slip::SlipParams& p) {
  const slip::SlipState x0 = slip::touchdown_state(p);
  const auto phi = rule.inverse_kinematics(setup.chain, Eigen::Vector2d(x0[0], x0[1]));
  if (!phi) return std::nullopt;
  leg::ChainTerms<3> chain;
  leg::compute_chain_terms(setup.chain, *phi, leg::Vec<3>::Zero(), chain);
  leg::TaskTerms task;
  leg::compute_task_terms(rule, chain, *phi, leg::Vec<3>::Zero(), task);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(task.jacobian);
  if (!lu.isInvertible()) return std::nullopt;
  const leg::Vec<3> phidot = lu.solve(Eigen::Vector3d(x0[2], x0[3], 0.0));
  return std::array<double, 6>{(*phi)[0], (*phi)[1], (*phi)[2], phidot[0], phidot[1], phidot[2]};
}

template <std::size_t S>
double leg_length_squared_minus_rest(const leg::ChainModel<3>& chain, const std::array<double, S>& x, double l0) {
  return leg::hip_position(chain, detail::angles(x)).squaredNorm() - l0 * l0;
}

template <std::size_t S>
LegSample make_sample(double t, const std::array<double, S>& x, const Evaluation& e) {
  LegSample s{};
  s.t_s = t;
  s.hip_x_m = e.chain.hip_position[0];
  s.hip_y_m = e.chain.hip_position[1];
  for (int i = 0; i < 3; ++i) s.phi_rad[i] = x[i];
  const leg::Vec<3> omega = leg::relative_joint_rates<3>(detail::rates(x));
  for (int j = 0; j < 3; ++j) {
    s.joint_rate_rad_s[j] = omega[j];
    s.torque_nm[j] = e.delivered_nm[j];
    s.power_w[j] = e.delivered_nm[j] * omega[j];
  }
  return s;
}

void update_peaks(JointEnvelope& env, const LegSample& s) {
  for (int j = 0; j < 3; ++j) {
    env.peak_torque_nm[j] = std::max(env.peak_torque_nm[j], std::fabs(s.torque_nm[j]));
    env.peak_speed_rad_s[j] = std::max(env.peak_speed_rad_s[j], std::fabs(s.joint_rate_rad_s[j]));
    env.peak_power_w[j] = std::max(env.peak_power_w[j], std::fabs(s.power_w[j]));
  }
}

// One pass of the ideal leg to lift-off. With `instants`, records the samples there and the envelope.
template <class Rule>
LegStatus integrate_ideal(const LegSetup& setup, const Rule& rule, const slip::SlipParams& p,
                          const slip::SlipRecord& record, const std::array<double, 6>& x0,
                          const std::vector<double>* instants, IdealLegTrial& out) {
  bool singular = false;
  const LegSystem<Rule, false> system{setup.chain, rule, spring_task(setup, record, p), setup.gains, {}, {}, &singular};
  ode::DenseRun<6> run(setup.tolerances);
  run.start(x0, 0.0);
  std::size_t next = 0;
  Evaluation e;
  auto record_up_to = [&](double t_limit) {
    if (instants == nullptr) return;
    while (next < instants->size() && (*instants)[next] <= t_limit) {
      const auto x = run.state_at((*instants)[next]);
      system.evaluate(x, e);
      out.trajectory.push_back(make_sample((*instants)[next], x, e));
      update_peaks(out.envelope, out.trajectory.back());
      ++next;
    }
  };
  if (instants != nullptr) {
    system.evaluate(x0, e);
    update_peaks(out.envelope, make_sample(0.0, x0, e));
  }
  auto lift = [&](double t) { return leg_length_squared_minus_rest(setup.chain, run.state_at(t), p.l0_m); };
  out.steps = 0;
  while (true) {
    const ode::StepStatus status = run.step(system);
    ++out.steps;
    if (singular) return LegStatus::singular;
    if (status != ode::StepStatus::ok) return LegStatus::integration_failed;
    const double t0 = run.previous_time(), t1 = run.current_time();
    const double la = leg_length_squared_minus_rest(setup.chain, run.previous_state(), p.l0_m);
    const double lb = leg_length_squared_minus_rest(setup.chain, run.current_state(), p.l0_m);
    if (instants != nullptr) {
      system.evaluate(run.current_state(), e);
      if (!e.control.singular) update_peaks(out.envelope, make_sample(t1, run.current_state(), e));
    }
    if (t0 > 0.0 && la < 0.0 && lb >= 0.0) {
      const double t_lift = ode::locate_crossing(lift, t0, t1, la, lb);
      if (instants == nullptr) out.stance_time_s = t_lift;
      record_up_to(t1);  // the last instant is T itself, found by the first pass; it lies in this step
      return LegStatus::ok;
    }
    record_up_to(t1);
    if (t1 >= setup.t_max_s) return LegStatus::integration_failed;
  }
}

void finish_envelope(IdealLegTrial& trial) {
  for (int j = 0; j < 3; ++j) {
    double sum = 0.0;
    for (const LegSample& s : trial.trajectory) sum += s.torque_nm[j] * s.torque_nm[j];
    trial.envelope.rms_torque_nm[j] = std::sqrt(sum / static_cast<double>(trial.trajectory.size()));
  }
}

}  // namespace

IdealLegTrial run_ideal_leg(const LegSetup& setup, const slip::SlipParams& p, const slip::SlipRecord& record) {
  return std::visit(
      [&](const auto& rule) {
        IdealLegTrial trial;
        const leg::Reach reach = rule.reach(setup.chain);
        trial.r_reach_min_m = reach.r_min_m;
        trial.r_reach_max_m = reach.r_max_m;
        if (record.status != slip::SlipStatus::ok) return trial;
        if (record.r_min_m < reach.r_min_m || p.l0_m >= reach.r_max_m) {
          trial.status = LegStatus::unreachable;
          return trial;
        }
        const auto x0 = touchdown(setup, rule, p);
        if (!x0) {
          trial.status = LegStatus::unreachable;
          return trial;
        }
        trial.touchdown_state = *x0;
        // Pass 1 finds the stance time T; pass 2 records the histories on the N_pts instants of [0, T].
        trial.status = integrate_ideal(setup, rule, p, record, *x0, nullptr, trial);
        if (trial.status != LegStatus::ok) return trial;
        const std::vector<double> instants = output_instants(trial.stance_time_s, setup.rmse_points);
        trial.trajectory.reserve(instants.size());
        trial.status = integrate_ideal(setup, rule, p, record, *x0, &instants, trial);
        if (trial.status == LegStatus::ok && trial.trajectory.size() != instants.size())
          trial.status = LegStatus::integration_failed;
        if (trial.status == LegStatus::ok) finish_envelope(trial);
        return trial;
      },
      setup.posture);
}

}  // namespace seareq::sim
