// The leg with per-joint actuators (actuated_trial.hpp): the paper's actuators reproduce run_sea_leg bit for
// bit, limits far above the peaks change nothing, a physical SEA approaches the parametric one under the
// approximations of Eqs. 6–9, and limits that bind are seen in the usage.
#include "seareq/sim/actuated_trial.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seareq/core/units.hpp"
#include "support/worked_gait.hpp"

namespace seareq::sim {
namespace {

using test::kWorked4;  // docs/method.md §4 worked example

using test::sea_at;

struct Gait {
  slip::SlipParams params;
  slip::SlipRecord record;
  IdealLegTrial ideal;
};
Gait gait(const slip::SlipParams& p, const LegSetup& setup = {}) {
  Gait g{p, slip::shoot_k(p), {}};
  g.ideal = run_ideal_leg(setup, p, g.record);
  EXPECT_EQ(g.ideal.status, LegStatus::ok);
  return g;
}

ActuatedLegTrial actuated(const Gait& g, const ActuatorSet& set, bool detailed = false, const LegSetup& setup = {}) {
  set.validate();
  return run_actuated_leg(setup, set, g.params, g.record, g.ideal, detailed);
}

TEST(ActuatedLeg, PaperActuatorsReproduceTheSeaLegBitForBit) {
  const slip::SlipParams samples[] = {kWorked4, {0.39, 2.8, 0.3, deg_to_rad(37.0)}, {0.37, 2.0, -0.1, deg_to_rad(36.0)}};
  for (const slip::SlipParams& p : samples) {
    const Gait g = gait(p);
    for (const auto& sea : {sea_at(35.0, 0.65), sea_at(10.0, 0.3), sea_at(60.0, 1.0, 500.0, 10.0)}) {
      for (auto initial : {actuator::SeaInitial::steady, actuator::SeaInitial::unloaded}) {
        const SeaLegTrial old = run_sea_leg(LegSetup{}, {sea, sea, initial}, p, g.record, g.ideal);
        const ActuatedLegTrial now = actuated(g, paper_actuators(sea, sea, initial));
        EXPECT_EQ(now.status, old.status);
        EXPECT_EQ(now.steps, old.steps);
        EXPECT_EQ(now.rmse_m, old.rmse_m) << "l0 " << p.l0_m << ", wn " << sea.omega_n_rad_s;
      }
    }
  }
}

TEST(ActuatedLeg, AFailedRunIsScoredAsRunSeaLegScoresIt) {
  const Gait g = gait(kWorked4);
  LegSetup strict;  // joint stops at 30°: the stance compresses past them
  strict.posture = leg::make_pantograph(leg::KneeBranch::forward, deg_to_rad(30.0));
  const auto sea = sea_at(35.0, 0.65);
  const SeaLegTrial old = run_sea_leg(strict, {sea, sea}, kWorked4, g.record, g.ideal);
  const ActuatedLegTrial now = actuated(g, paper_actuators(sea, sea), false, strict);
  ASSERT_EQ(old.status, SeaStatus::left_workspace);
  EXPECT_EQ(now.status, old.status);
  EXPECT_EQ(now.t_failed_s, old.t_failed_s);
  EXPECT_EQ(now.rmse_m, old.rmse_m);
}

void expect_same_run(const ActuatedLegTrial& a, const ActuatedLegTrial& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.rmse_m, b.rmse_m);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].hip_y_m, b.trajectory[i].hip_y_m);
    EXPECT_EQ(a.trajectory[i].tau_knee_nm, b.trajectory[i].tau_knee_nm);
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(a.usage[j].peak_motor_torque_nm, b.usage[j].peak_motor_torque_nm);
    EXPECT_EQ(a.usage[j].peak_motor_speed_rad_s, b.usage[j].peak_motor_speed_rad_s);
  }
}

// A physical SEA whose Eqs. 6–9 give (35 Hz, 0.65, 100 N·m/rad, ρ) with motor inertia jm.
actuator::PhysicalActuator physical_at(double jm, double rho, double filter_hz = actuator::kNoFilter) {
  return {actuator::to_physical(sea_at(35.0, 0.65, 100.0, rho), jm, 1.0), filter_hz, {}};
}

ActuatorSet physical_set(const actuator::PhysicalActuator& a) {
  ActuatorSet set;
  for (int j = 0; j < 2; ++j) {
    set.joints[j].model = ActuatorModel::physical;
    set.joints[j].physical = a;
  }
  return set;
}

TEST(ActuatedLeg, LimitsFarAboveThePeaksChangeNothingBitForBit) {
  const Gait g = gait(kWorked4);
  const actuator::ActuatorLimits far{1e4, 1e5, 10.0};
  ActuatorSet parametric = paper_actuators(sea_at(35.0, 0.65), sea_at(35.0, 0.65));
  const ActuatedLegTrial free_run = actuated(g, parametric, true);
  parametric.joints[0].parametric.limits = parametric.joints[1].parametric.limits = far;
  expect_same_run(actuated(g, parametric, true), free_run);

  ActuatorSet physical = physical_set(physical_at(0.05, 1.0, 2000.0));
  const ActuatedLegTrial physical_free = actuated(g, physical, true);
  physical.joints[0].physical.limits = physical.joints[1].physical.limits = far;
  expect_same_run(actuated(g, physical, true), physical_free);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(physical_free.usage[j].peak_torque_s, 0.0);
    EXPECT_EQ(physical_free.usage[j].torque_speed_s, 0.0);
  }
}

TEST(ActuatedLeg, PhysicalApproachesParametricAsTheApproximationsHold) {
  // Kp Ka = ωn² Jm/Ks and bm/(Ks Kd Ka) = ρ/(2ξωn): ×10 on Jm and ÷10 on ρ shrink both neglected terms ×10, and
  // the RMSE's distance to the parametric SEA's falls ×10 (first order), as the approximations predict.
  const Gait g = gait(kWorked4);
  auto gap_at = [&](double scale) {
    const double jm = 0.02 * scale, rho = 5.0 / scale;
    const ActuatedLegTrial phys = actuated(g, physical_set(physical_at(jm, rho)));
    const auto sea = sea_at(35.0, 0.65, 100.0, rho);
    const ActuatedLegTrial para = actuated(g, paper_actuators(sea, sea));
    EXPECT_EQ(phys.status, SeaStatus::ok);
    return std::fabs(phys.rmse_m - para.rmse_m) / para.rmse_m;
  };
  // At Kp Ka = 9.7 (scale 1, the warning's threshold) the physical SEA tracks several times worse than Eq. 10.
  EXPECT_GT(gap_at(1.0), 1.0);
  double previous = gap_at(10.0);
  for (double scale : {100.0, 1000.0}) {
    const double gap = gap_at(scale);
    EXPECT_NEAR(previous / gap, 10.0, 1.5) << "scale " << scale;
    previous = gap;
  }
  EXPECT_LT(previous, 1e-2);
}

TEST(ActuatedLeg, UnfilteredAndFastFilterAgree) {
  const Gait g = gait(kWorked4);
  const ActuatedLegTrial unfiltered = actuated(g, physical_set(physical_at(0.05, 1.0)), true);
  const ActuatedLegTrial filtered = actuated(g, physical_set(physical_at(0.05, 1.0, 20000.0)), true);
  ASSERT_EQ(unfiltered.status, SeaStatus::ok);
  ASSERT_EQ(filtered.status, SeaStatus::ok);
  EXPECT_NEAR(filtered.rmse_m, unfiltered.rmse_m, 2e-3 * unfiltered.rmse_m);
  for (int j = 0; j < 2; ++j) {
    // The unfiltered motor torque is computed from dτd/dt along the flow; the filtered one is a state.
    EXPECT_NEAR(filtered.usage[j].peak_motor_torque_nm, unfiltered.usage[j].peak_motor_torque_nm,
                1e-2 * unfiltered.usage[j].peak_motor_torque_nm);
    EXPECT_NEAR(filtered.usage[j].peak_motor_speed_rad_s, unfiltered.usage[j].peak_motor_speed_rad_s,
                1e-2 * unfiltered.usage[j].peak_motor_speed_rad_s);
    EXPECT_NEAR(filtered.usage[j].peak_deflection_rad, unfiltered.usage[j].peak_deflection_rad,
                1e-3 * unfiltered.usage[j].peak_deflection_rad);
  }
  // The deflection is τs/Ks, whose peak the knee's spring torque sets (ideal peak 6.75 N·m, Ks = 100).
  EXPECT_NEAR(unfiltered.usage[1].peak_deflection_rad, 0.0675, 0.01);
}

TEST(ActuatedLeg, ALowTorqueLimitBindsAndCostsTracking) {
  const Gait g = gait(kWorked4);
  for (ActuatorModel model : {ActuatorModel::parametric, ActuatorModel::physical}) {
    ActuatorSet set = model == ActuatorModel::parametric ? paper_actuators(sea_at(35.0, 0.65), sea_at(35.0, 0.65))
                                                         : physical_set(physical_at(0.05, 1.0, 2000.0));
    const ActuatedLegTrial free_run = actuated(g, set, true);
    const actuator::ActuatorLimits low{4.0, 0.0, 0.0};  // the knee needs 6.75 N·m
    if (model == ActuatorModel::parametric) set.joints[1].parametric.limits = low;
    else set.joints[1].physical.limits = low;
    const ActuatedLegTrial limited = actuated(g, set, true);
    SCOPED_TRACE(std::string(to_string(model)));
    ASSERT_EQ(limited.status, SeaStatus::ok);
    EXPECT_GT(limited.rmse_m, 2.0 * free_run.rmse_m);
    EXPECT_GT(limited.usage[1].peak_torque_s, 0.01);
    EXPECT_EQ(limited.usage[1].torque_speed_s, 0.0);
    EXPECT_LE(limited.usage[1].peak_motor_torque_nm, 4.0 * (1.0 + 1e-9) + (model == ActuatorModel::parametric ? 0.5 : 0.0));
    EXPECT_EQ(limited.usage[0].peak_torque_s, 0.0);
  }
}

TEST(ActuatedLeg, ATorqueSpeedLineBindsBeforeThePeak) {
  const Gait g = gait(kWorked4);
  ActuatorSet set = physical_set(physical_at(0.05, 1.0, 2000.0));
  const ActuatedLegTrial free_run = actuated(g, set, true);
  const double speed = free_run.usage[1].peak_motor_speed_rad_s;
  // A peak well above the need, but a line that leaves too little torque at the stance's speed.
  set.joints[1].physical.limits = {20.0, 1.2 * speed, 0.0};
  const ActuatedLegTrial limited = actuated(g, set, true);
  ASSERT_EQ(limited.status, SeaStatus::ok);
  EXPECT_GT(limited.usage[1].torque_speed_s, 0.0);
  EXPECT_EQ(limited.usage[1].peak_torque_s, 0.0);
  EXPECT_NE(limited.rmse_m, free_run.rmse_m);  // it changes the motion (not always for the worse)
}

}  // namespace
}  // namespace seareq::sim
