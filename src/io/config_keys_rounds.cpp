// The table of config keys, continued: the round axes, [[rounds]], [requirements] and [output] (see "Adding a
// key" in config_keys.cpp). What relates a round's keys to each other (references to earlier rounds, which
// parameters are fixed, what a criterion kind needs) is checked in config_cross.cpp.
#include "config_detail.hpp"
#include "config_keys.hpp"
#include "seareq/core/error.hpp"

namespace seareq::io {

using study::Demanding;
using study::SeaParam;
using study::StudyConfig;

std::span<const RoundAxis> round_axes() {
  using detail::in_closed;
  using detail::in_open_closed;
  static const std::array<RoundAxis, 4> axes{{
      {SeaParam::omega_n, "omega_n_hz", "Hz", in_open_closed(0.0, 1000.0), Demanding::higher,
       "SEA natural frequency ωn/2π (Eq. 10); up to 1 kHz, ten times the fastest series-elastic joints, so a "
       "trial's fastest mode (2ξωn) stays within about 10⁵ 1/s"},
      {SeaParam::xi, "xi", "", in_open_closed(0.0, 10.0), Demanding::higher,
       "SEA damping ratio ξ (Eq. 10); up to 10, far overdamped"},
      {SeaParam::ks, "ks", "N·m/rad", in_closed(0.0, 1e5), Demanding::lower,
       "spring stiffness Ks (Eq. 10); up to 10⁵ N·m/rad, stiffer than a rigid hobby servo"},
      {SeaParam::rho, "rho", "1/s", in_closed(0.0, 1000.0), Demanding::lower,
       "load-feedback zero ρ (Eq. 10); up to 1000 1/s, the range of ωn"},
  }};
  return axes;
}

const RoundAxis& round_axis(SeaParam param) { return round_axes()[static_cast<std::size_t>(param)]; }

namespace detail {
namespace {

// Round names become file names (round-<name>.csv) and appear in HTML: a safe alphabet only.
std::string check_round_name(std::string_view s) {
  if (s.empty()) return "empty";
  if (s.size() > 64) return std::to_string(s.size()) + " characters";
  for (char ch : s) {
    const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '-';
    if (!ok) return in_quotes(s) + " has a character other than A-Z, a-z, 0-9, _ and -";
  }
  return "";
}

std::string check_dir(std::string_view s) { return s.empty() ? "the path is empty" : ""; }

// The fixed values of a round are always "the SEA parameters not swept", in SeaParam order (two, three or all
// four); keeps the values of the parameters that stay fixed. Does nothing when x and y are the same parameter.
void realign_fixed(study::RoundSpec& round) {
  if (round.x.param == round.y.param) return;
  std::vector<study::FixedValue> fixed;
  for (SeaParam p : study::kSeaParams) {
    if (round.x.param == p || round.y.param == p) continue;
    fixed.push_back({p, {}});
    for (const study::FixedValue& old : round.fixed)
      if (old.param == p) fixed.back().value = old.value;
  }
  round.fixed = fixed;
}

// The keys the rounds sweep, rebuilt from their axes in order of first use (so a round changed back to SEA
// parameters leaves no key behind) with each axis' RoundParam renumbered; `paths` holds every key axis' path.
void rebuild_key_params(StudyConfig& c, const std::vector<std::array<std::string, 2>>& paths) {
  std::vector<study::KeyParam> keys;
  for (std::size_t r = 0; r < c.rounds.size(); ++r) {
    study::Axis* axes[2] = {&c.rounds[r].x, &c.rounds[r].y};
    for (int a = 0; a < 2; ++a) {
      const std::string& path = paths[r][a];
      if (path.empty()) continue;
      std::size_t k = 0;
      while (k < keys.size() && keys[k].path != path) ++k;
      if (k == keys.size()) {
        if (keys.size() == static_cast<std::size_t>(study::kMaxKeyParams))
          throw InputError("rounds[" + std::to_string(r) + "]." + (a == 0 ? "x" : "y") + ".param", path,
                           "at most " + std::to_string(study::kMaxKeyParams) + " different swept keys in a study");
        keys.push_back(key_param_of(path, "rounds[" + std::to_string(r) + "].param"));
      }
      axes[a]->param = study::RoundParam(4 + static_cast<int>(k));
    }
  }
  c.key_params = std::move(keys);
  for (std::size_t k = 0; k < c.key_params.size(); ++k) c.demanding[4 + k] = c.key_params[k].demanding;
}

// The path of every key axis of `c` (empty for a SEA parameter).
std::vector<std::array<std::string, 2>> key_paths(const StudyConfig& c) {
  std::vector<std::array<std::string, 2>> paths(c.rounds.size());
  for (std::size_t r = 0; r < c.rounds.size(); ++r) {
    if (!c.rounds[r].x.param.is_sea()) paths[r][0] = study::key_of(c, c.rounds[r].x.param);
    if (!c.rounds[r].y.param.is_sea()) paths[r][1] = study::key_of(c, c.rounds[r].y.param);
  }
  return paths;
}

template <study::Axis study::RoundSpec::*A>
KeyAccess param_access() {
  return {[](const StudyConfig& c, int k) -> ConfigValue { return study::key_of(c, (c.rounds[k].*A).param); },
          [](StudyConfig& c, int k, const ConfigValue& v) {
            const std::string& name = std::get<std::string>(v);
            std::vector<std::array<std::string, 2>> paths = key_paths(c);
            const int a = &(c.rounds[k].*A) == &c.rounds[k].x ? 0 : 1;
            if (const auto sea = study::parse_sea_param(name)) {
              (c.rounds[k].*A).param = *sea;
              paths[k][a].clear();
            } else {
              paths[k][a] = name;
            }
            rebuild_key_params(c, paths);
            realign_fixed(c.rounds[k]);
          }};
}

template <study::Axis study::RoundSpec::*A>
std::optional<Bounds> axis_bounds(const StudyConfig& c, int k) {
  const study::RoundParam p = (c.rounds[k].*A).param;
  if (p.is_sea()) return round_axis(p.sea()).bounds;
  const std::string path = study::key_of(c, p);
  const ConfigKey* key = find_key(table_path_of(path));
  Bounds b = key->bounds;
  if (sweepable_key(path)->zero_is_none && b.lo <= 0.0) b = {0.0, b.hi, true, b.hi_open};  // 0 means none
  return b;
}

template <SeaParam P>
KeyAccess fixed_access() {
  return {[](const StudyConfig& c, int k) -> ConfigValue {
            for (const study::FixedValue& f : c.rounds[k].fixed)
              if (f.param == P) return to_value(f.value);
            return std::monostate{};
          },
          [](StudyConfig& c, int k, const ConfigValue& v) {
            realign_fixed(c.rounds[k]);
            for (study::FixedValue& f : c.rounds[k].fixed)
              if (f.param == P) from_value(v, f.value);
          }};
}

std::optional<Bounds> criterion_value_bounds(const StudyConfig& c, int k) {
  switch (c.rounds[k].criterion.kind) {
    case study::Criterion::Kind::reduction_min: return in_open(0.0, 1.0);
    case study::Criterion::Kind::rmse: return in_open_closed(0.0, 1.0);
    case study::Criterion::Kind::rmse_of_round: return std::nullopt;
  }
  return std::nullopt;
}

template <study::Axis study::RoundSpec::*A>
void add_axis(std::vector<ConfigKey>& keys, const std::string& name) {
  const std::string p = "rounds[]." + name;
  keys.push_back({.path = p, .type = KeyType::table, .unit = "",
                  .doc = "{ param = \"<parameter>\", min = …, max = …, points = 5 }: a swept parameter",
                  .required = true, .expected = "{param, min, max, points}"});
  keys.push_back({.path = p + ".param", .type = KeyType::string, .unit = "",
                  .doc = "the parameter swept (the two of x and y differ): omega_n_hz, xi, ks, rho, or a swept key's "
                         "path as the config writes it (\"actuator.knee.peak_torque_nm\", \"controller.rate_hz\", "
                         "\"robot.links[1].length_m\"; the list below)",
                  .access = param_access<A>(), .required = true,
                  .expected = "\"omega_n_hz\", \"xi\", \"ks\", \"rho\" or a swept key's path (docs/config.md)",
                  .check_string = check_round_param});
  for (std::string_view end : {"min", "max"}) {
    keys.push_back({.path = p + "." + std::string(end), .type = KeyType::number_or_round, .unit = "the parameter's",
                    .doc = std::string(end == "min" ? "lower" : "upper") +
                           " end: a number (the two literal ends min < max) or an earlier round's requirement",
                    .access = end == "min" ? ref([](StudyConfig& c, int k) -> auto& { return (c.rounds[k].*A).min; })
                                           : ref([](StudyConfig& c, int k) -> auto& { return (c.rounds[k].*A).max; }),
                    .required = true, .expected = "a number or the name of an earlier round",
                    .bounds_at = axis_bounds<A>, .needs = "param"});
  }
  keys.push_back({.path = p + ".points", .type = KeyType::integer, .unit = "", .bounds = in_closed(2.0, 1000.0),
                  .doc = "grid points, uniformly spaced, both ends included; each point is one SEA trial per sample",
                  .access = ref([](StudyConfig& c, int k) -> auto& { return (c.rounds[k].*A).points; })});
}

// ---- Issue 11: the criterion's statistic and reference, the lookup flag, and [frontier]. ----

template <SeaParam P>
KeyAccess reference_access() {
  return {[](const StudyConfig& c, int k) -> ConfigValue {
            const auto& v = c.rounds[k].criterion.reference[static_cast<int>(P)];
            return v ? ConfigValue{*v} : ConfigValue{};
          },
          [](StudyConfig& c, int k, const ConfigValue& v) {
            c.rounds[k].criterion.reference[static_cast<int>(P)] = std::get<double>(v);
          }};
}

void add_criterion_statistic_keys(std::vector<ConfigKey>& keys) {
  keys.push_back({.path = "rounds[].criterion.statistic", .type = KeyType::choice, .unit = "",
                  .choices = {"pooled", "p95", "max"},
                  .doc = "what is bounded at a point: pooled, Eq. 11 over every sample; p95, the 95th percentile of "
                         "the per-sample RMSEs; max, the worst sample (every gait tracked)",
                  .access = ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].criterion.statistic; })});
  keys.push_back({.path = "rounds[].criterion.reference", .type = KeyType::table, .unit = "",
                  .doc = "reduction_min only: { <swept parameter> = value, … }, the point the reduction is measured "
                         "against; an entry not given takes the round's least demanding end; run on its own when "
                         "it is not a grid point",
                  .expected = "a table of swept parameters and values",
                  .default_doc = "the least demanding corner (of round `round` when given)"});
  const auto reference = [&](SeaParam p, KeyAccess access) {
    keys.push_back({.path = "rounds[].criterion.reference." + std::string(round_axis(p).key),
                    .type = KeyType::number, .unit = round_axis(p).unit, .bounds = round_axis(p).bounds,
                    .doc = "the reference's value of this parameter (one the round sweeps)", .access = access});
  };
  reference(SeaParam::omega_n, reference_access<SeaParam::omega_n>());
  reference(SeaParam::xi, reference_access<SeaParam::xi>());
  reference(SeaParam::ks, reference_access<SeaParam::ks>());
  reference(SeaParam::rho, reference_access<SeaParam::rho>());
  keys.push_back({.path = "rounds[].lookup", .type = KeyType::boolean, .unit = "",
                  .doc = "true: the round maps a trade-off (its frontier, e.g. ωn_min against Ks) and sets no final "
                         "requirement; the paper study's round IV is one",
                  .access = ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].lookup; })});
}

void add_frontier_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "frontier.rel_tol", .type = KeyType::number, .unit = "", .bounds = {1e-12, 0.1, false, true},
     .doc = "TOMS 748 stops when a crossing's bracket is this narrow relative to it; each tenfold tightening "
            "costs about one more SEA point (every ok sample) per crossing line",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.frontier.rel_tol; })},
    {.path = "frontier.max_evaluations", .type = KeyType::integer, .unit = "points", .bounds = in_closed(1.0, 200.0),
     .doc = "SEA points per crossing at most; a bracket not narrowed by then is reported as it stands",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.frontier.max_evaluations; })},
    {.path = "frontier.bootstrap_resamples", .type = KeyType::integer, .unit = "resamples",
     .bounds = in_closed(0.0, 100000.0),
     .doc = "B of the percentile bootstrap of every crossing (0: none, no ci95); memory and time grow as B × n",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.frontier.bootstrap_resamples; })},
    {.path = "frontier.bootstrap_seed", .type = KeyType::integer, .unit = "", .bounds = in_closed(0.0, 2147483646.0),
     .doc = "the resampling seed; 0: derived from sampling.seed (the intervals never depend on the thread count)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.frontier.bootstrap_seed; })},
  });
}

}  // namespace

void add_round_keys(std::vector<ConfigKey>& keys) {
  keys.push_back({.path = "rounds", .type = KeyType::table_array, .unit = "", .bounds = in_closed(1.0, 100.0),
                  .doc = "the SEA sweeps, run in order; when given they replace the paper's three",
                  .access = {[](const StudyConfig& c, int) -> ConfigValue {
                               return static_cast<std::int64_t>(c.rounds.size());
                             },
                             [](StudyConfig& c, int, const ConfigValue& v) {
                               c.rounds.assign(static_cast<std::size_t>(std::get<std::int64_t>(v)), {});
                               c.key_params.clear();  // every round sweeps SEA parameters until told otherwise
                             }},
                  .expected = "1 to 100 [[rounds]] tables", .default_doc = "the paper's rounds I, II, III"});
  keys.push_back({.path = "rounds[].name", .type = KeyType::string, .unit = "",
                  .doc = "unique; 1–64 of A-Z a-z 0-9 _ - (it names the file round-<name>.csv)",
                  .access = ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].name; }), .required = true,
                  .expected = "a round name of 1 to 64 characters A-Z, a-z, 0-9, _ or -",
                  .check_string = check_round_name, .default_doc = "required"});
  add_axis<&study::RoundSpec::x>(keys, "x");
  add_axis<&study::RoundSpec::y>(keys, "y");
  keys.push_back({.path = "rounds[].fixed", .type = KeyType::table, .unit = "",
                  .doc = "{ <parameter> = value, … }: exactly the SEA parameters not swept (none in a leg-design round)",
                  .expected = "the SEA parameters not swept, with values", .default_doc = "required unless a leg-design round"});
  const auto fixed = [&](SeaParam p, KeyAccess access) {
    keys.push_back({.path = "rounds[].fixed." + std::string(round_axis(p).key), .type = KeyType::number_or_round,
                    .unit = round_axis(p).unit, .bounds = round_axis(p).bounds,
                    .doc = "its value when not swept: a number or an earlier round's requirement", .access = access,
                    .expected = "a number or the name of an earlier round"});
  };
  fixed(SeaParam::omega_n, fixed_access<SeaParam::omega_n>());
  fixed(SeaParam::xi, fixed_access<SeaParam::xi>());
  fixed(SeaParam::ks, fixed_access<SeaParam::ks>());
  fixed(SeaParam::rho, fixed_access<SeaParam::rho>());
  keys.push_back({.path = "rounds[].criterion", .type = KeyType::table, .unit = "",
                  .doc = "how a grid point passes (below)", .default_doc = "{ kind = \"reduction_min\", value = 0.939 }"});
  keys.push_back({.path = "rounds[].criterion.kind", .type = KeyType::choice, .unit = "",
                  .choices = {"rmse_m", "reduction_min", "rmse_of_round"}, .doc = "the kind of bound (below)",
                  .access = {ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].criterion.kind; }).get,
                             [](StudyConfig& c, int k, const ConfigValue& v) {
                               from_value(v, c.rounds[k].criterion.kind);
                               if (c.rounds[k].criterion.kind == study::Criterion::Kind::rmse_of_round)
                                 c.rounds[k].criterion.value = 0.0;
                             }},
                  .required = true, .choice_aliases = {{"rmse_max_m", "rmse_m"}}});
  keys.push_back({.path = "rounds[].criterion.value", .type = KeyType::number, .unit = "– or m",
                  .doc = "reduction_min: the fraction in (0, 1); rmse_m: the RMSE in m, up to 1 m (a leg length)",
                  .access = {[](const StudyConfig& c, int k) -> ConfigValue {
                               const auto& cr = c.rounds[k].criterion;
                               if (cr.kind == study::Criterion::Kind::rmse_of_round) return std::monostate{};
                               return cr.value;
                             },
                             ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].criterion.value; }).set},
                  .bounds_at = criterion_value_bounds, .needs = "kind"});
  keys.push_back({.path = "rounds[].criterion.round", .type = KeyType::string, .unit = "",
                  .doc = "an earlier round: reduction_min's reference grid, or rmse_of_round's bound",
                  .access = {[](const StudyConfig& c, int k) -> ConfigValue {
                               const auto& r = c.rounds[k].criterion.round;
                               return r.empty() ? ConfigValue{} : ConfigValue{r};
                             },
                             ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].criterion.round; }).set},
                  .expected = "the name of an earlier round"});
  add_criterion_statistic_keys(keys);
  // Issue 14: leg-design rounds (both axes robot keys) re-run stages 2–3 at every point.
  keys.push_back({.path = "rounds[].repeat", .type = KeyType::string, .unit = "",
                  .doc = "leg-design rounds only: an earlier SEA round run again on every point's leg (with the rounds "
                         "before it), whose bound round-<name>.csv reports per leg",
                  .access = {[](const StudyConfig& c, int k) -> ConfigValue {
                               const auto& r = c.rounds[k].repeat;
                               return r.empty() ? ConfigValue{} : ConfigValue{r};
                             },
                             ref([](StudyConfig& c, int k) -> auto& { return c.rounds[k].repeat; }).set},
                  .expected = "the name of an earlier round", .default_doc = "none"});
  const auto requirement = [&](SeaParam p, KeyAccess access) {
    keys.push_back({.path = "requirements." + std::string(round_axis(p).key), .type = KeyType::choice, .unit = "",
                    .choices = {"higher", "lower"}, .doc = "which way " + std::string(round_axis(p).key) +
                                                           " is harder to build", .access = access});
  };
  requirement(SeaParam::omega_n, ref([](StudyConfig& c, int) -> auto& { return c.demanding[0]; }));
  requirement(SeaParam::xi, ref([](StudyConfig& c, int) -> auto& { return c.demanding[1]; }));
  requirement(SeaParam::ks, ref([](StudyConfig& c, int) -> auto& { return c.demanding[2]; }));
  requirement(SeaParam::rho, ref([](StudyConfig& c, int) -> auto& { return c.demanding[3]; }));
  add_frontier_keys(keys);
  keys.push_back({.path = "output.dir", .type = KeyType::string, .unit = "",
                  .doc = "where `seareq run` writes; `seareq run -o DIR` overrides it",
                  .access = ref([](StudyConfig& c, int) -> auto& { return c.output_dir; }),
                  .expected = "a non-empty path", .check_string = check_dir});
}

}  // namespace detail
}  // namespace seareq::io
