#include <algorithm>
#include <cmath>

#include "closed_loop.hpp"
#include "seareq/sim/leg_trial.hpp"

namespace seareq::sim {
namespace {

using detail::Evaluation;
using detail::LegSystem;

// Detailed runs only: each SEA joint's peak |τs|, refined on the interpolant around the sampled maxima at the
// output instants (ode::refined_maximum, as the ideal leg's envelope), within the span the run covered.
template <class System>
void refine_peaks(const System& system, const ode::DenseHistory<detail::kSeaStateSize>& history, SeaLegTrial& out) {
  const double t_end = history.end_time();
  std::vector<double> t, sampled;
  for (const SeaLegSample& s : out.trajectory) {
    if (s.t_s > t_end) break;  // held samples of a failed run: covered by the run's last instant
    t.push_back(s.t_s);
  }
  auto abs_torque = [](const SeaLegSample& s, int j) { return std::fabs(j == 0 ? s.tau_ankle_nm : s.tau_knee_nm); };
  Evaluation e;
  for (int j = 0; j < 2; ++j) {
    sampled.clear();
    for (std::size_t i = 0; i < t.size(); ++i) sampled.push_back(abs_torque(out.trajectory[i], j));
    double peak = ode::refined_maximum(t, sampled, [&](double time) {
      system.evaluate(history.state_at(time), e);
      return std::fabs(e.delivered_nm[j]);
    });
    for (std::size_t i = t.size(); i < out.trajectory.size(); ++i)  // the held position's torque
      peak = std::max(peak, abs_torque(out.trajectory[i], j));
    (j == 0 ? out.peak_torque_ankle_nm : out.peak_torque_knee_nm) = peak;
  }
}

template <class Rule>
SeaLegTrial integrate_sea(const LegSetup& setup, const Rule& rule, const SeaConfig& sea, const slip::SlipParams& p,
                          const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed) {
  SeaLegTrial out;
  const leg::Reach reach = rule.reach(setup.chain);
  const auto ankle = actuator::sea_coefficients(sea.ankle);
  const auto knee = actuator::sea_coefficients(sea.knee);
  bool singular = false;
  detail::LastHipPosition<detail::kSeaStateSize> last_hip;
  const LegSystem<Rule, true> system{setup.chain, rule,  {record.k_opt_n_per_m, p.l0_m, setup.chain.body_mass_kg,
                                     setup.chain.gravity_m_s2}, setup.gains, ankle, knee, &singular,
                                     sea.ideal_actuators, &last_hip};

  // The same touchdown as the ideal run; the SEAs start from the torque the controller asks for there.
  const LegSample& first = ideal.trajectory.front();
  std::array<double, detail::kSeaStateSize> x0{};
  for (int i = 0; i < 6; ++i) x0[i] = ideal.touchdown_state[i];
  const auto theta0 = detail::load_angles(x0);
  const auto sa = actuator::sea_initial_state(ankle, sea.initial, first.torque_nm[0], theta0[0]);
  const auto sk = actuator::sea_initial_state(knee, sea.initial, first.torque_nm[1], theta0[1]);
  x0[6] = sa.x1;
  x0[7] = sa.x2;
  x0[8] = sk.x1;
  x0[9] = sk.x2;

  // The ideal-actuator diagnostic compares like with like: it integrates at the ideal leg's tolerance.
  ode::DenseRun<detail::kSeaStateSize> run(sea.ideal_actuators ? setup.tolerances : setup.sea_tolerances);
  run.start(x0, 0.0);
  ode::DenseHistory<detail::kSeaStateSize> history;  // detailed runs only: for the peaks
  const std::size_t n = ideal.trajectory.size();
  if (detailed) {
    out.trajectory.reserve(n);
    history.reserve(256);
  }
  std::size_t next = 0;
  double sum_sq = 0.0;
  Evaluation e;
  auto take = [&](double t, const std::array<double, detail::kSeaStateSize>& x, double hip_x, double hip_y) {
    const double dy = hip_y - ideal.trajectory[next].hip_y_m;
    sum_sq += dy * dy;
    if (detailed) {
      system.evaluate(x, e);
      out.trajectory.push_back({t, hip_x, hip_y, e.delivered_nm[0], e.delivered_nm[1]});
    }
    ++next;
  };
  auto in_workspace = [&](const std::array<double, detail::kSeaStateSize>& x) {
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
    else if (status == ode::StepStatus::step_budget) out.status = SeaStatus::step_budget;
    else if (status != ode::StepStatus::ok) out.status = SeaStatus::integration_failed;
    else if (!in_workspace(run.current_state())) out.status = SeaStatus::left_workspace;
    if (out.status != SeaStatus::ok) break;
    if (detailed) history.append(run);
    const double t1 = run.current_time();
    // The last instant is the ideal stance time T itself: the loop runs until a step covers it.
    while (next < n && ideal.trajectory[next].t_s <= t1) {
      const double t = ideal.trajectory[next].t_s;
      const auto x = run.state_at(t);
      if (detailed) {
        const Eigen::Vector2d hip = leg::hip_position(setup.chain, detail::angles(x));
        take(t, x, hip[0], hip[1]);
      } else {
        take(t, x, 0.0, leg::hip_height(setup.chain, detail::angles(x)));  // RMSE needs the height alone
      }
    }
  }
  if (out.status != SeaStatus::ok) {
    // A failed leg is scored as if it had stopped where it last was: hold the last good position. A step that
    // ended (non-finite, outside the workspace, singular) leaves the good state as the previous one; a step
    // size underflow never ends its step, and odeint's previous-state buffer then holds a rejected attempt; a
    // spent step budget takes no step at all.
    const bool step_ended = status != ode::StepStatus::step_size_underflow && status != ode::StepStatus::step_budget;
    out.t_failed_s = step_ended ? run.previous_time() : run.current_time();
    const auto x = step_ended ? run.previous_state() : run.current_state();
    const Eigen::Vector2d hip = leg::hip_position(setup.chain, detail::angles(x));
    while (next < n) take(ideal.trajectory[next].t_s, x, hip[0], hip[1]);
  }
  out.rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  if (detailed && history.size() > 0) refine_peaks(system, history, out);
  return out;
}

}  // namespace

SeaLegTrial run_sea_leg(const LegSetup& setup, const SeaConfig& sea, const slip::SlipParams& params,
                        const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed) {
  if (ideal.status != LegStatus::ok || ideal.trajectory.empty()) return SeaLegTrial{};
  return std::visit(
      [&](const auto& rule) { return integrate_sea(setup, rule, sea, params, record, ideal, detailed); },
      setup.posture);
}

}  // namespace seareq::sim
