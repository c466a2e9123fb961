// seareq converge: the convergence test of docs/method.md §7 (how many gait samples the study needs).
#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "seareq/study/converge.hpp"

namespace seareq::app {
namespace {

struct ConvergeArgs {
  std::vector<int> counts{25, 50, 100, 200, 300, 400};
  double tolerance = 0.01;
  int threads = 0;
};

void print_table(const study::ConvergenceResult& r) {
  std::cout << "metrics against N (relative change to the previous N in parentheses):\n";
  for (std::size_t m = 0; m < r.metric_names.size(); ++m) {
    std::cout << "  " << r.metric_names[m] << '\n';
    for (const study::ConvergenceRow& row : r.rows) {
      char line[160];
      if (row.relative_change.empty()) std::snprintf(line, sizeof line, "    N = %4d  %.6g\n", row.n, row.metrics[m]);
      else
        std::snprintf(line, sizeof line, "    N = %4d  %.6g  (%.2f %%)\n", row.n, row.metrics[m],
                      100.0 * row.relative_change[m]);
      std::cout << line;
    }
  }
  if (r.chosen_n)
    std::cout << "chosen N = " << *r.chosen_n << ": every later change stays below " << 100.0 * r.tolerance << " %\n";
  else
    std::cout << "no N converged: some metric still changes by " << 100.0 * r.tolerance
              << " % or more at the largest N; try larger N\n";
}

void setup_converge(CLI::App& root) {
  auto args = std::make_shared<ConvergeArgs>();
  CLI::App* cmd = root.add_subcommand(
      "converge", "Convergence test (docs/method.md §7): metrics of the paper study against the number of samples N");
  cmd->add_option("--n", args->counts, "sample counts, comma separated")->delimiter(',')->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "relative change below which a metric has converged")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->callback([args] {
    study::RunOptions options;
    options.threads = args->threads;
    print_table(study::run_convergence(study::paper_study(), args->counts, args->tolerance, options));
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_converge);

}  // namespace seareq::app
