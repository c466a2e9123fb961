// seareq check ACTUATOR.toml [CONFIG]: does this actuator do the study's task, gait by gait (docs/check.md).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/actuator_file.hpp"
#include "seareq/io/check_results.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/stage_cache.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/check_page.hpp"
#include "seareq/study/check.hpp"
#include "seareq/study/ranks.hpp"
#include "signals.hpp"
#include "together.hpp"

namespace seareq::app {
namespace {

struct CheckArgs {
  std::string actuator_file;
  std::string config_file;
  std::string output_dir = "seareq-out/check";
  std::string study_dir;
  int threads = 0;
  bool no_cache = false;
  bool timings = false;
};

void setup_check(CLI::App& root) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = root.add_subcommand(
      "check",
      "Check an actuator against the study's task: run every ok gait with it and judge each against the study's "
      "criterion (docs/check.md); writes check.json, check.csv and the page check.html and prints a one-line verdict");
  // check's own statuses, in place of the other commands' list (which has no 1 and whose 4 is run's).
  cmd->footer(
      "Exit status: 0 the actuator passes; 1 it does not (a result, not an error: the files are written); 2 bad input "
      "(one line naming the file, line, column and key; nothing written); 3 a write failed (DIR as it was); 70 "
      "internal error; 130/143 stopped by SIGINT/SIGTERM (DIR as it was).");
  cmd->add_option("actuator", args->actuator_file,
                  "actuator file (TOML): [ankle], [knee] (and [hip]) or [all]; model = parametric|physical|ideal")
      ->required();
  cmd->add_option("config", args->config_file, "study config (TOML, docs/config.md); default: the paper study");
  cmd->add_option("-o,--output", args->output_dir, "directory for check.json, check.csv and check.html")->capture_default_str();
  cmd->add_option("--study", args->study_dir,
                  "results of a finished `seareq run`: its last round's threshold and the margins to its requirements");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_flag("--no-cache", args->no_cache,
                "compute stages 1-3 and the threshold afresh instead of taking them from the stage cache "
                "(SEAREQ_CACHE_DIR, else $XDG_CACHE_HOME/seareq or ~/.cache/seareq; docs/check.md); results are the same");
  cmd->add_flag("--timings", args->timings, "print each part's wall and CPU time (stages 1-3, threshold, gaits)");
  cmd->callback([args] {
    // Everything is read and validated before anything runs or is written; under mpirun by every rank, which
    // agree on it first, and only rank 0 prints and writes (together.hpp).
    sim::ActuatorSet actuators;
    study::StudyConfig config;
    std::optional<io::StudyRequirements> study;
    study::CheckOptions options;
    std::optional<io::StageCache> cache;  // rank 0's (the others get its chunks through the executor)
    std::optional<io::ResultsTransaction> transaction;  // rank 0's, which alone writes
    std::string cache_off;                // why there is no cache at all ("" when there is one, or --no-cache)
    set_up_together([&] {
      if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
      actuators = io::load_actuator_file(args->actuator_file);
      actuators.validate();
      config = args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
      options.threads = args->threads;
      if (!args->study_dir.empty()) {
        study = io::read_study_requirements(args->study_dir);
        options.threshold_m = study->threshold_m;
        options.threshold_source = study->threshold_source;
        options.statistic = study->statistic;
      }
      if (!study::ranks::is_root()) return;
      // -o as a transaction (io/transaction.hpp), claimed before any work: a file, a directory of other
      // programs' files or a run's results is refused now, and DIR ends with this check's three files or as it was.
      transaction.emplace(args->output_dir, "-o", std::vector<std::string>{"check.json", "check.csv", "check.html"});
      if (args->no_cache) return;
      const std::filesystem::path dir = io::StageCache::default_dir();
      const std::string key = io::stage_cache_key(config, SEAREQ_VERSION, SEAREQ_GIT_REVISION, io::running_executable());
      if (dir.empty()) cache_off = "no cache directory: none of SEAREQ_CACHE_DIR, XDG_CACHE_HOME, HOME is set";
      else if (key.empty()) cache_off = "the running binary cannot be identified";
      if (!cache_off.empty()) return;
      cache.emplace(dir, key);
      if (cache->usable()) options.store = &*cache;
    });
    const CancelOnSignal on_signal;  // SIGINT, SIGTERM: stop at the next trial, DIR as it was, exit 130, 143
    options.cancel = &cancel_requested();
    const auto start = std::chrono::steady_clock::now();
    study::CheckResult result;
    try {
      result = study::run_check(config, actuators, options);
    } catch (const study::Cancelled&) {
      share_received_signal();  // every rank stopped at the same trial: all exit with the signal one received
      throw;
    }
    if (cache && !cache->warning().empty()) std::cerr << "seareq: warning: " << cache->warning() << '\n';
    if (!cache_off.empty())
      std::cerr << "seareq: warning: the stage cache is off (" << cache_off << "): stages 1-3 are computed\n";
    std::vector<report::LookupMargin> lookup_margins;  // with --study: printed below, and on check.html
    if (transaction) {
      const std::filesystem::path& staging = transaction->staging();
      report::CheckSources sources{args->actuator_file, args->config_file, {}};
      std::string why_none;
      if (study) sources.lookup_margins = report::study_lookup_margins(args->study_dir, actuators, result.links, &why_none);
      // A damaged round file must not read as "the actuator lies on no lookup panel".
      if (!why_none.empty()) std::cerr << "seareq: warning: --study: no lookup margins: " << why_none << '\n';
      lookup_margins = sources.lookup_margins;
      io::write_check(result, actuators, study, staging,
                      study ? report::lookup_margins_json(lookup_margins) : nlohmann::json(nullptr));
      report::write_check_page(result, actuators, study, sources, staging);
      throw_if_cancelled();
      transaction->commit();  // from here on the check is done: a signal no longer undoes it
    }
    for (int j = 0; j < 3; ++j) {
      const sim::JointActuator& a = actuators.joints[j];
      if (a.model != sim::ActuatorModel::physical || !sim::has_joint(result.links, j)) continue;  // two links: no ankle
      const actuator::Equivalent eq = actuator::equivalent_parametric(a.physical);
      // Four digits, as the verdict prints its RMSEs (a person reads this line; check.json has every digit).
      char line[200];
      std::snprintf(line, sizeof line, ": physical SEA, Eqs. 6-9 give omega_n %.4g Hz, xi %.4g, Ks %.4g N*m/rad, rho %.4g 1/s",
                    eq.params.omega_n_rad_s / (2.0 * std::numbers::pi), eq.params.xi, eq.params.ks_nm_per_rad,
                    eq.params.rho_per_s);
      out() << sim::kJointNames[j] << line << '\n';
      if (study::ranks::is_root())
        for (const std::string& w : eq.warnings)
          std::cerr << "seareq: warning: " << sim::kJointNames[j] << ": " << w << '\n';
    }
    out() << "threshold: " << result.threshold_source << '\n';
    out() << study::check_verdict(result) << '\n';
    // The margin to the requirement (issue 18: the actuator's ωn against ωn_min at its own Ks, from the study's
    // lookup), one line per lookup panel it lies on.
    for (const report::LookupMargin& m : lookup_margins)
      out() << "margin, round " << m.round << ": " << report::lookup_margin_plain_text(m) << '\n';
    out() << "results: " << args->output_dir << '\n';
    if (args->timings) {
      io::print_timings(out(), result.timings);
      if (cache && cache->usable()) out() << "stage cache: " << cache->found() << " chunks found, " << cache->stored() << " stored ("
                       << cache->path().string() << ")\n";
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char line[64];
      std::snprintf(line, sizeof line, "wall time: %.3f s (after reading the input)\n", wall);
      out() << line;
    }
    // A failing actuator is a result: the files are written, the status says so (on every rank).
    if (!result.pass) throw ExitWith{1};
  });
}

}  // namespace

SEAREQ_COMMAND(35, setup_check);

}  // namespace seareq::app
