// The checks that involve several keys, run after every key has passed its own (table) check. They see the
// config and which keys were given, so the loader and key-path set() report the same problems.
#include <cmath>
#include <set>

#include "config_detail.hpp"
#include "seareq/core/error.hpp"
#include "seareq/sampling/ihs.hpp"

namespace seareq::io::detail {
namespace {

using study::StudyConfig;

// Both given (or defaulted) and accepted: their relation can be checked.
bool usable(const KeyReport& r, const std::string& path) { return !r.failed(path); }

void check_chain(const StudyConfig& c, const KeyReport& r) {
  for (std::size_t k = 0; k < c.leg.chain.links.size(); ++k) {
    const std::string p = "robot.links[" + std::to_string(k) + "]";
    const leg::Link& link = c.leg.chain.links[k];
    // The chain's plausibility box (leg::make_chain): a COM farther than one link length from its segment.
    const std::string length = format_number(link.length_m);
    if (r.given(p + ".com_offset_m") && usable(r, p + ".com_offset_m") && usable(r, p + ".length_m") &&
        !(link.com_offset_m >= -link.length_m && link.com_offset_m <= 2.0 * link.length_m)) {
      r.error(p + ".com_offset_m", format_number(link.com_offset_m) + " is out of range",
              "a number in [-length_m, 2 length_m] with length_m = " + length);
    }
    if (r.given(p + ".com_lateral_m") && usable(r, p + ".com_lateral_m") && usable(r, p + ".length_m") &&
        !(std::abs(link.com_lateral_m) <= link.length_m)) {
      r.error(p + ".com_lateral_m", format_number(link.com_lateral_m) + " is out of range",
              "a number in [-length_m, length_m] with length_m = " + length);
    }
  }
}

// Second posture rule (issue 14): its ratio means nothing to the pantograph. A two-segment leg has no
// redundancy, so no posture rule (robot.knee and robot.min_fold_deg still apply: its knee branch and fold margin).
void check_posture(const StudyConfig& c, const KeyReport& r) {
  if (c.leg.chain.links.size() == 2) {
    for (const char* key : {"robot.posture", "robot.ankle_knee_ratio"}) {
      if (r.given(key)) {
        r.error(key, "given for a two-segment leg", "no posture rule with two links (a two-segment leg has no "
                                                    "redundancy; robot.knee picks its knee branch)");
      }
    }
    return;
  }
  if (r.given("robot.ankle_knee_ratio") && !std::holds_alternative<leg::CoupledAnkle>(c.leg.posture))
    r.error("robot.ankle_knee_ratio", "not used by posture = \"pantograph\"", "posture = \"coupled\", or no ratio");
}

void check_numbers(const StudyConfig& c, const KeyReport& r) {
  const auto& s = c.shooting;
  if (usable(r, "shooting.k_dimless_min") && usable(r, "shooting.k_dimless_max") &&
      !(s.k_dimless_min < s.k_dimless_max)) {
    r.error("shooting.k_dimless_min",
            "min " + format_number(s.k_dimless_min) + " is not below k_dimless_max = " + format_number(s.k_dimless_max),
            "k_dimless_min < k_dimless_max");
  }
  const std::pair<const char*, const ode::Tolerances*> stages[] = {
      {"shooting.integration", &s.stance.tolerances}, {"integration", &c.leg.tolerances},
      {"sea.integration", &c.leg.sea_tolerances}};
  for (const auto& [p, tol] : stages) {
    const std::string initial = std::string(p) + ".initial_step_s", max = std::string(p) + ".max_step_s";
    if (usable(r, initial) && usable(r, max) && tol->initial_step_s > tol->max_step_s) {
      r.error(initial, format_number(tol->initial_step_s) + " exceeds max_step_s = " + format_number(tol->max_step_s),
              "initial_step_s <= max_step_s");
    }
  }
  const int ihs_max = sampling::ihs_max_n(c.box.dims());
  if (usable(r, "sampling.method") && usable(r, "sampling.n") && c.sampling.method == sampling::SamplingMethod::ihs &&
      c.sampling.n > ihs_max) {
    r.error("sampling.n", std::to_string(c.sampling.n) + " is too large for IHS",
            "at most " + std::to_string(ihs_max) + " with method = \"ihs\" (or method = \"lhs\" or \"sobol\")");
  } else if (usable(r, "sampling.method") && usable(r, "sampling.n") && usable(r, "sampling.duplication") &&
             c.sampling.method == sampling::SamplingMethod::ihs &&
             c.sampling.duplication > sampling::ihs_max_duplication(c.box.dims(), c.sampling.n)) {
    // IHS's time grows as duplication · n² · dims (sampling/ihs.hpp): refused here rather than when the draw starts.
    r.error("sampling.duplication",
            std::to_string(c.sampling.duplication) + " is too large for IHS with n = " + std::to_string(c.sampling.n),
            "at most " + std::to_string(sampling::ihs_max_duplication(c.box.dims(), c.sampling.n)) +
                " (duplication * n^2 * dims <= 2e9), a smaller n, or method = \"lhs\" or \"sobol\"");
  }
}

// The names of the rounds seen so far, and of all rounds, for the references.
struct RoundNames {
  std::set<std::string> earlier, all;
};

void check_source(const study::ValueSource& v, const std::string& path, const std::string& current,
                  const RoundNames& names, const KeyReport& r) {
  if (v.from_round.empty() || names.earlier.contains(v.from_round)) return;
  r.error(path,
          v.from_round == current           ? "round " + in_quotes(v.from_round) + " refers to itself"
          : names.all.contains(v.from_round) ? "round " + in_quotes(v.from_round) + " comes later"
                                             : "no round is named " + in_quotes(v.from_round),
          "a number or the name of an earlier round");
}

bool is_design_key(const StudyConfig& c, study::RoundParam p) {
  return !p.is_sea() && c.key_params[static_cast<std::size_t>(p.index - 4)].robot;
}

// A swept key must name a value the config runs with: an actuator table the config gives, whose model takes
// the key, or an existing link.
void check_key_axis(const StudyConfig& c, const study::RoundSpec& round, study::RoundParam param,
                    const std::string& path, const KeyReport& r) {
  (void)round;
  const std::string key = study::key_of(c, param);
  const auto [table, index] = normalize(key);
  if (key.rfind("actuator.", 0) == 0) {
    const std::string model = key.substr(0, key.rfind('.')) + ".model";
    const ConfigKey* m = find_key(model);
    if (m == nullptr || std::holds_alternative<std::monostate>(m->access.get(c, -1))) {
      r.error(path, in_quotes(key) + ": the config has no [" + key.substr(0, key.rfind('.')) + "] table",
              "a key of an actuator table the config gives ([actuator.all] stands for ankle and knee)");
      return;
    }
    const ConfigKey* k = find_key(table);
    if (k->bounds_at != nullptr && !k->bounds_at(c, -1))
      r.error(path, in_quotes(key) + ": not a key of that table's model", "a key its model takes (docs/config.md)");
  }
  if (key.rfind("robot.links[", 0) == 0 && (index < 0 || static_cast<std::size_t>(index) >= c.leg.chain.links.size()))
    r.error(path, in_quotes(key) + ": no such link",
            "a link index below " + std::to_string(c.leg.chain.links.size()));
  // Its setter edits the coupled rule, which a pantograph and a two-segment leg (no posture rule) do not have.
  if (key == "robot.ankle_knee_ratio" &&
      (c.leg.chain.links.size() != 3 || !std::holds_alternative<leg::CoupledAnkle>(c.leg.posture)))
    r.error(path, in_quotes(key) + ": the leg has no coupled posture rule",
            "posture = \"coupled\" on a three-link leg");
}

void check_round(const StudyConfig& c, const study::RoundSpec& round, const std::string& p, const RoundNames& names,
                 const KeyReport& r) {
  if (r.given(p + ".name") && usable(r, p + ".name") && names.earlier.contains(round.name))
    r.error(p + ".name", "a second round named " + in_quotes(round.name), "a name no other round has");

  const bool x_ok = r.given(p + ".x.param") && usable(r, p + ".x.param");
  const bool y_ok = r.given(p + ".y.param") && usable(r, p + ".y.param");
  if (x_ok && y_ok && round.x.param == round.y.param)
    r.error(p + ".y.param", "parameter swept twice", "two different parameters");
  const bool params_ok = x_ok && y_ok && round.x.param != round.y.param;

  for (auto [name, axis, ok] : {std::tuple{"x", &round.x, x_ok}, std::tuple{"y", &round.y, y_ok}}) {
    if (!ok) continue;
    const std::string ap = p + "." + name;
    const bool min_ok = r.given(ap + ".min") && usable(r, ap + ".min");
    const bool max_ok = r.given(ap + ".max") && usable(r, ap + ".max");
    if (min_ok) check_source(axis->min, ap + ".min", round.name, names, r);
    if (max_ok) check_source(axis->max, ap + ".max", round.name, names, r);
    if (min_ok && max_ok && axis->min.from_round.empty() && axis->max.from_round.empty() &&
        !(axis->min.value < axis->max.value)) {
      r.error(ap + ".min", "min " + format_number(axis->min.value) + " is not below max " + format_number(axis->max.value),
              "min < max (a sweep needs two distinct ends)");
    }
  }

  for (auto [name, axis, ok] : {std::tuple{"x", &round.x, x_ok}, std::tuple{"y", &round.y, y_ok}})
    if (ok && !axis->param.is_sea()) check_key_axis(c, round, axis->param, p + "." + name + ".param", r);
  if (x_ok && y_ok && is_design_key(c, round.x.param) != is_design_key(c, round.y.param))
    r.error(p + ".y.param", "a robot key swept with a SEA parameter or actuator key",
            "two robot keys (a leg-design round) or none");

  const bool design = params_ok && is_design_key(c, round.x.param);
  if (params_ok && !design && !r.given(p + ".fixed"))
    r.error(p + ".fixed", "missing", "the SEA parameters not swept, with values");
  if (design && r.given(p + ".fixed"))
    r.error(p + ".fixed", "given in a leg-design round", "no fixed values (the SEA rounds it repeats have theirs)");
  if (!design && r.given(p + ".repeat"))
    r.error(p + ".repeat", "given in a round that sweeps no robot key", "repeat only in a leg-design round");
  if (design && r.given(p + ".repeat") && usable(r, p + ".repeat") && !names.earlier.contains(round.repeat))
    r.error(p + ".repeat", "no earlier round is named " + in_quotes(round.repeat), "the name of an earlier SEA round");
  if (!design && r.given(p + ".fixed")) {
    std::set<study::RoundParam> swept;
    if (x_ok) swept.insert(round.x.param);
    if (y_ok) swept.insert(round.y.param);
    const int sea_swept = static_cast<int>(x_ok && round.x.param.is_sea()) + static_cast<int>(y_ok && round.y.param.is_sea());
    int count = 0;
    for (study::SeaParam param : study::kSeaParams) {
      const std::string fp = p + ".fixed." + std::string(round_axis(param).key);
      if (!r.given(fp)) continue;
      if (swept.contains(param)) {
        r.error(fp, "the parameter is also swept", "the two parameters not swept");
        continue;
      }
      ++count;
      if (!usable(r, fp)) continue;
      for (const study::FixedValue& f : round.fixed)
        if (f.param == param) check_source(f.value, fp, round.name, names, r);
    }
    if (params_ok && count != 4 - sea_swept)
      r.error(p + ".fixed", std::to_string(count) + " fixed parameters",
              "exactly the " + std::to_string(4 - sea_swept) + " SEA parameters not swept");
  }

  const std::string cp = p + ".criterion";
  if (!r.given(cp) || !r.given(cp + ".kind") || !usable(r, cp + ".kind")) return;
  using Kind = study::Criterion::Kind;
  const study::Criterion& cr = round.criterion;
  if (cr.kind == Kind::rmse && !r.given(cp + ".value"))
    r.error(cp + ".value", "missing", "the largest RMSE allowed, m > 0");
  if (cr.kind == Kind::rmse_of_round && r.given(cp + ".value"))
    r.error(cp + ".value", "not used by rmse_of_round", "no value (the round's RMSE is the bound)");
  for (study::SeaParam param : study::kSeaParams) {
    const std::string rp = cp + ".reference." + std::string(round_axis(param).key);
    if (!r.given(rp) || !usable(r, rp)) continue;
    if (cr.kind != Kind::reduction_min)
      r.error(rp, "a reference with kind = \"" + std::string(study::to_string(cr.kind)) + "\"",
              "a reference only with kind = \"reduction_min\"");
    else if (x_ok && y_ok && round.x.param != param && round.y.param != param)
      r.error(rp, "the parameter is not swept by this round",
              "a swept parameter (" + study::key_of(c, round.x.param) + " or " + study::key_of(c, round.y.param) + ")");
  }
  if (r.given(cp + ".round")) {
    if (!usable(r, cp + ".round")) return;
    if (cr.kind == Kind::rmse) {
      r.error(cp + ".round", "not used by rmse_m", "no round");
    } else if (!names.earlier.contains(cr.round)) {
      r.error(cp + ".round",
              names.all.contains(cr.round) ? "round " + in_quotes(cr.round) + " comes later"
                                           : "no round is named " + in_quotes(cr.round),
              "the name of an earlier round");
    }
  } else if (cr.kind == Kind::rmse_of_round) {
    r.error(cp + ".round", "missing", "the name of an earlier round");
  }
}

}  // namespace

void check_across_keys(const StudyConfig& c, const KeyReport& r) {
  check_chain(c, r);
  check_posture(c, r);
  check_numbers(c, r);
  check_actuators(c, r);
  RoundNames names;
  for (const study::RoundSpec& round : c.rounds)
    if (!round.name.empty()) names.all.insert(round.name);
  for (std::size_t k = 0; k < c.rounds.size(); ++k) {
    check_round(c, c.rounds[k], "rounds[" + std::to_string(k) + "]", names, r);
    if (!c.rounds[k].name.empty()) names.earlier.insert(c.rounds[k].name);
  }
}

}  // namespace seareq::io::detail
