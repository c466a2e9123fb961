#pragma once
// The result files of `seareq check` (docs/method.md §5–6) and what it reads from a finished study.
//
//   check.json  the actuators (each joint's model, parameters, limits; a physical SEA's equivalent (ωn, ξ, Ks, ρ)
//               of Eqs. 6–9 and its approximation warnings), the threshold and where it came from, the pooled
//               RMSE, the verdict, counts per failure reason, per gait the row of check.csv, and with a study
//               the margins of the actuator's (ωn, ξ, Ks, ρ) to the study's requirements;
//   check.csv   one row per gait: id, status, rmse_m, pass, reason, stance_time_s, then per joint (ankle, knee,
//               hip) peak_motor_torque_nm, peak_motor_speed_rad_s, peak_deflection_rad, peak_spring_torque_nm,
//               rms_spring_torque_nm, peak_torque_limited_s, torque_speed_limited_s
//   A two-link leg (CheckResult::links) has no ankle: check.json leaves it out everywhere, check.csv keeps its
//   columns with empty cells (as samples.csv does).
//   check.json also has "envelope": per SEA joint the largest of those over the gaits whose run completed
//               (study::actuator_envelope), and the gait that set the peak motor torque

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/sim/actuated_trial.hpp"
#include "seareq/study/check.hpp"

namespace seareq::io {

// What `--study DIR` gives: the threshold of the last round that ran and the requirements (requirements.json).
struct StudyRequirements {
  double threshold_m = 0.0;
  std::string threshold_source;
  study::Statistic statistic = study::Statistic::pooled;  // the statistic that round's threshold bounds
  nlohmann::json requirements;  // requirements.json's "requirements" object
};
// Throws InputError naming "--study" when DIR/requirements.json is missing, unreadable or has no round that ran.
StudyRequirements read_study_requirements(const std::filesystem::path& dir);

// The margins of each SEA's (ωn, ξ, Ks, ρ) — a physical SEA's Eq. 6–9 equivalent — to the study's requirements
// (requirements.json's "requirements"): per joint and parameter {actuator, required_min or required_max, margin,
// meets}; margin ≥ 1 meets it (no margin for a value of 0 under a maximum: it meets any). Only the joints a leg
// of `links` links has (sim::has_joint: no ankle for two).
nlohmann::json check_margins(const sim::ActuatorSet& actuators, const nlohmann::json& requirements, int links);

// Each joint's actuator as JSON (model, parameters in file units, limits, equivalent point and warnings), for the
// joints a leg of `links` links has.
nlohmann::json actuators_json(const sim::ActuatorSet& actuators, int links);

// Writes check.json and check.csv into dir (created if needed). `study` adds the margins; `lookup_margins`, when
// not null, is check.json's "lookup_margins" (the margins on the study's lookup panels, computed by the report
// layer: report::lookup_margins_json).
void write_check(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                 const std::optional<StudyRequirements>& study, const std::filesystem::path& dir,
                 const nlohmann::json& lookup_margins = nullptr);

}  // namespace seareq::io
