// seareq run [CONFIG]: the whole study (docs/method.md §1), by default the paper's (embedded), into a results directory.
#include <chrono>
#include <iostream>
#include <unistd.h>

#include <tbb/info.h>

#include "command.hpp"
#include "progress.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/manifest.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/run_files.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::app {
namespace {

struct RunArgs {
  std::string config_file;
  std::string output_dir;
  int threads = 0;
  bool quiet = false;
  bool timings = false;
};

void setup_run(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand("run", "Run the study (the paper's, embedded) and write its results");
  cmd->add_option("config", args->config_file, "study config (TOML, docs/config.md); default: the paper study");
  cmd->add_option("-o,--output", args->output_dir, "results directory (overrides output.dir)");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "print only errors and the final summary");
  cmd->add_flag("--timings", args->timings,
                "add each stage's wall and CPU time and trials per second to the summary (the manifest always has them)");
  cmd->callback([args] {
    if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
    // Validated before anything is created on disk.
    study::StudyConfig config =
        args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
    if (!args->output_dir.empty()) config.output_dir = args->output_dir;
    study::RunOptions options;
    options.threads = args->threads;
    if (!args->quiet) {
      auto line = std::make_shared<ProgressLine>(std::cerr, isatty(STDERR_FILENO) != 0);
      options.progress = [line](const std::string& stage, long done, long total) { line->update(stage, done, total); };
    }
    io::RunInfo info{SEAREQ_VERSION, SEAREQ_GIT_REVISION, io::utc_now_iso8601(), "",
                     args->threads > 0 ? args->threads : tbb::info::default_concurrency()};
    const auto start = std::chrono::steady_clock::now();
    study::StudyResult result = study::run_study(config, options);
    report::write_run_files(result, info, config.output_dir);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::print_summary(std::cout, result, wall, args->timings);
    std::cout << "results: " << config.output_dir << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(30, setup_run);

}  // namespace seareq::app
