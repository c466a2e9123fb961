#include "seareq/io/manifest.hpp"

#include <chrono>
#include <ctime>

#include "seareq/io/config.hpp"
#include "seareq/io/results.hpp"

namespace seareq::io {

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

nlohmann::json manifest_json(const study::StudyResult& result, const RunInfo& info, const std::string& config_text) {
  nlohmann::json stages = nlohmann::json::array();
  for (const study::StageTiming& t : result.timings) {
    stages.push_back({{"stage", t.stage}, {"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}, {"trials", t.trials}});
    if (t.trials > 0) stages.back()["trials_per_s"] = t.trials_per_s();
  }
  nlohmann::json rounds = nlohmann::json::object();
  for (const study::RoundResult& r : result.rounds) {
    int failed = 0;
    for (const study::GridPoint& g : r.grid) failed += g.n_failed;
    rounds[r.spec.name] = {{"ran", r.ran}, {"points", r.grid.size()}, {"sea_failed", failed}};
    if (!r.ran) rounds[r.spec.name]["skipped_because"] = r.skipped_because;
  }
  return {{"seareq_version", info.version},
          {"git_revision", info.git_revision},
          {"seed", result.config.sampling.seed},
          {"config_fnv1a64", fnv1a64_hex(config_text)},
          {"start_utc", info.start_utc},
          {"end_utc", info.end_utc},
          {"threads", info.threads},
          {"ranks", info.ranks},
          {"stages", stages},
          {"counts",
           {{"samples", result.samples.n},
            {"slip", result.slip_counts},
            {"leg", result.leg_counts},
            {"vaulting", result.vaulting},
            {"rounds", rounds}}}};
}

void write_run_record(const study::StudyResult& result, const RunInfo& info, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string config_text = to_toml(result.config);
  write_file_atomically(dir / "config.toml", config_text);
  write_file_atomically(dir / "manifest.json", manifest_json(result, info, config_text).dump(2) + "\n");
}

}  // namespace seareq::io
