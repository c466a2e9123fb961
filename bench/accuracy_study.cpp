// The accuracy study behind the production tolerances (bench/README.md, "Choosing the tolerances").
//
// For each candidate tolerance T (abs = rel = T) of one stage's integration — the SLIP stance (`slip`), the
// ideal leg (`ideal`), the SEA leg (`sea`) or all three (`all`) — the others at their defaults, it runs the
// default study at T and at T/100 and reports the largest relative change of every number a result file
// carries per sample: k_opt, the SLIP and the ideal-leg stance times, the peak joint torques, and the RMSE of
// every sample at every grid point of every round. Statuses, counts and requirements must be identical.
//
//     seareq_accuracy STAGE [T ...]      STAGE: slip, ideal, sea or all; default T: 1e-6 … 1e-10
//     seareq_accuracy scaled 1           every stage at its default (× T) against 100× tighter
//
// Issue 7's rule: a tolerance is acceptable when every relative change stays below 1e-6.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "seareq/study/config.hpp"
#include "seareq/study/pipeline.hpp"

namespace {

using seareq::study::StudyResult;

std::string g_stage = "all";

seareq::study::StudyConfig config_at(double tolerance) {
  seareq::study::StudyConfig config = seareq::study::paper_study();
  std::vector<seareq::ode::Tolerances*> stages;
  if (g_stage == "slip" || g_stage == "all") stages.push_back(&config.shooting.stance.tolerances);
  if (g_stage == "ideal" || g_stage == "all") stages.push_back(&config.leg.tolerances);
  if (g_stage == "sea" || g_stage == "all") stages.push_back(&config.leg.sea_tolerances);
  for (seareq::ode::Tolerances* t : stages) {
    t->abs = tolerance;
    t->rel = tolerance;
  }
  if (g_stage == "scaled") {  // T is a factor on every stage's default
    for (seareq::ode::Tolerances* t :
         {&config.shooting.stance.tolerances, &config.leg.tolerances, &config.leg.sea_tolerances}) {
      t->abs *= tolerance;
      t->rel *= tolerance;
    }
  }
  return config;
}

struct Run {
  StudyResult result;
  double wall_s = 0.0;
};

const Run& run_at(double tolerance, std::map<double, Run>& cache) {
  auto it = cache.find(tolerance);
  if (it != cache.end()) return it->second;
  const auto start = std::chrono::steady_clock::now();
  Run run{seareq::study::run_study(config_at(tolerance)), 0.0};
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cache.emplace(tolerance, std::move(run)).first->second;
}

double relative_change(double a, double reference) {
  if (a == reference) return 0.0;
  return std::fabs(a - reference) / std::max(std::fabs(reference), 1e-300);
}

struct Changes {
  double k_opt = 0.0, slip_stance = 0.0, leg_stance = 0.0, peak_torque = 0.0, rmse = 0.0;
  double rmse_abs_m = 0.0;
  double worst_rmse_m = 0.0;  // the RMSE (reference run) of the sample with the largest relative change
  std::string worst_where;
  bool same_statuses = true, same_requirements = true;
};

Changes compare(const StudyResult& a, const StudyResult& ref) {
  Changes c;
  for (std::size_t k = 0; k < a.outcomes.size(); ++k) {
    const auto& oa = a.outcomes[k];
    const auto& orf = ref.outcomes[k];
    if (oa.slip.status != orf.slip.status || oa.leg.status != orf.leg.status) c.same_statuses = false;
    if (oa.slip.status != seareq::slip::SlipStatus::ok || orf.slip.status != seareq::slip::SlipStatus::ok) continue;
    c.k_opt = std::max(c.k_opt, relative_change(oa.slip.k_opt_n_per_m, orf.slip.k_opt_n_per_m));
    c.slip_stance = std::max(c.slip_stance, relative_change(oa.slip.stance_time_s, orf.slip.stance_time_s));
    if (oa.leg.status != seareq::sim::LegStatus::ok || orf.leg.status != seareq::sim::LegStatus::ok) continue;
    c.leg_stance = std::max(c.leg_stance, relative_change(oa.leg.stance_time_s, orf.leg.stance_time_s));
    for (int j = 0; j < 3; ++j)
      c.peak_torque = std::max(c.peak_torque, relative_change(oa.leg.envelope.peak_torque_nm[j],
                                                              orf.leg.envelope.peak_torque_nm[j]));
  }
  for (std::size_t r = 0; r < a.rounds.size(); ++r) {
    const auto& ra = a.rounds[r];
    const auto& rr = ref.rounds[r];
    const auto& qa = ra.requirement.chosen;
    const auto& qr = rr.requirement.chosen;
    if (qa.has_value() != qr.has_value() || (qa && (qa->x != qr->x || qa->y != qr->y))) c.same_requirements = false;
    if (ra.grid.size() != rr.grid.size() || ra.x_values != rr.x_values || ra.y_values != rr.y_values) {
      c.same_requirements = false;
      continue;
    }
    for (std::size_t p = 0; p < ra.grid.size(); ++p) {
      const auto& sa = ra.grid[p].per_sample_rmse_m;
      const auto& sr = rr.grid[p].per_sample_rmse_m;
      if (sa.size() != sr.size() || ra.grid[p].n_failed != rr.grid[p].n_failed) {
        c.same_statuses = false;
        continue;
      }
      for (std::size_t s = 0; s < sa.size(); ++s) {
        const double change = relative_change(sa[s], sr[s]);
        if (change > c.rmse) {
          c.rmse = change;
          c.worst_rmse_m = sr[s];
          const auto& v = ra.grid[p].values;
          c.worst_where = "round " + ra.spec.name + " wn " + std::to_string(v[0]) + " xi " + std::to_string(v[1]) +
                          " ks " + std::to_string(v[2]) + " rho " + std::to_string(v[3]) + " sample index " +
                          std::to_string(s);
        }
        c.rmse_abs_m = std::max(c.rmse_abs_m, std::fabs(sa[s] - sr[s]));
      }
    }
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || (std::string(argv[1]) != "slip" && std::string(argv[1]) != "ideal" &&
                   std::string(argv[1]) != "sea" && std::string(argv[1]) != "all" &&
                   std::string(argv[1]) != "scaled")) {
    std::fprintf(stderr, "usage: seareq_accuracy slip|ideal|sea|all|scaled [T ...]\n");
    return 2;
  }
  g_stage = argv[1];
  std::vector<double> tolerances;
  for (int i = 2; i < argc; ++i) tolerances.push_back(std::strtod(argv[i], nullptr));
  if (tolerances.empty()) tolerances = {1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
  std::map<double, Run> cache;
  std::printf("stage %s (the other stages at their defaults)\n", g_stage.c_str());
  std::printf("%-8s %-8s %9s %9s %9s %9s %9s %11s %8s %8s %9s\n", "T", "ref", "k_opt", "T_slip", "T_leg",
              "peak_tau", "rmse", "rmse_abs_m", "status", "reqs", "wall_s(T)");
  for (double t : tolerances) {
    const Run& run = run_at(t, cache);
    const Run& ref = run_at(t / 100.0, cache);
    const Changes c = compare(run.result, ref.result);
    std::printf("%-8.0e %-8.0e %9.1e %9.1e %9.1e %9.1e %9.1e %11.1e %8s %8s %9.2f\n", t, t / 100.0, c.k_opt,
                c.slip_stance, c.leg_stance, c.peak_torque, c.rmse, c.rmse_abs_m, c.same_statuses ? "same" : "DIFFER",
                c.same_requirements ? "same" : "DIFFER", run.wall_s);
    std::printf("         worst RMSE change at %s (RMSE %.3e m)\n", c.worst_where.c_str(), c.worst_rmse_m);
    std::fflush(stdout);
  }
  return 0;
}
