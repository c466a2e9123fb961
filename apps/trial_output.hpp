#pragma once
// What `seareq trial` prints and writes: JSON members per stage and the trajectory CSV.

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/actuator/sea.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::app {

// Parses "wn_hz=W,xi=X,ks=K,rho=R" (all four keys, any order); throws InputError naming the bad part.
actuator::SeaParams parse_sea_spec(const std::string& spec);

nlohmann::json slip_json(const slip::SlipRecord& record);
nlohmann::json leg_json(const sim::IdealLegTrial& trial);
// sea_trial is null when the ideal leg was not ok (the SEA leg then does not run).
nlohmann::json sea_json(const sim::SeaLegTrial* sea_trial, const actuator::SeaParams& params);

// One header line naming each column with its unit, then one row per output instant. The SEA columns are
// present when sea is not null.
void write_trajectory_csv(std::ostream& out, const sim::IdealLegTrial* ideal, const sim::SeaLegTrial* sea);

}  // namespace seareq::app
