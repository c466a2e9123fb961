#pragma once
// The worked example of docs/method.md §4 (one gait, its Shooting K and ideal leg computed once) and the paper's
// Eq. 10 point, for the sim tests that compare actuated runs of that gait.

#include <algorithm>
#include <cmath>

#include "seareq/core/units.hpp"
#include "seareq/sim/actuated_trial.hpp"

namespace seareq::test {

inline const slip::SlipParams kWorked4{0.363, 1.95, 0.08, deg_to_rad(35.9)};
inline const actuator::SeaParams kPaperPoint{hz_to_rad_s(35.0), 0.65, 100.0, 5.0};

// An Eq. 10 SEA at ωn in Hz (the other parameters default to the paper's Ks and ρ).
inline actuator::SeaParams sea_at(double omega_n_hz, double xi, double ks = 100.0, double rho = 5.0) {
  return {hz_to_rad_s(omega_n_hz), xi, ks, rho};
}

struct WorkedGait {
  slip::SlipRecord record;
  sim::IdealLegTrial ideal;
};
inline const WorkedGait& worked_gait() {
  static const WorkedGait g = [] {
    WorkedGait out{slip::shoot_k(kWorked4), {}};
    out.ideal = sim::run_ideal_leg(sim::LegSetup{}, kWorked4, out.record);
    return out;
  }();
  return g;
}

// The largest |hip height difference| of two detailed runs of the same gait, over their output instants.
inline double max_height_difference(const sim::ActuatedLegTrial& a, const sim::ActuatedLegTrial& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.trajectory.size(), b.trajectory.size()); ++i)
    d = std::max(d, std::fabs(a.trajectory[i].hip_y_m - b.trajectory[i].hip_y_m));
  return d;
}

}  // namespace seareq::test
