#pragma once
// The envelope a motor is chosen by (docs/method.md §6, issue 18): per SEA joint over the gaits that are ok at
// stage 3, the peak and RMS spring torque, the peak spring deflection and the peak motor-side speed and torque,
// each run (detailed, sim::run_actuated_leg) with the study's actuators ([actuator.*]) at the point that meets
// every requirement: the requirement point of the last non-lookup round that set one, whose values already hold
// the earlier rounds' requirements. A parametric SEA's motor torque is its spring torque (it has no motor).
// run_study runs it as its last stage ("actuator envelope", split across ranks and journalled as the others) and
// keeps it in StudyResult::requirement_envelope, which requirements.json is written from.

#include <array>
#include <cstdint>
#include <string>
#include <optional>

#include "seareq/study/check.hpp"
#include "seareq/study/config.hpp"

namespace seareq::study {

struct StudyResult;
class TrialExecutor;

struct RequirementEnvelope {
  PointValues at{};                      // ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s], the swept keys: the point run
  std::string round;                     // the round whose requirement point it is
  ActuatorEnvelope envelope;             // per joint; an ideal joint's is 0
  std::array<sim::ActuatorModel, 3> models{};
  std::array<actuator::ActuatorLimits, 3> limits{};
  int completed = 0;                     // gaits whose run completed (the envelope is over these)
};

// The grid-point part of the sensors' noise key of a study's trial at a point (PointTrials): a hash of the bits
// of its first `count` values (param_count: the four Eq. 10 values, then the swept keys'), so the same point
// draws the same noise whichever round or refinement runs it; a study that sweeps no key hashes the four alone.
std::uint64_t point_noise_key(const PointValues& values, int count);

// The config with the swept keys (StudyConfig::key_params) set to a point's values.
StudyConfig with_keys_at(const StudyConfig& config, const PointValues& values);

// nullopt when no round set a requirement, no gait is ok, or the rounds run ideal actuators ([sea]
// ideal_actuators). The gaits' runs go through the executor (every rank calls it, as a stage of run_study), so
// the envelope is the same for any ranks and threads (written by index, reduced in id order).
std::optional<RequirementEnvelope> requirement_envelope(const StudyResult& result, const TrialExecutor& executor);

}  // namespace seareq::study
