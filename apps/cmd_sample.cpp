// `seareq sample`: draws a design over the paper's SLIP box (--dims 4) or the unit cube and prints it as CSV
// or JSON (issue 2, item 4).
#include <charconv>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/sampling/draw.hpp"

namespace seareq::app {
namespace {

namespace sp = seareq::sampling;

struct SampleOptions {
  std::string method;
  std::string n;
  std::string dims;
  std::string seed;
  std::string duplication = "5";
  bool jitter = false;
  std::string format = "csv";
};

// (Strings are built with append: GCC 12 at -O3 reports a false -Wrestrict on "literal" + std::string.)

// Parses a whole decimal integer in [lo, hi]; anything else is an InputError naming the option.
std::int64_t parse_integer(const std::string& option, const std::string& text, std::int64_t lo, std::int64_t hi) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end || value < lo || value > hi) {
    std::string allowed = "an integer in [";
    allowed.append(std::to_string(lo)).append(", ").append(std::to_string(hi)).append("]");
    throw InputError(option, text.empty() ? "\"\"" : text, allowed);
  }
  return value;
}

void print_csv(const sp::SampleSet& set, const sp::ParameterBox& box) {
  std::string out = "sample";
  for (const auto& range : box.ranges) out.append(",").append(range.name);
  if (!set.levels.empty()) {
    for (const auto& range : box.ranges) out.append(",level_").append(range.name);
  }
  out += '\n';
  for (int i = 0; i < set.n; ++i) {
    out += std::to_string(i + 1);
    for (int d = 0; d < set.dims; ++d) out.append(",").append(format_number(set.value(i, d)));
    if (!set.levels.empty()) {
      for (int d = 0; d < set.dims; ++d) {
        out.append(",").append(std::to_string(set.levels[static_cast<std::size_t>(i) * set.dims + d]));
      }
    }
    out += '\n';
  }
  std::cout << out;
}

void print_json(const sp::SamplingSpec& spec, const sp::SampleSet& set, const sp::ParameterBox& box) {
  using Json = nlohmann::ordered_json;
  Json parameters = Json::array();
  for (const auto& range : box.ranges) {
    parameters.push_back({{"name", range.name}, {"unit", range.unit}, {"lo", range.lo}, {"hi", range.hi}});
  }
  Json values = Json::array();
  Json levels = Json::array();
  for (int i = 0; i < set.n; ++i) {
    Json row = Json::array();
    for (int d = 0; d < set.dims; ++d) row.push_back(set.value(i, d));
    values.push_back(std::move(row));
    if (!set.levels.empty()) {
      Json level_row = Json::array();
      for (int d = 0; d < set.dims; ++d) level_row.push_back(set.levels[static_cast<std::size_t>(i) * set.dims + d]);
      levels.push_back(std::move(level_row));
    }
  }
  Json out;
  out["method"] = std::string(sp::to_string(spec.method));
  out["n"] = set.n;
  out["dims"] = set.dims;
  out["seed"] = spec.seed;
  if (spec.method == sp::SamplingMethod::ihs) out["duplication"] = spec.duplication;
  out["jitter"] = spec.jitter && spec.method != sp::SamplingMethod::random;
  out["parameters"] = std::move(parameters);
  if (!set.levels.empty()) out["levels"] = std::move(levels);
  out["values"] = std::move(values);
  out["seed_out"] = set.seed_out;
  out["metrics"] = {{"mean_min_dist", set.metrics.mean_min_dist},
                    {"std_min_dist", set.metrics.std_min_dist},
                    {"cov_min_dist", set.metrics.cov_min_dist}};
  // nlohmann writes doubles in their shortest round-trip form.
  std::cout << out.dump() << '\n';
}

void run_sample(const SampleOptions& options) {
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  sp::SamplingSpec spec;
  try {
    spec.method = sp::parse_sampling_method(options.method);
  } catch (const InputError&) {
    throw InputError("--method", options.method, "ihs, lhs or random");
  }
  if (options.format != "csv" && options.format != "json") throw InputError("--format", options.format, "csv or json");
  spec.n = static_cast<int>(parse_integer("--n", options.n, 1, kIntMax));
  const int dims = static_cast<int>(parse_integer("--dims", options.dims, 1, kIntMax));
  spec.seed = parse_integer("--seed", options.seed, sp::kSeedMin, sp::kSeedMax);
  spec.duplication = static_cast<int>(parse_integer("--duplication", options.duplication, 1, kIntMax));
  spec.jitter = options.jitter;

  const sp::ParameterBox box = dims == 4 ? sp::slip_box() : sp::unit_cube(dims);
  sp::SampleSet set;
  try {
    set = sp::draw_samples(spec, box);
  } catch (const InputError& e) {
    // The library names its spec keys ("duplication"); on the command line they are options.
    std::string message = "--";
    throw InputError(message.append(e.what()));
  }
  if (options.format == "csv") {
    print_csv(set, box);
  } else {
    print_json(spec, set, box);
  }
}

void setup_sample(CLI::App& root) {
  auto options = std::make_shared<SampleOptions>();
  CLI::App* cmd = root.add_subcommand(
      "sample", "Draw a sample design of the SLIP parameter box (docs/method.md section 2) and print it");
  cmd->add_option("--method", options->method, "Sampling method: ihs (improved distributed hypercube), lhs (plain "
                                                "Latin hypercube) or random (independent uniform points)")
      ->type_name("ihs|lhs|random")->required();
  cmd->add_option("--n", options->n, "Number of samples N, an integer >= 1 (the study uses 300)")
      ->type_name("N")
      ->required();
  cmd->add_option("--dims", options->dims,
                  "Number of dimensions M >= 1. M = 4 samples the paper's Table 1 box, in this order: "
                  "l0 in [0.35, 0.40] m, u in [1.5, 3.0] m/s, v in [-1.75, 0.5] m/s (positive up), "
                  "theta0_deg in [35, 45] deg; any other M samples the unit cube [0, 1]^M (x1 ... xM, dimensionless)")
      ->type_name("M")->required();
  cmd->add_option("--seed", options->seed,
                  "Seed of the Park-Miller minimal standard generator, an integer in [1, 2147483646]")
      ->type_name("S")->required();
  cmd->add_option("--duplication", options->duplication,
                  "IHS duplication factor D >= 1: candidates per free slot (ihs only)")
      ->type_name("D")->capture_default_str();
  cmd->add_flag("--jitter", options->jitter,
                "Place each ihs/lhs sample uniformly inside its cell instead of at the cell centre "
                "(draws continue the design's generator)");
  cmd->add_option("--format", options->format,
                  "Output: csv (header row; columns sample, the parameters in their units, then level_<name> for "
                  "ihs/lhs) or json (one object: levels, values, seed_out, metrics {mean_min_dist, std_min_dist, "
                  "cov_min_dist} in level units)")
      ->type_name("csv|json")->capture_default_str();
  cmd->footer(
      "Levels are integers 1..N per dimension in slot order; level k maps to the cell centre "
      "lo + (k - 0.5)(hi - lo)/N. Metrics are nearest-neighbour distances in level units (one cell = 1).");
  cmd->callback([options] { run_sample(*options); });
}

}  // namespace

SEAREQ_COMMAND(10, setup_sample);

}  // namespace seareq::app
