// The accuracy study behind the production tolerances (bench/README.md, "Choosing the tolerances").
//
// For each candidate tolerance T (abs = rel = T) of one stage's integration — the SLIP stance (`slip`), the
// ideal leg (`ideal`) or the SEA leg (`sea`), the others at their defaults — it runs the default study at T
// and at T/100 and reports the largest relative change of every number a result file carries per sample:
// k_opt, the SLIP and the ideal-leg stance times, the peak joint torques, and the RMSE of every sample at
// every grid point of every round. Statuses, counts and requirements must be identical.
//
//     seareq_accuracy slip|ideal|sea [T ...]   default T: 1e-6 … 1e-10
//     seareq_accuracy scaled [F ...]           every stage at its default × F against 100× tighter (F = 1)
//
// Issue 7's rule: a tolerance is acceptable when every relative change stays below 1e-6.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seareq/study/accuracy.hpp"
#include "seareq/study/config.hpp"

namespace {

namespace study = seareq::study;

struct Run {
  study::StudyResult result;
  double wall_s = 0.0;
};

Run run(const study::StudyConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  Run r{study::run_study(config), 0.0};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::optional<study::IntegrationStage> stage_of(const std::string& name) {
  if (name == "slip") return study::IntegrationStage::slip;
  if (name == "ideal") return study::IntegrationStage::ideal_leg;
  if (name == "sea") return study::IntegrationStage::sea_leg;
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const std::optional<study::IntegrationStage> stage = stage_of(mode);
  if (!stage && mode != "scaled") {
    std::fprintf(stderr, "usage: seareq_accuracy slip|ideal|sea [T ...] | scaled [F ...]\n");
    return 2;
  }
  std::vector<double> values;
  for (int i = 2; i < argc; ++i) values.push_back(std::strtod(argv[i], nullptr));
  if (values.empty()) values = stage ? std::vector<double>{1e-6, 1e-7, 1e-8, 1e-9, 1e-10} : std::vector<double>{1.0};

  // Each config's run, by its tolerance (or factor), so a reference that is also a candidate runs once.
  std::map<double, Run> runs;
  auto run_at = [&](double v) -> const Run& {
    auto it = runs.find(v);
    if (it != runs.end()) return it->second;
    const study::StudyConfig base = study::paper_study();
    const study::StudyConfig config =
        stage ? study::with_tolerance(base, *stage, v) : study::with_scaled_tolerances(base, v);
    return runs.emplace(v, run(config)).first->second;
  };

  std::printf("%s\n", stage ? ("stage " + mode + " (the others at their defaults)").c_str()
                             : "every stage at its default x F (column T is F)");
  std::printf("%-8s %-8s %9s %9s %9s %9s %9s %11s %8s %8s %9s\n", "T", "ref", "k_opt", "T_slip", "T_leg",
              "peak_tau", "rmse", "rmse_abs_m", "status", "reqs", "wall_s(T)");
  for (double v : values) {
    const Run& candidate = run_at(v);
    const Run& reference = run_at(v / 100.0);
    const study::ResultChanges c = study::compare_results(candidate.result, reference.result);
    std::printf("%-8.0e %-8.0e %9.1e %9.1e %9.1e %9.1e %9.1e %11.1e %8s %8s %9.2f\n", v, v / 100.0, c.k_opt,
                c.slip_stance_time, c.leg_stance_time, c.peak_torque, c.rmse, c.rmse_abs_m,
                c.same_statuses ? "same" : "DIFFER", c.same_requirements ? "same" : "DIFFER", candidate.wall_s);
    std::printf("         worst RMSE change at %s (RMSE %.3e m)\n", c.worst_rmse_where.c_str(), c.worst_rmse_m);
    std::fflush(stdout);
  }
  return 0;
}
