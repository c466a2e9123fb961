#include "seareq/study/config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "seareq/core/error.hpp"
#include "seareq/study/actuators.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::study {

std::string_view key_of(SeaParam p) {
  switch (p) {
    case SeaParam::omega_n: return "omega_n_hz";
    case SeaParam::xi: return "xi";
    case SeaParam::ks: return "ks";
    case SeaParam::rho: return "rho";
  }
  return "?";
}

std::optional<SeaParam> parse_sea_param(std::string_view key) {
  for (SeaParam p : kSeaParams)
    if (key_of(p) == key) return p;
  return std::nullopt;
}

std::string key_of(const StudyConfig& config, RoundParam p) {
  if (p.is_sea()) return std::string(key_of(p.sea()));
  return config.key_params.at(static_cast<std::size_t>(p.index - 4)).path;
}

std::string unit_of(const StudyConfig& config, RoundParam p) {
  if (!p.is_sea()) return config.key_params.at(static_cast<std::size_t>(p.index - 4)).unit;
  switch (p.sea()) {
    case SeaParam::omega_n: return "Hz";
    case SeaParam::xi: return "";
    case SeaParam::ks: return "N·m/rad";
    case SeaParam::rho: return "1/s";
  }
  return "";
}

PointValues point_values(const StudyConfig& config, const std::array<double, 4>& sea) {
  PointValues v{};
  std::copy(sea.begin(), sea.end(), v.begin());
  for (std::size_t k = 0; k < config.key_params.size(); ++k) v[4 + k] = config.key_params[k].get(config);
  return v;
}

bool is_design_round(const StudyConfig& config, const RoundSpec& round) {
  for (const Axis* a : {&round.x, &round.y})
    if (!a->param.is_sea() && config.key_params.at(static_cast<std::size_t>(a->param.index - 4)).robot) return true;
  return false;
}

std::string_view to_string(Criterion::Kind kind) {
  switch (kind) {
    case Criterion::Kind::rmse: return "rmse_m";
    case Criterion::Kind::reduction_min: return "reduction_min";
    case Criterion::Kind::rmse_of_round: return "rmse_of_round";
  }
  return "?";
}

std::string_view to_string(Statistic s) {
  switch (s) {
    case Statistic::pooled: return "pooled";
    case Statistic::p95: return "p95";
    case Statistic::max: return "max";
  }
  return "?";
}

std::string_view to_string(Demanding d) { return d == Demanding::higher ? "higher" : "lower"; }

StudyConfig paper_study() {
  StudyConfig c;
  const auto literal = [](double v) { return ValueSource{v, ""}; };
  const auto from = [](const char* round) { return ValueSource{0.0, round}; };
  const auto criterion = [](Criterion::Kind kind, double value, const char* round) {
    Criterion made;
    made.kind = kind;
    made.value = value;
    made.round = round;
    return made;
  };
  const Criterion paper_reduction = criterion(Criterion::Kind::reduction_min, 0.939, "");
  // Round I (Table 3): ωn ∈ 2π·[10, 60] rad/s × ξ ∈ [0.3, 1.0], Ks = 100 N·m/rad, ρ = 5 1/s [choice, docs/method.md §5].
  c.rounds.push_back({"I",
                      {SeaParam::omega_n, literal(10.0), literal(60.0), 5},
                      {SeaParam::xi, literal(0.3), literal(1.0), 5},
                      {FixedValue{SeaParam::ks, literal(100.0)}, FixedValue{SeaParam::rho, literal(5.0)}},
                      paper_reduction,
                      /*lookup=*/false, /*repeat=*/""});
  // Round II (Table 4): narrowed to [ωn*, 60 Hz] × [ξ*, 1.0], against round I's 10 Hz reference.
  c.rounds.push_back({"II",
                      {SeaParam::omega_n, from("I"), literal(60.0), 5},
                      {SeaParam::xi, from("I"), literal(1.0), 5},
                      {FixedValue{SeaParam::ks, literal(100.0)}, FixedValue{SeaParam::rho, literal(5.0)}},
                      criterion(Criterion::Kind::reduction_min, 0.939, "I"),
                      /*lookup=*/false, /*repeat=*/""});
  // Round III (Table 5): Ks ∈ [10, 500] N·m/rad × ρ ∈ [1, 10] 1/s at (ωn*, ξ*), no worse than round II's choice.
  c.rounds.push_back({"III",
                      {SeaParam::ks, literal(10.0), literal(500.0), 5},
                      {SeaParam::rho, literal(1.0), literal(10.0), 5},
                      {FixedValue{SeaParam::omega_n, from("II")}, FixedValue{SeaParam::xi, from("II")}},
                      criterion(Criterion::Kind::rmse_of_round, 0.0, "II"),
                      /*lookup=*/false, /*repeat=*/""});
  // Round IV (beyond the paper, a lookup): ωn × Ks at the required ξ and ρ, against round II's threshold, so
  // that its frontier gives the ωn a spring stiffness needs; the ranges hold the frontier inside.
  c.rounds.push_back({"IV",
                      {SeaParam::omega_n, literal(10.0), literal(150.0), 5},
                      {SeaParam::ks, literal(10.0), literal(500.0), 5},
                      {FixedValue{SeaParam::rho, from("III")}, FixedValue{SeaParam::xi, from("II")}},
                      criterion(Criterion::Kind::rmse_of_round, 0.0, "II"),
                      /*lookup=*/true, /*repeat=*/""});
  return c;
}

namespace {

// A round sweeping actuator or controller keys sets them at every grid point; each value within its key's range,
// their combination can still make actuators that do not validate (gear_ratio 1e-300 with rotor_inertia_kg_m2
// 1e-300: Jm = N² Jr underflows to 0; a sensor swept while the controller or torque loop is continuous). Found
// here, at load, naming the round's axis, rather than when the study reaches the point (naming a key of the model
// at no location, after the stages before it have run).
//
// Values an earlier round gives are not known at load. What the actuators check across keys is whether a key is
// in use at all (a sensor needs a rate, a torque–speed line a peak, a limited continuous loop a filter), and
// every point of an axis but possibly its least end uses its key, so such a round is checked at stand-ins: a SEA
// parameter from an earlier round at the paper's point (35 Hz, 0.65, 100 N·m/rad, 5 1/s, always valid), a key
// axis with one end from an earlier round at its literal end, one with both ends from earlier rounds at the
// literal end of the earlier round's axis over the same key (the round that gives them; none: checked when it runs).
constexpr std::array<double, 4> kStandInSea{35.0, 0.65, 100.0, 5.0};

std::vector<double> checked_values(const StudyConfig& config, const Axis& a, int depth = 0) {
  if (a.min.from_round.empty() && a.max.from_round.empty()) return axis_values(a);
  if (a.param.is_sea()) return {kStandInSea[static_cast<std::size_t>(a.param.index)]};
  if (a.max.from_round.empty()) return {a.max.value};
  if (a.min.from_round.empty()) return {a.min.value};
  if (depth < static_cast<int>(config.rounds.size()))  // rounds refer only to earlier ones; the bound is a guard
    for (const RoundSpec& earlier : config.rounds)
      if (earlier.name == a.max.from_round)
        for (const Axis* e : {&earlier.x, &earlier.y})
          if (e->param == a.param) {
            const std::vector<double> values = checked_values(config, *e, depth + 1);
            if (!values.empty()) return {values.back()};
          }
  return {};
}

void check_actuators_on_grid(const StudyConfig& config, const RoundSpec& round, const std::string& key) {
  if (round.x.param.is_sea() && round.y.param.is_sea()) return;
  if (is_design_round(config, round)) return;
  PointValues v = point_values(config, {});
  bool stand_ins = false;
  for (const FixedValue& f : round.fixed) {
    const auto i = static_cast<std::size_t>(f.param);
    v[i] = f.value.from_round.empty() ? f.value.value : kStandInSea[i];
    stand_ins = stand_ins || !f.value.from_round.empty();
  }
  for (const Axis* a : {&round.x, &round.y})
    stand_ins = stand_ins || !a->min.from_round.empty() || !a->max.from_round.empty();
  const std::vector<double> xs = checked_values(config, round.x), ys = checked_values(config, round.y);
  for (double x : xs) {
    for (double y : ys) {
      v[static_cast<std::size_t>(round.x.param.index)] = x;
      v[static_cast<std::size_t>(round.y.param.index)] = y;
      try {
        actuators_at_point(config, v);
      } catch (const InputError& e) {
        std::string why = e.what();  // "<key>: <value> is not allowed; expected <allowed>", inside this message
        if (const auto at = why.find("; expected "); at != std::string::npos) why.replace(at, 11, ", which must be ");
        const Axis& swept = round.x.param.is_sea() ? round.y : round.x;
        throw InputError(key + "." + (&swept == &round.x ? "x" : "y"),
                         key_of(config, round.x.param) + " = " + format_number(x) + ", " +
                             key_of(config, round.y.param) + " = " + format_number(y) +
                             (stand_ins ? " (a value an earlier round gives is not known at load: a stand-in took its place)" : ""),
                         "a grid whose every point gives actuators that validate; there, " + why);
      }
    }
  }
}

}  // namespace

void validate_rounds(const StudyConfig& config) {
  const FrontierOptions& options = config.frontier;
  if (!(options.rel_tol >= 1e-12 && options.rel_tol < 0.1))
    throw InputError("frontier.rel_tol", format_number(options.rel_tol), "a relative tolerance in [1e-12, 0.1)");
  if (options.max_evaluations < 1)
    throw InputError("frontier.max_evaluations", std::to_string(options.max_evaluations), "an integer >= 1");
  if (options.bootstrap_resamples < 0 || options.bootstrap_resamples > 100000)
    throw InputError("frontier.bootstrap_resamples", std::to_string(options.bootstrap_resamples),
                     "an integer in [0, 100000] (0: no bootstrap)");
  if (options.bootstrap_seed < 0)
    throw InputError("frontier.bootstrap_seed", std::to_string(options.bootstrap_seed), "an integer >= 0 (0: derived)");
  std::set<std::string> earlier;
  for (std::size_t r = 0; r < config.rounds.size(); ++r) {
    const RoundSpec& round = config.rounds[r];
    const std::string key = "rounds[" + std::to_string(r) + "]";
    if (round.name.empty()) throw InputError(key + ".name", "\"\"", "a non-empty round name");
    if (earlier.contains(round.name)) throw InputError(key + ".name", round.name, "a name no other round has");
    for (const Axis* a : {&round.x, &round.y}) {
      if (a->param.index < 0 || a->param.index >= param_count(config))
        throw InputError(key + "." + (a == &round.x ? "x" : "y") + ".param", std::to_string(a->param.index),
                         "a SEA parameter or a key of config.key_params");
    }
    if (round.x.param == round.y.param)
      throw InputError(key + ".y.param", key_of(config, round.y.param), "a parameter other than x's");
    // Every SEA parameter is swept or fixed, once.
    std::set<RoundParam> seen{round.x.param, round.y.param};
    std::size_t sea_swept = round.x.param.is_sea() + round.y.param.is_sea();
    for (const FixedValue& f : round.fixed) seen.insert(f.param);
    const bool design = is_design_round(config, round);
    if (!round.repeat.empty()) {
      const auto earlier_round = std::find_if(config.rounds.begin(), config.rounds.begin() + static_cast<long>(r),
                                              [&](const RoundSpec& e) { return e.name == round.repeat; });
      if (!design || earlier_round == config.rounds.begin() + static_cast<long>(r) ||
          is_design_round(config, *earlier_round))
        throw InputError(key + ".repeat", round.repeat, "in a leg-design round, an earlier round that is not one");
    }
    if (!design && (seen.size() != 2 + round.fixed.size() || sea_swept + round.fixed.size() != 4))
      throw InputError(key + ".fixed", round.name, "the SEA parameters not swept, each once");
    auto check_source = [&](const ValueSource& s, const std::string& what) {
      if (!s.from_round.empty() && !earlier.contains(s.from_round))
        throw InputError(key + "." + what, s.from_round, "the name of an earlier round");
    };
    for (auto [name, axis] : {std::pair{"x", &round.x}, std::pair{"y", &round.y}}) {
      if (axis->points < 2) throw InputError(key + "." + name + ".points", std::to_string(axis->points), "at least 2");
      check_source(axis->min, std::string(name) + ".min");
      check_source(axis->max, std::string(name) + ".max");
    }
    for (const FixedValue& f : round.fixed) check_source(f.value, "fixed." + std::string(key_of(f.param)));
    if (round.criterion.kind != Criterion::Kind::rmse && !round.criterion.round.empty()) {
      if (!earlier.contains(round.criterion.round))
        throw InputError(key + ".criterion.round", round.criterion.round, "the name of an earlier round");
    }
    if (round.criterion.kind == Criterion::Kind::rmse_of_round) {
      if (!earlier.contains(round.criterion.round))
        throw InputError(key + ".criterion.round", round.criterion.round, "the name of an earlier round");
    }
    for (SeaParam p : kSeaParams) {
      const auto& v = round.criterion.reference[static_cast<int>(p)];
      if (!v) continue;
      if (round.criterion.kind != Criterion::Kind::reduction_min)
        throw InputError(key + ".criterion.reference", std::string(key_of(p)), "a reference only with reduction_min");
      if (RoundParam(p) != round.x.param && RoundParam(p) != round.y.param)
        throw InputError(key + ".criterion.reference." + std::string(key_of(p)), format_number(*v),
                         "a value of a swept parameter (" + key_of(config, round.x.param) + " or " +
                             key_of(config, round.y.param) + ")");
      if (!std::isfinite(*v) || *v < 0.0 || (p == SeaParam::omega_n && *v <= 0.0) || (p == SeaParam::xi && *v <= 0.0))
        throw InputError(key + ".criterion.reference." + std::string(key_of(p)), format_number(*v),
                         "a valid SEA parameter value");
    }
    check_actuators_on_grid(config, round, key);
    earlier.insert(round.name);
  }
}

}  // namespace seareq::study
