#pragma once
// The actuators of a study as its config gives them (docs/config.md, [actuator.*] and [controller]'s sampling
// keys) and the same tables in an actuator file (`seareq check`): one table per SEA joint, or one for all.
//
// A table holds the keys as the user writes them (units in the names), not the model they build: the physical
// rotor is reflected through its gear and the parametric bandwidth converted to ωn only when the actuators of a
// trial are built (actuators_at), so a config written back reads the same numbers it was given.
//
// In a study, each Eq. 10 value a parametric table leaves unset is the round's grid value (ωn, ξ, Ks, ρ of the
// point being run): the default, one parametric table for ankle and knee with nothing set, is the paper's "same
// Eq. 10 SEA at knee and ankle" and runs the same trials bit for bit (through sim::run_sea_leg). An actuator file
// must set every value of its model (fixed_actuators).

#include <array>
#include <cstdint>
#include <vector>
#include <optional>
#include <string>

#include "seareq/actuator/limits.hpp"
#include "seareq/actuator/physical_dynamics.hpp"
#include "seareq/sim/actuated_trial.hpp"

namespace seareq::study {

struct StudyConfig;
inline constexpr int kPointValueCount = 12;  // kMaxRoundParams (config.hpp)
using PointValues = std::array<double, kPointValueCount>;

// One joint's table.
struct ActuatorTable {
  sim::ActuatorModel model = sim::ActuatorModel::ideal;
  // parametric, paper Eq. 10 (unset: the round's value in a study). bandwidth_hz is the −3 dB torque bandwidth
  // Ω(ξ)·ωn (sea.hpp), given instead of omega_n_hz.
  std::optional<double> omega_n_hz, bandwidth_hz, xi, rho_per_s;
  std::optional<double> ks_nm_per_rad;  // both models: the spring (N·m/rad)
  // physical, paper Eq. 4 (physical_dynamics.hpp); 0 = not given (each is required for this model)
  double rotor_inertia_kg_m2 = 0.0, gear_ratio = 0.0, rotor_damping_nms_per_rad = 0.0;
  double kp = 0.0, kd = 0.0, ka = 0.0;
  double derivative_filter_hz = actuator::kNoFilter;  // ∞: none (Eq. 4 exactly)
  double torque_loop_rate_hz = 0.0;                   // 0: continuous
  double deflection_counts_per_rev = 0.0;             // a sampled loop's deflection sensor; 0: infinite resolution
  double torque_noise_nm = 0.0;                       // σ of its spring-torque noise; 0: none
  actuator::ActuatorLimits limits{};                  // 0: no limit
};

struct ActuatorTables {
  bool per_joint = false;               // false: one [actuator.all] table for ankle and knee
  std::array<ActuatorTable, 3> joints;  // ankle, knee, hip (sim::kJointNames); the hip ideal unless given
  ActuatorTables();                     // the paper's: parametric ankle and knee with nothing set, ideal hip
};

// True for the paper's actuators: parametric ankle and knee without limits, an ideal hip, a continuous
// controller. Such trials run through sim::run_sea_leg (the same RMSE as run_actuated_leg, bit for bit, faster).
bool paper_like(const ActuatorTables& tables, const sim::ControllerSampling& controller);

// The actuators of a trial at the Eq. 10 values `sea` (ωn in Hz, ξ, Ks, ρ; the round's grid point) for every
// value a parametric table leaves unset. Throws InputError naming "<context>.<key>" for actuators that do not
// validate (sim::ActuatorSet::validate).
sim::ActuatorSet actuators_at(const StudyConfig& config, const std::array<double, 4>& sea,
                              const std::string& context = "actuator");
// The same at a round point: its swept keys' values applied to a copy of the config first (once per point).
sim::ActuatorSet actuators_at_point(const StudyConfig& config, const PointValues& values,
                                    const std::string& context = "actuator");

// The actuators of an actuator file or of a config's tables alone: every value must be set. Throws InputError
// naming the first unset key ("actuator.knee.xi") or what does not validate.
sim::ActuatorSet fixed_actuators(const ActuatorTables& tables, const sim::ControllerSampling& controller,
                                 actuator::SeaInitial initial = actuator::SeaInitial::steady);

// The SEA trials of a study at one point (the round's Eq. 10 values `sea`, as actuators_at), built once for
// every sample run there: the paper's actuators through sim::run_sea_leg (bit for bit the study of before the
// actuator tables), any other through sim::run_actuated_leg with the sensors' noise keyed by (sampling.seed,
// the sample's id, a hash of the point's values), so a result never depends on the threads.
class PointTrials {
 public:
  // Throws InputError naming "<context>.<key>" for actuators that do not validate.
  // `values`: the point's values of every round parameter (the swept keys' applied to the actuators and
  // controller once, here); the noise is keyed by all of them.
  PointTrials(const StudyConfig& config, const PointValues& values, const std::string& context = "actuator");
  struct Outcome {
    sim::SeaStatus status;
    double rmse_m;
  };
  Outcome run(int sample_id, const slip::SlipParams& params, const slip::SlipRecord& record,
              const sim::IdealLegTrial& ideal) const;

 private:
  const StudyConfig& config_;
  bool paper_like_ = true;
  sim::SeaConfig sea_{};
  sim::ActuatorSet set_{};
  std::uint64_t point_hash_ = 0;
};

}  // namespace seareq::study
