#pragma once
// The study's result files (issue 5): samples.csv, round-<name>.csv and round-<name>-frontier.csv per round,
// requirements.json, and the
// summary printed at the end of a run. Every file is written to a temporary name and renamed into place, so
// an interrupted run never leaves a truncated file that looks complete.

#include <filesystem>
#include <array>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/study/pipeline.hpp"

namespace seareq::io {

// The final requirement on one SEA parameter, from the latest non-lookup round that swept it and found a
// requirement point (the least demanding point of its frontier, docs/method.md §6).
struct ParameterRequirement {
  study::RoundParam param = study::SeaParam::omega_n;  // a SEA parameter or a swept key
  study::Demanding direction = study::Demanding::higher;
  double bound = 0.0;           // config units (Hz for ωn): the refined crossing, or the grid value of the point
  std::string round;
  std::optional<double> bandwidth_hz;  // ωn only: the −3 dB torque bandwidth at (ωn*, ξ*)
  double grid = 0.0;            // the grid value it came from (the bracket's holding side for a crossing)
  bool refined = false;         // a crossing refined on this parameter's line (else the line's grid value)
  bool edge = false;            // at the grid's least demanding end: no requirement within the range
  study::PointValues at{};      // the requirement point (this parameter's entry is `bound`)
  std::optional<std::array<double, 2>> ci95;            // refined only, with the bootstrap on
  std::optional<std::array<double, 2>> bandwidth_ci95;  // ωn refined only
  std::optional<double> bound_for_any;  // refined only: the bound over every grid value of the other parameter
};
std::vector<ParameterRequirement> final_requirements(const study::StudyResult& result);

// Per non-lookup round that sets a final requirement: "ωn ≥ 46.5 Hz [45.9, 47.1] (bandwidth ≥ 76.8 Hz) for
// any ξ in [0.3, 1] — at Ks = 100 N·m/rad, ρ = 5 1/s", joined by "; ", then what was not found. An edge is
// never printed as a bound: "no bound on Ks within [10, 500] N·m/rad".
std::string requirement_statement(const study::StudyResult& result);

// What the study found, as requirements.json's "status" and the summary's last line: "no_feasible_sample" when
// no sample is ok at the ideal-leg stage (no round can run), "no_admissible_point" when a round found no
// point on its frontier or was skipped, else "ok" (`seareq run` exits 4 unless "ok").
std::string study_status(const study::StudyResult& result);

// Per lookup round: "round IV: ωn ≥ 15.2 Hz [..] at Ks = 10 N·m/rad, ... (ξ = 0.3, ρ = 10 1/s)".
std::string lookup_statement(const study::RoundResult& round, const study::StudyConfig& config);

// What the run found, exactly as `seareq run` prints it: "requirement: " + requirement_statement, then one
// "lookup " + lookup_statement per lookup round, each line ending in '\n'. requirements.json keeps it as
// "summary_statement" so that the report shows the terminal's text without formatting it a second time.
std::string summary_statement(const study::StudyResult& result);

nlohmann::json requirements_json(const study::StudyResult& result);
void write_samples_csv(std::ostream& out, const study::StudyResult& result);
// round-<name>.csv: omega_n_hz,xi,ks,rho, one column per swept key of the study (its path), then the
// statistics.
void write_round_csv(std::ostream& out, const study::RoundResult& round, const study::StudyConfig& config);
// round-<name>-frontier.csv, one row per grid line (lines along x at every y value, then along y at every x):
//   fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status,grid_holding,grid_failing,sign_changes,
//   evaluations,converged,bootstrap_undetermined,failed_decided
// crossing: the refined value (status crossed or crossed_more_than_once), the least demanding end
// (holds_everywhere: no bound within the range) or empty (holds_nowhere); ci95_lo/hi: the 95 % percentile
// bootstrap interval of a refined crossing (else empty); grid_holding/grid_failing: the bracket's grid values;
// evaluations: SEA points run to refine it; failed_decided: the line's points whose verdict failed SEA runs
// decide, as "value:id id ..." joined by ";" (empty when none). Parameters in config units.
void write_frontier_csv(std::ostream& out, const study::RoundResult& round, const study::StudyConfig& config);

// Writes every result file into dir (created if needed; `seareq run` passes its staging directory,
// io/transaction.hpp).
void write_results(const study::StudyResult& result, const std::filesystem::path& dir);

// Writes text to path atomically: a temporary file in the same directory whose name holds the process id and a
// counter (no two writers share it), then rename. Throws EnvironmentError naming path and the system's reason
// (disk full, read-only, ...) and removes the temporary.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// A leg-design round as the terminal shows it: its legs, the range of their reachable fractions (n_ok / samples)
// and the leg that reaches most, how many legs the repeated round found a bound on; and when one axis is
// robot.ankle_knee_ratio (the round compares posture rules: the coupled rule's λ, 1 being the pantograph's
// shape) one line per rule with its reachable fraction at each value of the other axis. Lines end in '\n'.
std::string design_round_summary(const study::RoundResult& round, const study::StudyResult& result);

// Why the lines of a SEA round that were not crossed have no crossing, one group per reason and direction, each
// '\n'-terminated and indented by two spaces ("" when every line crossed):
//   "ξ at ωn = 47.5, 60 Hz: every grid point holds (an edge: no bound within [0.3, 1])";
//   "ξ at ωn = 10, 22.5, 35 Hz: no grid point holds (nothing within [0.3, 1] suffices)";
//   "gear at rate = 500 Hz: holds at gear = 100, 150 but fails at the more demanding gear = 50 (16 of 16 SEA
//    runs failed there): more demand does worse along this line, so it gives no bound 'gear ≤ …'".
std::string uncrossed_lines_text(const study::RoundResult& round, const study::StudyConfig& config);

// Counts per status, the requirement statement, and the wall time; with `timings`, a table of every stage's
// wall and CPU time and trials per second (result.timings).
void print_summary(std::ostream& out, const study::StudyResult& result, double wall_s, bool timings = false);

// That table (`seareq run --timings`, `seareq check --timings`): per stage its wall and CPU time (all threads
// together) and, for a stage that ran trials, trials per second and CPU microseconds per trial.
void print_timings(std::ostream& out, const std::vector<study::StageTiming>& timings);

}  // namespace seareq::io
