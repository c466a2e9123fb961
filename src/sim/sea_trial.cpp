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
template <int N, class System>
void refine_peaks(const System& system, const ode::DenseHistory<detail::kSeaStateSize<N>>& history,
                  SeaLegTrial& out) {
  const double t_end = history.end_time();
  std::vector<double> t, sampled;
  for (const SeaLegSample& s : out.trajectory) {
    if (s.t_s > t_end) break;  // held samples of a failed run: covered by the run's last instant
    t.push_back(s.t_s);
  }
  auto abs_torque = [](const SeaLegSample& s, int j) { return std::fabs(j == 0 ? s.tau_ankle_nm : s.tau_knee_nm); };
  Evaluation<N> e;
  for (int j = 3 - N; j < 2; ++j) {  // the SEA joints' slots: ankle and knee, or the knee alone
    sampled.clear();
    for (std::size_t i = 0; i < t.size(); ++i) sampled.push_back(abs_torque(out.trajectory[i], j));
    double peak = ode::refined_maximum(t, sampled, [&](double time) {
      system.evaluate(history.state_at(time), e);
      return std::fabs(e.delivered_nm[j - (3 - N)]);
    });
    for (std::size_t i = t.size(); i < out.trajectory.size(); ++i)  // the held position's torque
      peak = std::max(peak, abs_torque(out.trajectory[i], j));
    (j == 0 ? out.peak_torque_ankle_nm : out.peak_torque_knee_nm) = peak;
  }
}

template <int N, class Rule>
SeaLegTrial integrate_sea(const LegSetup& setup, const leg::ChainModel<N>& model, const Rule& rule,
                          const SeaConfig& sea, const slip::SlipParams& p, const slip::SlipRecord& record,
                          const IdealLegTrial& ideal, bool detailed) {
  constexpr std::size_t kSize = detail::kSeaStateSize<N>;
  SeaLegTrial out;
  const leg::Reach reach = rule.reach(model);
  // The SEA joints from the ground up: ankle and knee, or the knee alone.
  std::array<actuator::SeaCoefficients, N - 1> coefficients;
  if constexpr (N == 3) coefficients = {actuator::sea_coefficients(sea.ankle), actuator::sea_coefficients(sea.knee)};
  else coefficients = {actuator::sea_coefficients(sea.knee)};
  bool singular = false;
  detail::LastHipPosition<kSize> last_hip;
  const LegSystem<N, Rule, true> system{model, rule,  {record.k_opt_n_per_m, p.l0_m, setup.chain.body_mass_kg,
                                        setup.chain.gravity_m_s2}, setup.gains, coefficients, &singular,
                                        sea.ideal_actuators, &last_hip};

  // The same touchdown as the ideal run; the SEAs start from the torque the controller asks for there.
  const LegSample& first = ideal.trajectory.front();
  std::array<double, kSize> x0{};
  for (int i = 0; i < 2 * N; ++i) x0[i] = ideal.touchdown_state[i];
  const auto theta0 = detail::load_angles<N>(x0);
  for (int j = 0; j + 1 < N; ++j) {
    const auto s0 = actuator::sea_initial_state(coefficients[j], sea.initial, first.torque_nm[joint_slot(N, j)],
                                                theta0[j]);
    x0[2 * N + 2 * j] = s0.x1;
    x0[2 * N + 2 * j + 1] = s0.x2;
  }

  // The ideal-actuator diagnostic compares like with like: it integrates at the ideal leg's tolerance.
  ode::DenseRun<kSize> run(sea.ideal_actuators ? setup.tolerances : setup.sea_tolerances);
  run.start(x0, 0.0);
  ode::DenseHistory<kSize> history;  // detailed runs only: for the peaks
  const std::size_t n = ideal.trajectory.size();
  if (detailed) {
    out.trajectory.reserve(n);
    history.reserve(256);
  }
  std::size_t next = 0;
  double sum_sq = 0.0;
  Evaluation<N> e;
  auto take = [&](double t, const std::array<double, kSize>& x, double hip_x, double hip_y) {
    const double dy = hip_y - ideal.trajectory[next].hip_y_m;
    sum_sq += dy * dy;
    if (detailed) {
      system.evaluate(x, e);
      if constexpr (N == 3) out.trajectory.push_back({t, hip_x, hip_y, e.delivered_nm[0], e.delivered_nm[1]});
      else out.trajectory.push_back({t, hip_x, hip_y, 0.0, e.delivered_nm[0]});
    }
    ++next;
  };
  auto in_workspace = [&](const std::array<double, kSize>& x) {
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
        const Eigen::Vector2d hip = leg::hip_position(model, detail::angles<N>(x));
        take(t, x, hip[0], hip[1]);
      } else {
        take(t, x, 0.0, leg::hip_height(model, detail::angles<N>(x)));  // RMSE needs the height alone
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
    const Eigen::Vector2d hip = leg::hip_position(model, detail::angles<N>(x));
    while (next < n) take(ideal.trajectory[next].t_s, x, hip[0], hip[1]);
  }
  out.rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  if (detailed && history.size() > 0) refine_peaks<N>(system, history, out);
  return out;
}

}  // namespace

SeaLegTrial run_sea_leg(const LegSetup& setup, const SeaConfig& sea, const slip::SlipParams& params,
                        const slip::SlipRecord& record, const IdealLegTrial& ideal, bool detailed) {
  if (ideal.status != LegStatus::ok || ideal.trajectory.empty()) return SeaLegTrial{};
  return detail::visit_leg(setup, [&](const auto& model, const auto& rule) {
    return integrate_sea(setup, model, rule, sea, params, record, ideal, detailed);
  });
}

}  // namespace seareq::sim
