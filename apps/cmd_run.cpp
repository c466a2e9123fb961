// seareq run: the whole study (DESIGN §1), by default the paper's (embedded), into a results directory.
#include <chrono>
#include <iostream>
#include <unistd.h>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/figure_data.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/report.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::app {
namespace {

struct RunArgs {
  std::string output_dir;
  int threads = 0;
  bool quiet = false;
};

void setup_run(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand("run", "Run the study (the paper's, embedded) and write its results");
  cmd->add_option("-o,--output", args->output_dir, "results directory (default seareq-out/paper)");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "print only errors and the final summary");
  cmd->callback([args] {
    if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
    study::StudyConfig config = study::paper_study();
    if (!args->output_dir.empty()) config.output_dir = args->output_dir;
    study::RunOptions options;
    options.threads = args->threads;
    if (!args->quiet) {
      const bool tty = isatty(STDERR_FILENO) != 0;
      options.progress = [tty](const std::string& stage, long done, long total) {
        std::cerr << (tty ? "\r" : "") << stage << ": " << done << '/' << total << (tty ? "   " : "\n");
        if (tty && done == total) std::cerr << '\n';
      };
    }
    const auto start = std::chrono::steady_clock::now();
    const study::StudyResult result = study::run_study(config, options);
    io::write_results(result, config.output_dir);
    io::write_figure_data(result, config.output_dir);
    report::write_report(config.output_dir);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::print_summary(std::cout, result, wall);
    std::cout << "results: " << config.output_dir << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(30, setup_run);

}  // namespace seareq::app
