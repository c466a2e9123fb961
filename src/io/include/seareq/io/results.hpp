#pragma once
// The study's result files (issue 5): samples.csv, round-<name>.csv per round, requirements.json, and the
// summary printed at the end of a run. Every file is written to a temporary name and renamed into place, so
// an interrupted run never leaves a truncated file that looks complete.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/study/pipeline.hpp"

namespace seareq::io {

// The final requirement on one SEA parameter: the latest round that swept it and chose a corner.
struct ParameterRequirement {
  study::SeaParam param;
  study::Demanding direction;
  double bound;                 // config units (Hz for ωn)
  std::string round;
  std::optional<double> bandwidth_hz;  // ωn only: the −3 dB torque bandwidth at (ωn*, ξ*)
};
std::vector<ParameterRequirement> final_requirements(const study::StudyResult& result);

// "ωn ≥ 35 Hz (bandwidth ≥ 69.5 Hz), ξ ≥ 0.65, Ks ≤ 100 N·m/rad, ρ ≤ 5 1/s", or a statement of what was not found.
std::string requirement_statement(const study::StudyResult& result);

// What the study found, as requirements.json's "status" and the summary's last line: "no_feasible_sample" when
// no sample is ok at the ideal-leg stage (no round can run), "no_admissible_point" when a round chose no corner
// or was skipped, else "ok" (`seareq run` exits 4 unless "ok").
std::string study_status(const study::StudyResult& result);

nlohmann::json requirements_json(const study::StudyResult& result);
void write_samples_csv(std::ostream& out, const study::StudyResult& result);
void write_round_csv(std::ostream& out, const study::RoundResult& round);

// Writes every result file into dir (created if needed; `seareq run` passes its staging directory,
// io/transaction.hpp).
void write_results(const study::StudyResult& result, const std::filesystem::path& dir);

// Writes text to path atomically: a temporary file in the same directory whose name holds the process id and a
// counter (no two writers share it), then rename. Throws EnvironmentError naming path and the system's reason
// (disk full, read-only, ...) and removes the temporary.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Counts per status, the requirement statement, and the wall time; with `timings`, a table of every stage's
// wall and CPU time and trials per second (result.timings).
void print_summary(std::ostream& out, const study::StudyResult& result, double wall_s, bool timings = false);

}  // namespace seareq::io
