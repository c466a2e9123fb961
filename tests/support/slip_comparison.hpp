#pragma once
// The ideal leg against the SLIP stance it tracks (docs/method.md §4: with the impedance controller the hip
// follows the SLIP whatever the links), over gaits drawn from the paper's box: one loop for the three- and the
// two-segment legs' tests (tests/sim/leg_trial_test.cpp, two_segment_trial_test.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "seareq/core/units.hpp"
#include "seareq/sim/leg_trial.hpp"

namespace seareq::test {

struct SlipComparison {
  int compared = 0;  // gaits whose hip was compared with the SLIP stance
  int drawn = 0;     // gaits drawn
};

// Draws gaits uniformly from the paper's box (l0 0.35–0.40 m, u 1.5–3 m/s, v −1.75–0.5 m/s, θ0 35–45°) with a
// generator seeded by `seed` (printed on failure) until `wanted` are compared or 2000 drawn. A gait Shooting K
// solves runs the ideal leg; `skip(record, trial)` may pass it over (e.g. out of the leg's reach: the callback
// checks why). Every other must be ok, last the SLIP's stance time (1e-8 s), and keep its hip within 1e-8 m
// of the SLIP's CoM at every output instant; `each(trial)` then adds the caller's own checks.
inline SlipComparison compare_with_slip(
    const sim::LegSetup& setup, std::uint64_t seed, int wanted,
    const std::function<bool(const slip::SlipRecord&, const sim::IdealLegTrial&)>& skip,
    const std::function<void(const sim::IdealLegTrial&)>& each = {}) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> l0(0.35, 0.40), u(1.5, 3.0), v(-1.75, 0.5), theta(35.0, 45.0);
  SlipComparison out;
  while (out.compared < wanted && out.drawn < 2000) {
    ++out.drawn;
    const slip::SlipParams p{l0(rng), u(rng), v(rng), deg_to_rad(theta(rng))};
    const slip::SlipRecord record = slip::shoot_k(p);
    if (record.status != slip::SlipStatus::ok) continue;
    const sim::IdealLegTrial trial = sim::run_ideal_leg(setup, p, record);
    SCOPED_TRACE(testing::Message() << "sample " << out.drawn << ": l0=" << p.l0_m << " u=" << p.u_m_s
                                    << " v=" << p.v_m_s << " theta0=" << rad_to_deg(p.theta0_rad));
    if (skip(record, trial)) continue;
    EXPECT_EQ(trial.status, sim::LegStatus::ok);
    if (trial.status != sim::LegStatus::ok) continue;
    EXPECT_NEAR(trial.stance_time_s, record.stance_time_s, 1e-8);
    std::vector<double> times;
    for (const sim::LegSample& s : trial.trajectory) times.push_back(s.t_s);
    std::vector<slip::SlipState> slip_states;
    slip::simulate_stance(p, record.k_opt_n_per_m, {}, false, times, &slip_states);
    EXPECT_EQ(slip_states.size(), trial.trajectory.size());
    if (slip_states.size() != trial.trajectory.size()) continue;
    double worst = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      worst = std::max(worst, std::hypot(trial.trajectory[i].hip_x_m - slip_states[i][0],
                                         trial.trajectory[i].hip_y_m - slip_states[i][1]));
    }
    EXPECT_LT(worst, 1e-8);
    if (each) each(trial);
    ++out.compared;
  }
  return out;
}

}  // namespace seareq::test
