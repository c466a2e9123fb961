// seareq converge [CONFIG]: the convergence test on the requirement (docs/method.md §7): how many gait samples
// the study needs for its refined bounds to stop depending on the sampling design.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/results.hpp"
#include "seareq/study/converge.hpp"
#include "seareq/study/ranks.hpp"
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

nlohmann::json or_null(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json json_of(const study::ConvergenceResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const study::ConvergenceRow& row : r.rows) {
    nlohmann::json bounds = nlohmann::json::object();
    for (const study::BoundSpread& b : row.bounds) {
      nlohmann::json values = nlohmann::json::array();
      for (double v : b.values) values.push_back(or_null(v));
      bounds[std::string(study::key_of(b.param))] = {{"found", b.found},
                                                    {"mean", or_null(b.mean)},
                                                    {"sd", or_null(b.sd)},
                                                    {"spread95_rel", or_null(b.spread95_rel)},
                                                    {"mean_ci95_half_width", or_null(b.mean_ci_half_width)},
                                                    {"per_design", values}};
    }
    rows.push_back({{"n", row.n}, {"feasible_fraction", row.feasible_fraction}, {"settled", row.settled},
                    {"bounds", bounds}});
  }
  return {{"tolerance", r.tolerance}, {"replicates", r.replicates},
          {"chosen_n", r.chosen_n ? nlohmann::json(*r.chosen_n) : nlohmann::json(nullptr)}, {"rows", rows}};
}

void print_table(const study::ConvergenceResult& r) {
  out() << "refined bounds against N (" << r.replicates << " designs per N; spread = 1.96 sd / mean):\n";
  for (const study::ConvergenceRow& row : r.rows) {
    char line[200];
    std::snprintf(line, sizeof line, "  N = %4d  feasible %.3f%s\n", row.n, row.feasible_fraction,
                  row.settled ? "  settled" : "");
    out() << line;
    for (const study::BoundSpread& b : row.bounds) {
      std::snprintf(line, sizeof line, "    %-11s mean %-10.5g spread %6.2f %%  bootstrap ±%-9.3g found %d/%d\n",
                    std::string(study::key_of(b.param)).c_str(), b.mean, 100.0 * b.spread95_rel,
                    b.mean_ci_half_width, b.found, r.replicates);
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
  cmd->add_option("-o,--output", args->output_dir, "directory for converge.csv and converge.json (default: output.dir)");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->callback([args] {
    study::StudyConfig config;
    set_up_together([&] {  // under mpirun: every rank checks the input; rank 0 alone prints and writes
      if (args->threads < 0) throw InputError("--threads", std::to_string(args->threads), "0 (all cores) or more");
      config = args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
    });
    study::RunOptions options;
    options.threads = args->threads;
    const study::ConvergenceResult r =
        study::run_convergence(config, args->counts, args->replicates, args->tolerance, options);
    const std::filesystem::path dir = args->output_dir.empty() ? config.output_dir : args->output_dir;
    if (study::ranks::is_root()) {
      std::filesystem::create_directories(dir);
      io::write_file_atomically(dir / "converge.csv", csv_text(r));
      io::write_file_atomically(dir / "converge.json", json_of(r).dump(2) + "\n");
    }
    print_table(r);
    out() << "results: " << dir.string() << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(40, setup_converge);

}  // namespace seareq::app
