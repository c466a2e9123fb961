#pragma once
// The run record (issue 6 item 3): config.toml, the fully resolved config (passed back to `seareq run` it
// reproduces the run), and manifest.json, what ran, where and how long. Only the manifest holds times; every
// other result file is byte-identical across runs and thread counts.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "seareq/study/pipeline.hpp"

namespace seareq::io {

struct RunInfo {
  std::string version;       // seareq's version (the app's SEAREQ_VERSION)
  std::string git_revision;  // the source revision at configure time, or "unknown"
  std::string start_utc;     // ISO 8601, e.g. 2024-05-01T12:00:00Z
  std::string end_utc;
  int threads = 0;           // worker threads actually used (per rank)
  int ranks = 1;             // MPI processes (mpirun -n): the run used ranks × threads workers
};

// Now, UTC, ISO 8601 to the second ("2024-05-01T12:00:00Z").
std::string utc_now_iso8601();

// {"seareq_version", "git_revision", "seed", "config_fnv1a64", "start_utc", "end_utc", "threads", "ranks",
//  "stages": [{"stage", "wall_s", "cpu_s", "trials", "trials_per_s" (stages that run trials)}], "counts": {"samples", "slip": {...}, "leg": {...},
//  "vaulting", "rounds": {"<name>": {"points", "sea_failed"}}}}. config_text is what config.toml holds.
nlohmann::json manifest_json(const study::StudyResult& result, const RunInfo& info, const std::string& config_text);

// Writes config.toml and manifest.json into dir (created if needed), each atomically.
void write_run_record(const study::StudyResult& result, const RunInfo& info, const std::filesystem::path& dir);

}  // namespace seareq::io
