#include "seareq/study/actuators.hpp"

#include <cstring>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/study/config.hpp"
#include "seareq/study/envelope.hpp"

namespace seareq::study {
namespace {

// "actuator.all" when one table stands for ankle and knee, else "actuator.<joint>".
std::string table_name(const ActuatorTables& tables, int joint, const std::string& context) {
  return context + "." + std::string(!tables.per_joint && joint < 2 ? "all" : sim::kJointNames[joint]);
}

// One joint's actuator; `sea` fills the unset Eq. 10 values (nullptr: each must be set).
sim::JointActuator build(const ActuatorTable& t, const std::array<double, 4>* sea, const std::string& name) {
  const auto value = [&](const std::optional<double>& v, int param, const char* key) {
    if (v) return *v;
    if (sea != nullptr) return (*sea)[param];
    throw InputError(name + "." + key, "(not set)", "a value: the actuator's model needs it");
  };
  sim::JointActuator a;
  a.model = t.model;
  if (t.model == sim::ActuatorModel::parametric) {
    actuator::SeaParams& p = a.parametric.sea;
    p.xi = value(t.xi, 1, "xi");
    p.ks_nm_per_rad = value(t.ks_nm_per_rad, 2, "ks_nm_per_rad");
    p.rho_per_s = value(t.rho_per_s, 3, "rho_per_s");
    if (t.bandwidth_hz) {  // the −3 dB bandwidth is Ω(ξ)·ωn (sea.hpp)
      p.omega_n_rad_s = hz_to_rad_s(*t.bandwidth_hz) / actuator::torque_bandwidth_ratio(p.xi);
    } else {
      p.omega_n_rad_s = hz_to_rad_s(value(t.omega_n_hz, 0, "omega_n_hz"));
    }
    a.parametric.limits = t.limits;
  } else if (t.model == sim::ActuatorModel::physical) {
    if (!t.ks_nm_per_rad) throw InputError(name + ".ks_nm_per_rad", "(not set)", "a value: the physical model needs it");
    a.physical.sea = actuator::reflect_rotor(t.rotor_inertia_kg_m2, t.gear_ratio, t.rotor_damping_nms_per_rad,
                                             *t.ks_nm_per_rad, t.kp, t.kd, t.ka, name);
    a.physical.derivative_filter_hz = t.derivative_filter_hz;
    a.physical.torque_loop_rate_hz = t.torque_loop_rate_hz;
    a.physical.deflection_counts_per_rev = t.deflection_counts_per_rev;
    a.physical.torque_noise_nm = t.torque_noise_nm;
    a.physical.limits = t.limits;
  }
  a.validate(name);
  return a;
}

sim::ActuatorSet build_set(const ActuatorTables& tables, const sim::ControllerSampling& controller,
                           actuator::SeaInitial initial, const std::array<double, 4>* sea, const std::string& context) {
  sim::ActuatorSet set;
  for (int j = 0; j < 3; ++j) set.joints[j] = build(tables.joints[j], sea, table_name(tables, j, context));
  set.initial = initial;
  set.controller = controller;
  set.controller.validate();
  return set;
}

}  // namespace

std::uint64_t point_noise_key(const PointValues& values, int count) {
  std::uint64_t key = 0;
  for (int k = 0; k < count; ++k) {  // the point's values, bit for bit
    std::uint64_t bits;
    std::memcpy(&bits, &values[static_cast<std::size_t>(k)], sizeof bits);
    key = actuator::splitmix64(key ^ bits);
  }
  return key;
}

StudyConfig with_keys_at(const StudyConfig& config, const PointValues& values) {
  StudyConfig applied = config;
  for (std::size_t k = 0; k < config.key_params.size(); ++k) config.key_params[k].set(applied, values[4 + k]);
  return applied;
}

ActuatorTables::ActuatorTables() {
  joints[0].model = joints[1].model = sim::ActuatorModel::parametric;
}

bool paper_like(const ActuatorTables& tables, const sim::ControllerSampling& controller) {
  if (controller.sampled() || tables.joints[2].model != sim::ActuatorModel::ideal) return false;
  for (int j = 0; j < 2; ++j) {
    const ActuatorTable& t = tables.joints[j];
    const actuator::ActuatorLimits& l = t.limits;
    if (t.model != sim::ActuatorModel::parametric || l.peak_torque_nm > 0.0 || l.no_load_speed_rad_s > 0.0 ||
        l.max_deflection_rad > 0.0)
      return false;
  }
  return true;
}

sim::ActuatorSet actuators_at(const StudyConfig& config, const std::array<double, 4>& sea, const std::string& context) {
  return build_set(config.actuators, config.controller_sampling, config.sea_initial, &sea, context);
}

sim::ActuatorSet actuators_at_point(const StudyConfig& config, const PointValues& values, const std::string& context) {
  const std::array<double, 4> sea{values[0], values[1], values[2], values[3]};
  if (config.key_params.empty()) return actuators_at(config, sea, context);
  return actuators_at(with_keys_at(config, values), sea, context);
}

sim::ActuatorSet fixed_actuators(const ActuatorTables& tables, const sim::ControllerSampling& controller,
                                 actuator::SeaInitial initial) {
  return build_set(tables, controller, initial, nullptr, "actuator");
}

PointTrials::PointTrials(const StudyConfig& config, const PointValues& values, const std::string& context)
    : config_(config) {
  const std::array<double, 4> sea{values[0], values[1], values[2], values[3]};
  if (config.key_params.empty()) {
    paper_like_ = paper_like(config.actuators, config.controller_sampling);
    set_ = actuators_at(config, sea, context);
  } else {  // the swept keys' values, applied once for every trial of the point
    const StudyConfig applied = with_keys_at(config, values);
    paper_like_ = paper_like(applied.actuators, applied.controller_sampling);
    set_ = actuators_at(applied, sea, context);
  }
  sea_ = {set_.joints[0].parametric.sea, set_.joints[1].parametric.sea, config.sea_initial,
          config.ideal_actuators_in_rounds};
  point_hash_ = point_noise_key(values, param_count(config));
}

PointTrials::Outcome PointTrials::run(int sample_id, const slip::SlipParams& params, const slip::SlipRecord& record,
                                      const sim::IdealLegTrial& ideal) const {
  if (paper_like_ || config_.ideal_actuators_in_rounds) {
    const sim::SeaLegTrial t = sim::run_sea_leg(config_.leg, sea_, params, record, ideal);
    return {t.status, t.rmse_m};
  }
  const actuator::NoiseKey noise{static_cast<std::uint64_t>(config_.sampling.seed),
                                 static_cast<std::uint64_t>(sample_id), point_hash_};
  const sim::ActuatedLegTrial t = sim::run_actuated_leg(config_.leg, set_, params, record, ideal, false, noise);
  return {t.status, t.rmse_m};
}

}  // namespace seareq::study
