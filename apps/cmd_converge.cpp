// seareq converge [CONFIG]: the convergence test on the requirement (docs/method.md §7): how many gait samples
// the study needs for its refined bounds to stop depending on the sampling design.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/study/converge.hpp"
#include "seareq/study/ranks.hpp"
#include "signals.hpp"
#include "together.hpp"

namespace seareq::app {
namespace {

struct ConvergeArgs {
  std::string config_file;
  std::string output_dir;
  std::vector<int> counts{25, 50, 100, 200, 300, 400};
  int replicates = 5;
  double tolerance = 0.02;
  int threads = 0;
};

std::string num(double v) { return std::isnan(v) ? std::string() : format_number(v); }

std::string csv_text(const study::ConvergenceResult& r) {
  std::ostringstream out;
  out << "n,param,found,mean,sd,spread95_rel,mean_ci95_half_width,feasible_fraction,settled\n";
  for (const study::ConvergenceRow& row : r.rows)
    for (const study::BoundSpread& b : row.bounds)
      out << row.n << ',' << study::key_of(b.param) << ',' << b.found << ',' << num(b.mean) << ',' << num(b.sd) << ','
          << num(b.spread95_rel) << ',' << num(b.mean_ci_half_width) << ',' << num(row.feasible_fraction) << ','
          << (row.settled ? "true" : "false") << '\n';
  return out.str();
}

// A statistic that exists (a bound found in enough designs) as a number; one that does not is left out.
void put_if_defined(nlohmann::json& j, const char* key, double v) {
  if (std::isfinite(v)) j[key] = v;
}

// For the table: "–" where a statistic does not exist (no design, or one, found the bound).
std::string cell(const char* format, double v) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

nlohmann::json json_of(const study::ConvergenceResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const study::ConvergenceRow& row : r.rows) {
    nlohmann::json bounds = nlohmann::json::object();
    for (const study::BoundSpread& b : row.bounds) {
      // Numbers are numbers (issue 12): per design (replicate k, in order) whether it found a refined bound and,
      // when it did, its value; the statistics are absent where they do not exist (mean and bootstrap width
      // without a design that found it, sd and spread with fewer than two).
      nlohmann::json per_design = nlohmann::json::array();
      for (std::size_t k = 0; k < b.values.size(); ++k) {
        nlohmann::json design = {{"design", k}, {"found", std::isfinite(b.values[k])}};
        if (std::isfinite(b.values[k])) design["value"] = b.values[k];
        per_design.push_back(design);
      }
      nlohmann::json bound = {{"found", b.found}, {"per_design", per_design}};
      put_if_defined(bound, "mean", b.mean);
      put_if_defined(bound, "sd", b.sd);
      put_if_defined(bound, "spread95_rel", b.spread95_rel);
      put_if_defined(bound, "mean_ci95_half_width", b.mean_ci_half_width);
      bounds[std::string(study::key_of(b.param))] = bound;
    }
    rows.push_back({{"n", row.n}, {"feasible_fraction", row.feasible_fraction}, {"settled", row.settled},
                    {"bounds", bounds}});
  }
  // chosen_n only when some N settled (settled true).
  nlohmann::json j = {{"tolerance", r.tolerance}, {"replicates", r.replicates}, {"settled", r.chosen_n.has_value()},
                      {"rows", rows}};
  if (r.chosen_n) j["chosen_n"] = *r.chosen_n;
  return j;
}

void print_table(const study::ConvergenceResult& r) {
  out() << "refined bounds against N (" << r.replicates << " designs per N; spread = 1.96 sd / mean):\n";
  for (const study::ConvergenceRow& row : r.rows) {
    char line[200];
    std::snprintf(line, sizeof line, "  N = %4d  feasible %.3f%s\n", row.n, row.feasible_fraction,
                  row.settled ? "  settled" : "");
    out() << line;
    for (const study::BoundSpread& b : row.bounds) {
      std::snprintf(line, sizeof line, "    %-11s mean %-10s spread %6s %%  bootstrap ±%-9s found %d/%d\n",
                    std::string(study::key_of(b.param)).c_str(), cell("%.5g", b.mean).c_str(),
                    cell("%.2f", 100.0 * b.spread95_rel).c_str(), cell("%.3g", b.mean_ci_half_width).c_str(), b.found,
                    r.replicates);
      out() << line;
    }
  }
  if (r.chosen_n)
    out() << "chosen N = " << *r.chosen_n << ": every refined bound's spread is below " << 100.0 * r.tolerance
              << " %\n";
  else
    out() << "no N settled: some refined bound still spreads by " << 100.0 * r.tolerance
              << " % or more over the designs (or is missing in one); try larger N\n";
}

void setup_converge(CLI::App& root) {
  auto args = std::make_shared<ConvergeArgs>();
  CLI::App* cmd = root.add_subcommand(
      "converge",
      "Convergence test on the requirement (docs/method.md §7): the refined bounds against the number of samples N");
  cmd->add_option("config", args->config_file, "study config (TOML, docs/config.md); default: the paper study");
  cmd->add_option("--n", args->counts, "sample counts, comma separated")->delimiter(',')->capture_default_str();
  cmd->add_option("--replicates", args->replicates, "independent sampling designs (IHS seeds) per N")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "relative 95 % spread below which a bound has converged")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output_dir,
                  "directory for converge.csv and converge.json (default: output.dir with -converge appended: a "
                  "run's results directory is the run's); created, or replaced whole if an earlier converge wrote it");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->callback([args] {
    study::StudyConfig config;
    std::optional<io::ResultsTransaction> transaction;  // rank 0's, which alone writes
    std::string dir;
    set_up_together([&] {  // under mpirun: every rank checks the input; rank 0 alone prints and writes
      if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
      config = args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
      study::validate_convergence(config, args->counts, args->replicates, args->tolerance);
      std::filesystem::path run_dir = std::filesystem::path(config.output_dir).lexically_normal();
      if (run_dir.filename().empty()) run_dir = run_dir.parent_path();  // "out/" is "out"
      dir = args->output_dir.empty() ? run_dir.string() + "-converge" : args->output_dir;
      // The directory is claimed before any work (io/transaction.hpp): it ends with this test's two files or as it was.
      if (study::ranks::is_root())
        transaction.emplace(dir, "-o", std::vector<std::string>{"converge.csv", "converge.json"});
    });
    const CancelOnSignal on_signal;  // SIGINT, SIGTERM: stop at the next trial, DIR as it was, exit 130, 143
    study::RunOptions options;
    options.threads = args->threads;
    options.cancel = &cancel_requested();
    study::ConvergenceResult r;
    try {
      r = study::run_convergence(config, args->counts, args->replicates, args->tolerance, options);
    } catch (const study::Cancelled&) {
      share_received_signal();  // every rank stopped at the same chunk: all exit with the signal one received
      throw;
    }
    if (transaction) {
      io::write_file_atomically(transaction->staging() / "converge.csv", csv_text(r));
      io::write_file_atomically(transaction->staging() / "converge.json", json_of(r).dump(2) + "\n");
      throw_if_cancelled();
      transaction->commit();
    }
    print_table(r);
    out() << "results: " << dir << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_converge);

}  // namespace seareq::app
