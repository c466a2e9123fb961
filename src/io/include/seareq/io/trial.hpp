#pragma once
// One gait sample through the pipeline's stages (docs/method.md §3–5), as `seareq trial` and the Python
// seareq.trial run it, and what they report: the JSON members per stage and the trajectory CSV.

#include <array>
#include <map>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/actuator/sea.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::io {

// Parses "omega_n_hz=W,xi=X,ks=K,rho=R" (all four keys, any order; wn_hz is accepted for omega_n_hz); throws
// InputError naming the bad part.
actuator::SeaParams parse_sea_spec(const std::string& spec);

// The checks of parse_sea_spec on values given by key (omega_n_hz or wn_hz [Hz], xi [-], ks [N·m/rad], rho [1/s]): every key
// once, nothing else, each in range. `flag` starts each message ("--sea"), `shown` is the value it shows for a
// missing or unknown key. Returns the parameters with ωn in rad/s.
actuator::SeaParams checked_sea_params(const std::map<std::string, double>& values, const std::string& flag,
                                       const std::string& shown);

// The touchdown's checks; keys[k] names l0 [m], u [m/s], v [m/s], θ0 [deg] in the messages.
void validate_touchdown(double l0_m, double u_m_s, double v_m_s, double theta0_deg,
                        const std::array<std::string, 4>& keys);

struct TrialRun {
  slip::SlipRecord slip;
  // Run only when slip is ok; otherwise it holds the posture rule's reach alone (status not meaningful).
  sim::IdealLegTrial ideal;
  std::optional<actuator::SeaParams> sea_params;  // the SEA asked for, if any
  std::optional<sim::SeaLegTrial> sea;           // run (detailed) only when the ideal leg is ok
  int links = 3;  // the leg's links: a two-link leg has no ankle, which the JSON leaves out and the CSV leaves empty
};

// Shooting K, the ideal leg and, with `sea`, the SEA leg (knee and ankle both `sea`), each only when the stage
// before it is ok: exactly what `seareq trial` does.
TrialRun run_trial(const sim::LegSetup& setup, const slip::ShootingOptions& shooting, const slip::SlipParams& params,
                   const std::optional<sim::SeaConfig>& sea);

// {"slip": …, "leg": …, "sea": … (when an SEA was asked for)}: a stage's numbers are there when it ran; a stage
// that did not run has status "not_run".
nlohmann::json trial_json(const TrialRun& run);

// One header line naming each column with its unit, then one row per output instant of the ideal leg (none when
// it did not run). The SEA columns are present when the SEA leg ran. A two-link leg's foot and ankle cells
// (phi_foot_rad, rate_ankle_rad_s, tau_ankle_nm, sea_tau_ankle_nm) are empty; its shank is phi_shin_rad.
void write_trajectory_csv(std::ostream& out, const TrialRun& run);

}  // namespace seareq::io
