// `seareq sample`: draws a design over the paper's SLIP box (--dims 4) or the unit cube and prints it as CSV
// or JSON (issue 2, item 4).
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <iostream>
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

// Bounds that keep one invocation's memory and work proportional to what it prints: n as the config allows,
// a parameter space of at most 64 dimensions (the study's box has 4), duplication as the config allows, and at
// most 10⁷ printed values (≈ 80 MB held, a few hundred MB of text).
constexpr std::int64_t kMaxN = 1000000;
constexpr std::int64_t kMaxDims = 64;
constexpr std::int64_t kMaxDuplication = 1000;
constexpr std::int64_t kMaxValues = 10000000;

// (Strings are built with append: GCC 12 at -O3 reports a false -Wrestrict on "literal" + std::string.)

std::string quoted_if_empty(const std::string& text) { return text.empty() ? "\"\"" : text; }

// Parses a whole decimal integer in [lo, hi]; anything else (also an empty value) is an InputError naming the
// option, the value and the range.
std::int64_t parse_integer(const std::string& option, const std::string& text, std::int64_t lo, std::int64_t hi,
                           const std::string& why = "") {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end || value < lo || value > hi) {
    std::string allowed = "an integer in [";
    allowed.append(std::to_string(lo)).append(", ").append(std::to_string(hi)).append("]").append(why);
    throw InputError(option, quoted_if_empty(text), allowed);
  }
  return value;
}

// Text goes out in blocks, so the output never has to be held whole.
class BlockWriter {
 public:
  ~BlockWriter() { flush(); }
  std::string& text() {
    if (buffer_.size() > kBlockBytes) flush();
    return buffer_;
  }
  void flush() {
    std::cout << buffer_;
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kBlockBytes = 1 << 20;
  std::string buffer_;
};

void print_csv(const sp::SampleSet& set, const sp::ParameterBox& box) {
  BlockWriter out;
  std::string& header = out.text();
  header += "sample";
  for (const auto& range : box.ranges) header.append(",").append(range.name);
  if (!set.levels.empty()) {
    for (const auto& range : box.ranges) header.append(",level_").append(range.name);
  }
  header += '\n';
  for (int i = 0; i < set.n; ++i) {
    std::string& row = out.text();
    row += std::to_string(i + 1);
    for (int d = 0; d < set.dims; ++d) row.append(",").append(format_number(set.value(i, d)));
    if (!set.levels.empty()) {
      for (int d = 0; d < set.dims; ++d) {
        row.append(",").append(std::to_string(set.levels[static_cast<std::size_t>(i) * set.dims + d]));
      }
    }
    row += '\n';
  }
}

// One JSON object, written as nlohmann's compact dump of it would be, but row by row: the scalar members through
// nlohmann, the n × dims arrays element by element (nlohmann writes doubles in their shortest round-trip form).
void print_json(const sp::SamplingSpec& spec, const sp::SampleSet& set, const sp::ParameterBox& box) {
  using Json = nlohmann::ordered_json;
  Json parameters = Json::array();
  for (const auto& range : box.ranges) {
    parameters.push_back({{"name", range.name}, {"unit", range.unit}, {"lo", range.lo}, {"hi", range.hi}});
  }
  Json head;
  head["method"] = std::string(sp::to_string(spec.method));
  head["n"] = set.n;
  head["dims"] = set.dims;
  head["seed"] = spec.seed;
  if (spec.method == sp::SamplingMethod::ihs) head["duplication"] = spec.duplication;
  head["jitter"] = spec.jitter && !set.levels.empty();
  head["parameters"] = std::move(parameters);
  Json tail;
  tail["seed_out"] = set.seed_out;
  tail["metrics"] = {{"mean_min_dist", set.metrics->mean_min_dist},
                     {"std_min_dist", set.metrics->std_min_dist},
                     {"cov_min_dist", set.metrics->cov_min_dist}};

  BlockWriter out;
  std::string head_text = head.dump();
  head_text.pop_back();  // the closing brace: the arrays follow
  out.text() += head_text;
  const auto write_rows = [&](const char* name, const auto& element) {
    out.text().append(",\"").append(name).append("\":[");
    for (int i = 0; i < set.n; ++i) {
      std::string& row = out.text();
      if (i > 0) row += ',';
      row += '[';
      for (int d = 0; d < set.dims; ++d) {
        if (d > 0) row += ',';
        row += Json(element(i, d)).dump();
      }
      row += ']';
    }
    out.text() += ']';
  };
  if (!set.levels.empty()) {
    write_rows("levels", [&](int i, int d) { return set.levels[static_cast<std::size_t>(i) * set.dims + d]; });
  }
  write_rows("values", [&](int i, int d) { return set.value(i, d); });
  out.text().append(",").append(tail.dump().substr(1)).append("\n");
}

void run_sample(const SampleOptions& options) {
  sp::SamplingSpec spec;
  try {
    spec.method = sp::parse_sampling_method(options.method);
  } catch (const InputError&) {
    throw InputError("--method", quoted_if_empty(options.method), "ihs, lhs, random or sobol");
  }
  if (options.format != "csv" && options.format != "json") {
    throw InputError("--format", quoted_if_empty(options.format), "csv or json");
  }
  const std::int64_t dims = parse_integer("--dims", options.dims, 1, kMaxDims);
  std::string per_dims = " for --dims ";
  per_dims.append(std::to_string(dims)).append(" (n · dims <= ").append(std::to_string(kMaxValues)).append(")");
  spec.n = static_cast<int>(parse_integer("--n", options.n, 1, std::min(kMaxN, kMaxValues / dims),
                                          kMaxValues / dims < kMaxN ? per_dims : ""));
  spec.seed = parse_integer("--seed", options.seed, sp::kSeedMin, sp::kSeedMax);
  spec.duplication = static_cast<int>(parse_integer("--duplication", options.duplication, 1, kMaxDuplication));
  spec.jitter = options.jitter;

  const sp::ParameterBox box = dims == 4 ? sp::slip_box() : sp::unit_cube(static_cast<int>(dims));
  sp::SampleSet set;
  try {
    // The metrics cost O(n²): only JSON prints them.
    set = sp::draw_samples(spec, box, /*with_metrics=*/options.format == "json");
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
                                                "Latin hypercube), random (independent uniform points) or sobol "
                                                "(scrambled Sobol' points, for very large N)")
      ->type_name("ihs|lhs|random|sobol")->required();
  cmd->add_option("--n", options->n,
                  "Number of samples N, an integer in [1, 1000000] with N * M <= 10000000 (the study uses 300; "
                  "ihs also needs D * N^2 * M <= 2e9 for its duplication D: N <= 10000 at D = 5, M = 4)")
      ->type_name("N")
      ->required();
  cmd->add_option("--dims", options->dims,
                  "Number of dimensions M in [1, 64]. M = 4 samples the paper's Table 1 box, in this order: "
                  "l0 in [0.35, 0.40] m, u in [1.5, 3.0] m/s, v in [-1.75, 0.5] m/s (positive up), "
                  "theta0_deg in [35, 45] deg; any other M samples the unit cube [0, 1]^M (x1 ... xM, dimensionless)")
      ->type_name("M")->required();
  cmd->add_option("--seed", options->seed,
                  "Seed of the Park-Miller minimal standard generator, an integer in [1, 2147483646]")
      ->type_name("S")->required();
  cmd->add_option("--duplication", options->duplication,
                  "IHS duplication factor D in [1, 1000]: candidates per free slot (ihs only)")
      ->type_name("D")->capture_default_str();
  cmd->add_flag("--jitter", options->jitter,
                "Place each ihs/lhs sample uniformly inside its cell instead of at the cell centre "
                "(draws continue the design's generator)");
  cmd->add_option("--format", options->format,
                  "Output: csv (header row; columns sample, the parameters in their units, then level_<name> for "
                  "ihs/lhs) or json (one object: levels, values, seed_out, metrics {mean_min_dist, std_min_dist, "
                  "cov_min_dist} in level units; the metrics cost O(N^2), so only json computes them)")
      ->type_name("csv|json")->capture_default_str();
  cmd->footer(
      "Levels are integers 1..N per dimension in slot order; level k maps to the cell centre "
      "lo + (k - 0.5)(hi - lo)/N. Metrics are nearest-neighbour distances in level units (one cell = 1).");
  cmd->callback([options] { run_sample(*options); });
}

}  // namespace

SEAREQ_COMMAND(10, setup_sample);

}  // namespace seareq::app
