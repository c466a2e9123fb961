#pragma once
// One stage's timing, as `--timings` and manifest.json show it: its own header because both run_study
// (pipeline.hpp) and run_check (check.hpp) report it, and pipeline.hpp includes check.hpp's types.

#include <string>

namespace seareq::study {

struct StageTiming {
  std::string stage;
  double wall_s = 0.0, cpu_s = 0.0;  // cpu_s: the process's CPU time, all threads together
  long trials = 0;                   // samples or SEA trials the stage ran; 0 for the writing stages
  bool from_store = false;           // some of its chunks came from a store (the stage cache, a resume): no rate
  double trials_per_s() const { return wall_s > 0.0 ? static_cast<double>(trials) / wall_s : 0.0; }
};

}  // namespace seareq::study
