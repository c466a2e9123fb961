// seareq run [CONFIG]: the whole study (docs/method.md §1), by default the paper's (embedded), into a results
// directory, as a transaction (io/transaction.hpp): DIR ends up holding this run's complete results, or as it was.
#include <chrono>
#include <optional>
#include <iostream>
#include <unistd.h>

#include <tbb/info.h>

#include "command.hpp"
#include "progress.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/journal.hpp"
#include "seareq/io/manifest.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/run_files.hpp"
#include "seareq/study/pipeline.hpp"
#include "seareq/study/ranks.hpp"
#include "signals.hpp"
#include "together.hpp"

namespace seareq::app {
namespace {

struct RunArgs {
  std::string config_file;
  std::string output_dir;
  int threads = 0;
  bool quiet = false;
  bool timings = false;
  bool resume = false;
};

// The command that continues this run, for the message of a stopped one.
std::string resume_command(const RunArgs& args, const std::string& output_dir) {
  const auto quoted = [](const std::string& w) { return std::string(1, '\'').append(w).append(1, '\''); };
  std::string command = "seareq run";
  if (!args.config_file.empty()) command.append(" ").append(quoted(args.config_file));
  return command.append(" -o ").append(quoted(output_dir)).append(" --resume");
}

void setup_run(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand("run", "Run the study (the paper's, embedded) and write its results");
  cmd->add_option("config", args->config_file, "study config (TOML, docs/config.md); default: the paper study");
  CLI::Option* output = cmd->add_option(
      "-o,--output", args->output_dir,
      "results directory (overrides output.dir): created, or replaced whole if an earlier run wrote it");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "print only errors and the final summary");
  cmd->add_flag("--timings", args->timings,
                "add each stage's wall and CPU time and trials per second to the summary (the manifest always has them)");
  cmd->add_flag("--resume", args->resume,
                "continue a stopped or killed run on the same results directory from its journal "
                "(DIR.journal.sqlite): the files end as an uninterrupted run's; refused for another config");
  cmd->footer(
      "The summary ends with `status:` ok, no_feasible_sample (no sample is ok at the ideal-leg stage) or "
      "no_admissible_point (a round chose no corner or was skipped); the last two exit with status 4, with every "
      "result file written. SIGINT/SIGTERM stop the run within about a second and leave the results directory as "
      "it was (exit 130/143), with the finished chunks of trials kept in the journal DIR.journal.sqlite for --resume "
      "(also after a kill); the journal is removed once the results are in place.");
  cmd->callback([args, output] {
    // Everything is validated, and the results directory claimed (by rank 0, which alone writes), before any
    // work; under mpirun every rank agrees on that first (together.hpp).
    study::StudyConfig config;
    std::optional<io::ResultsTransaction> transaction;
    std::optional<io::Journal> journal;  // rank 0's (the others get its chunks through the executor)
    set_up_together([&] {
      if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
      config = args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
      if (!args->output_dir.empty()) config.output_dir = args->output_dir;
      if (!study::ranks::is_root()) return;
      transaction.emplace(config.output_dir, output->count() > 0 ? "-o" : "output.dir");
      // The journal's key is the study without its output directory: the journal's place already ties it to the
      // directory, and `-o out` and `-o ./out/` are one run.
      study::StudyConfig study_alone = config;
      study_alone.output_dir.clear();
      journal.emplace(io::Journal::path_for(transaction->dir()),
                      io::journal_key(io::to_toml(study_alone), SEAREQ_VERSION, SEAREQ_GIT_REVISION), args->resume);
      if (journal->replaced_earlier())
        std::cerr << "seareq: warning: removed " << journal->path().string()
                  << ", the journal of an earlier stopped run on this results directory (--resume continues such a "
                     "run when its config and build are this run's)\n";
    });
    const CancelOnSignal on_signal;
    study::RunOptions options;
    options.threads = args->threads;
    options.cancel = &cancel_requested();
    if (journal) options.journal = &*journal;
    if (!args->quiet && study::ranks::is_root()) {
      auto line = std::make_shared<ProgressLine>(std::cerr, isatty(STDERR_FILENO) != 0);
      options.progress = [line](const std::string& stage, long done, long total) { line->update(stage, done, total); };
    }
    io::RunInfo info{SEAREQ_VERSION, SEAREQ_GIT_REVISION, io::utc_now_iso8601(), "",
                     args->threads > 0 ? args->threads : tbb::info::default_concurrency(), study::ranks::size()};
    const auto start = std::chrono::steady_clock::now();
    study::StudyResult result;
    try {
      try {
        result = study::run_study(config, options);
      } catch (const study::Cancelled&) {
        share_received_signal();  // every rank stopped at the same chunk: all exit with the signal one received
        throw;
      }
      if (transaction)
        report::write_run_files(result, info, transaction->staging(), config.output_dir, throw_if_cancelled);
    } catch (const study::Cancelled&) {
      if (journal && reports_errors())
        std::cerr << "seareq: the finished trials are kept in " << journal->path().string()
                  << "; continue with: " << resume_command(*args, config.output_dir) << '\n';
      throw;
    }
    if (transaction) {
      transaction->commit();  // from here on the run is done: a signal no longer undoes it
      journal->remove();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::print_summary(out(), result, wall, args->timings);
    out() << "results: " << config.output_dir << '\n';
    if (io::study_status(result) != "ok") throw ExitWith{kExitNoRequirement};
  });
}

}  // namespace

SEAREQ_COMMAND(30, setup_run);

}  // namespace seareq::app
