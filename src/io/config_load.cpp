#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"
#include "seareq/sampling/ihs.hpp"

namespace seareq::io {
namespace {

using study::SeaParam;

// A range check: the test and the "expected ..." text shown when it fails.
struct Allowed {
  std::function<bool(double)> ok;
  std::string text;
};
Allowed positive() { return {[](double v) { return v > 0.0; }, "a finite number > 0"}; }
Allowed non_negative() { return {[](double v) { return v >= 0.0; }, "a finite number >= 0"}; }
Allowed any_number() { return {[](double) { return true; }, "a finite number"}; }
Allowed open_interval(double lo, double hi) {
  return {[lo, hi](double v) { return v > lo && v < hi; },
          "a number in (" + format_number(lo) + ", " + format_number(hi) + ")"};
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date/time";
  }
}

std::string in_quotes(std::string_view s) { return std::string("\"").append(s).append("\""); }

std::string join_names(const std::vector<std::string_view>& names) {
  std::string out;
  std::size_t k = 0;
  for (std::string_view n : names) {
    if (k > 0) out += (k + 1 == names.size()) ? " or " : ", ";
    out += in_quotes(n);
    ++k;
  }
  return out;
}

std::string dotted(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix).append(".").append(key);
}

// Collects every problem of one file with its position, so the user sees them all at once.
class Loader {
 public:
  explicit Loader(std::string source) : source_(std::move(source)) {}

  void error(const toml::source_region& where, const std::string& key, const std::string& what,
             const std::string& expected) {
    const auto line = where.begin.line == 0 ? 1u : where.begin.line;
    const auto column = where.begin.column == 0 ? 1u : where.begin.column;
    errors_.push_back(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": key '" + key +
                      "': " + what + "; expected " + expected);
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // Reports every key of `table` not in `allowed`.
  void check_keys(const toml::table& table, const std::string& prefix, const std::vector<std::string_view>& allowed) {
    for (auto&& [key, node] : table) {
      bool known = false;
      for (std::string_view a : allowed) known = known || key.str() == a;
      if (known) continue;
      std::string list;
      for (std::string_view a : allowed) list.append(list.empty() ? "" : ", ").append(a);
      error(key.source(), dotted(prefix, key.str()), "unknown key", "one of " + list);
    }
  }

  // A sub-table; nullptr when absent or (reported) not a table.
  const toml::table* table(const toml::table& parent, const std::string& prefix, std::string_view key) {
    const toml::node* node = parent.get(key);
    if (node == nullptr) return nullptr;
    if (const toml::table* t = node->as_table()) return t;
    error(node->source(), dotted(prefix, key), type_name(*node) + " is not a table", "a table");
    return nullptr;
  }

  // Checks a number node; returns false (after reporting) when it is not a finite number within `allowed`.
  bool number_of(const toml::node& node, const std::string& key, const Allowed& allowed, double& out) {
    if (!node.is_number()) {
      error(node.source(), key, type_name(node) + " is not a number", allowed.text);
      return false;
    }
    const double v = node.value<double>().value_or(0.0);
    if (!std::isfinite(v) || !allowed.ok(v)) {
      error(node.source(), key, format_number(v) + " is out of range", allowed.text);
      return false;
    }
    out = v;
    return true;
  }

  double number(const toml::table& t, const std::string& prefix, std::string_view key, double fallback,
                const Allowed& allowed) {
    const toml::node* node = t.get(key);
    double v = fallback;
    if (node != nullptr) number_of(*node, dotted(prefix, key), allowed, v);
    return v;
  }

  long long integer(const toml::table& t, const std::string& prefix, std::string_view key, long long fallback,
                    long long lo, long long hi = std::numeric_limits<int>::max()) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return fallback;
    const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node->is_integer()) {
      error(node->source(), dotted(prefix, key), type_name(*node) + " is not an integer", expected);
      return fallback;
    }
    const long long v = node->value<long long>().value_or(0);
    if (v < lo || v > hi) {
      error(node->source(), dotted(prefix, key), std::to_string(v) + " is out of range", expected);
      return fallback;
    }
    return v;
  }

  bool boolean(const toml::table& t, const std::string& prefix, std::string_view key, bool fallback) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return fallback;
    if (!node->is_boolean()) {
      error(node->source(), dotted(prefix, key), type_name(*node) + " is not a boolean", "true or false");
      return fallback;
    }
    return node->value<bool>().value_or(fallback);
  }

  // A string key; nullopt when absent or (reported) not a string.
  std::optional<std::string> string(const toml::table& t, const std::string& prefix, std::string_view key,
                                    const std::string& expected) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_string()) {
      error(node->source(), dotted(prefix, key), type_name(*node) + " is not a string", expected);
      return std::nullopt;
    }
    return node->value<std::string>();
  }

  // A string naming one of `names` (index into it), fallback when absent or wrong.
  int choice(const toml::table& t, const std::string& prefix, std::string_view key, int fallback,
             const std::vector<std::string_view>& names) {
    const std::string expected = join_names(names);
    const auto s = string(t, prefix, key, expected);
    if (!s) return fallback;
    int k = 0;
    for (std::string_view n : names) {
      if (*s == n) return k;
      ++k;
    }
    error(t.get(key)->source(), dotted(prefix, key), "unknown value " + in_quotes(*s), expected);
    return fallback;
  }

  // [min, max] with min < max, both within `allowed`.
  void range(const toml::table& t, const std::string& prefix, std::string_view key, double& lo, double& hi,
             const Allowed& allowed) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return;
    const std::string k = dotted(prefix, key);
    const std::string expected = "[min, max] with min < max, each " + allowed.text;
    const toml::array* a = node->as_array();
    if (a == nullptr || a->size() != 2) {
      error(node->source(), k, a == nullptr ? type_name(*node) + " is not an array" : "an array of " +
                                   std::to_string(a->size()) + " values", expected);
      return;
    }
    double l = lo, h = hi;
    const bool ok_l = number_of(*a->get(0), k + "[0]", allowed, l);
    const bool ok_h = number_of(*a->get(1), k + "[1]", allowed, h);
    if (!ok_l || !ok_h) return;
    if (!(l < h)) {
      error(node->source(), k, "min " + format_number(l) + " is not below max " + format_number(h), expected);
      return;
    }
    lo = l;
    hi = h;
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

Allowed sea_allowed(SeaParam p) {
  switch (p) {
    case SeaParam::omega_n: return positive();
    case SeaParam::xi: return positive();
    case SeaParam::ks: return non_negative();
    case SeaParam::rho: return non_negative();
  }
  return any_number();
}

const std::vector<std::string_view> kParamNames{"omega_n_hz", "xi", "ks", "rho"};

void load_robot(Loader& L, const toml::table& root, study::StudyConfig& c) {
  const toml::table* t = L.table(root, "", "robot");
  if (t == nullptr) return;
  const std::string p = "robot";
  L.check_keys(*t, p, {"g_m_s2", "body_mass_kg", "mass_model", "posture", "knee", "min_fold_deg", "links"});
  const leg::ChainModel<3>& def = c.leg.chain;
  const double g = L.number(*t, p, "g_m_s2", def.gravity_m_s2, non_negative());
  const double body = L.number(*t, p, "body_mass_kg", def.body_mass_kg, positive());
  c.mass_model = static_cast<leg::MassModel>(
      L.choice(*t, p, "mass_model", static_cast<int>(c.mass_model), {"distal_point", "uniform_rod"}));
  L.choice(*t, p, "posture", 0, {"pantograph"});
  auto pantograph = std::get<leg::Pantograph>(c.leg.posture);
  pantograph.knee = static_cast<leg::KneeBranch>(
      L.choice(*t, p, "knee", static_cast<int>(pantograph.knee), {"forward", "backward"}));
  pantograph.min_fold_rad =
      deg_to_rad(L.number(*t, p, "min_fold_deg", rad_to_deg(pantograph.min_fold_rad), open_interval(0.0, 180.0)));
  c.leg.posture = pantograph;

  // Links default to the paper's 0.25 m, 0.5 kg under this file's mass model.
  std::array<leg::Link, 3> links;
  links.fill(leg::make_link(0.25, 0.5, c.mass_model));
  if (const toml::node* node = t->get("links")) {
    const toml::array* a = node->as_array();
    if (a == nullptr || a->size() != 3 || !a->is_array_of_tables()) {
      L.error(node->source(), "robot.links",
              a == nullptr ? type_name(*node) + " is not an array of tables"
                           : std::to_string(a->size()) + " entries (or not all tables)",
              "exactly 3 [[robot.links]] tables, foot, shin, thigh");
    } else {
      for (std::size_t k = 0; k < 3; ++k) {
        const toml::table& lt = *a->get(k)->as_table();
        const std::string lp = "robot.links[" + std::to_string(k) + "]";
        L.check_keys(lt, lp, {"length_m", "mass_kg", "com_offset_m", "inertia_kg_m2"});
        const double length = L.number(lt, lp, "length_m", 0.25, positive());
        const double mass = L.number(lt, lp, "mass_kg", 0.5, positive());
        leg::Link link = leg::make_link(length, mass, c.mass_model);
        const Allowed on_link{[length](double v) { return v >= 0.0 && v <= length; },
                              "a number in [0, length_m = " + format_number(length) + "]"};
        link.com_offset_m = L.number(lt, lp, "com_offset_m", link.com_offset_m, on_link);
        link.inertia_com_kg_m2 = L.number(lt, lp, "inertia_kg_m2", link.inertia_com_kg_m2, non_negative());
        links[k] = link;
      }
    }
  }
  try {
    c.leg.chain = leg::make_chain<3>(links, body, g);
  } catch (const InputError& e) {
    L.error(t->source(), "robot", e.what(), "a valid chain");
  }
}

void load_tolerances(Loader& L, const toml::table& t, const std::string& p, ode::Tolerances& tol) {
  tol.abs = L.number(t, p, "abs_tol", tol.abs, positive());
  tol.rel = L.number(t, p, "rel_tol", tol.rel, positive());
  tol.initial_step_s = L.number(t, p, "initial_step_s", tol.initial_step_s, positive());
  tol.max_step_s = L.number(t, p, "max_step_s", tol.max_step_s, positive());
  if (tol.initial_step_s > tol.max_step_s) {
    L.error(t.source(), dotted(p, "initial_step_s"),
            format_number(tol.initial_step_s) + " exceeds max_step_s = " + format_number(tol.max_step_s),
            "initial_step_s <= max_step_s");
  }
}

void load_sections(Loader& L, const toml::table& root, study::StudyConfig& c) {
  if (const toml::table* t = L.table(root, "", "controller")) {
    L.check_keys(*t, "controller", {"kp_per_s2", "kd_per_s"});
    c.leg.gains.kp_per_s2 = L.number(*t, "controller", "kp_per_s2", c.leg.gains.kp_per_s2, positive());
    c.leg.gains.kd_per_s = L.number(*t, "controller", "kd_per_s", c.leg.gains.kd_per_s, non_negative());
  }
  if (const toml::table* slip = L.table(root, "", "slip")) {
    L.check_keys(*slip, "slip", {"box"});
    if (const toml::table* t = L.table(*slip, "slip", "box")) {
      const std::string p = "slip.box";
      L.check_keys(*t, p, {"l0_m", "u_m_s", "v_m_s", "theta0_deg"});
      auto& r = c.box.ranges;
      L.range(*t, p, "l0_m", r[0].lo, r[0].hi, positive());
      L.range(*t, p, "u_m_s", r[1].lo, r[1].hi, any_number());
      L.range(*t, p, "v_m_s", r[2].lo, r[2].hi, any_number());
      L.range(*t, p, "theta0_deg", r[3].lo, r[3].hi, open_interval(-90.0, 90.0));
    }
  }
  if (const toml::table* t = L.table(root, "", "sampling")) {
    const std::string p = "sampling";
    L.check_keys(*t, p, {"method", "n", "seed", "duplication", "jitter"});
    auto& s = c.sampling;
    s.method = static_cast<sampling::SamplingMethod>(L.choice(*t, p, "method", static_cast<int>(s.method),
                                                              {"ihs", "lhs", "random"}));
    s.n = static_cast<int>(L.integer(*t, p, "n", s.n, 2, 1000000));
    s.seed = L.integer(*t, p, "seed", s.seed, 1, 2147483646);
    s.duplication = static_cast<int>(L.integer(*t, p, "duplication", s.duplication, 1, 1000));
    s.jitter = L.boolean(*t, p, "jitter", s.jitter);
    if (s.method == sampling::SamplingMethod::ihs && s.n > sampling::ihs_max_n(c.box.dims())) {
      L.error(t->get("n") ? t->get("n")->source() : t->source(), "sampling.n",
              std::to_string(s.n) + " is too large for IHS",
              "at most " + std::to_string(sampling::ihs_max_n(c.box.dims())) +
                  " with method = \"ihs\" (or method = \"lhs\")");
    }
  }
  if (const toml::table* t = L.table(root, "", "shooting")) {
    const std::string p = "shooting";
    L.check_keys(*t, p, {"k_dimless_min", "k_dimless_max", "scan_points", "k_rel_tol", "symmetry_tol", "t_max_s",
                         "collapse_fraction", "integration"});
    auto& s = c.shooting;
    const double lo = L.number(*t, p, "k_dimless_min", s.k_dimless_min, positive());
    const double hi = L.number(*t, p, "k_dimless_max", s.k_dimless_max, positive());
    if (!(lo < hi)) {
      L.error(t->get("k_dimless_min") ? t->get("k_dimless_min")->source() : t->source(), "shooting.k_dimless_min",
              "min " + format_number(lo) + " is not below k_dimless_max = " + format_number(hi),
              "k_dimless_min < k_dimless_max");
    } else {
      s.k_dimless_min = lo;
      s.k_dimless_max = hi;
    }
    s.scan_points = static_cast<int>(L.integer(*t, p, "scan_points", s.scan_points, 2, 100000));
    s.k_rel_tol = L.number(*t, p, "k_rel_tol", s.k_rel_tol, open_interval(0.0, 1.0));
    s.symmetry_tol = L.number(*t, p, "symmetry_tol", s.symmetry_tol, positive());
    s.stance.t_max_s = L.number(*t, p, "t_max_s", s.stance.t_max_s, positive());
    s.stance.collapse_fraction =
        L.number(*t, p, "collapse_fraction", s.stance.collapse_fraction, open_interval(0.0, 1.0));
    if (const toml::table* it = L.table(*t, p, "integration")) {
      L.check_keys(*it, "shooting.integration", {"abs_tol", "rel_tol", "initial_step_s", "max_step_s"});
      load_tolerances(L, *it, "shooting.integration", s.stance.tolerances);
    }
  }
  if (const toml::table* t = L.table(root, "", "integration")) {
    L.check_keys(*t, "integration", {"abs_tol", "rel_tol", "initial_step_s", "max_step_s", "t_max_s"});
    load_tolerances(L, *t, "integration", c.leg.tolerances);
    c.leg.t_max_s = L.number(*t, "integration", "t_max_s", c.leg.t_max_s, positive());
  }
  if (const toml::table* t = L.table(root, "", "sea")) {
    L.check_keys(*t, "sea", {"initial", "rmse_points", "ideal_actuators", "integration"});
    c.sea_initial = static_cast<actuator::SeaInitial>(
        L.choice(*t, "sea", "initial", static_cast<int>(c.sea_initial), {"steady", "unloaded"}));
    c.leg.rmse_points = static_cast<int>(L.integer(*t, "sea", "rmse_points", c.leg.rmse_points, 2, 1000000));
    c.ideal_actuators_in_rounds = L.boolean(*t, "sea", "ideal_actuators", c.ideal_actuators_in_rounds);
    if (const toml::table* it = L.table(*t, "sea", "integration")) {
      L.check_keys(*it, "sea.integration", {"abs_tol", "rel_tol", "initial_step_s", "max_step_s"});
      load_tolerances(L, *it, "sea.integration", c.leg.sea_tolerances);
    }
  }
  if (const toml::table* t = L.table(root, "", "requirements")) {
    L.check_keys(*t, "requirements", kParamNames);
    for (SeaParam param : study::kSeaParams) {
      auto& d = c.demanding[static_cast<int>(param)];
      d = static_cast<study::Demanding>(
          L.choice(*t, "requirements", study::key_of(param), static_cast<int>(d), {"higher", "lower"}));
    }
  }
  if (const toml::table* t = L.table(root, "", "output")) {
    L.check_keys(*t, "output", {"dir"});
    if (auto dir = L.string(*t, "output", "dir", "a non-empty path")) {
      if (dir->empty()) {
        L.error(t->get("dir")->source(), "output.dir", "the path is empty", "a non-empty path");
      } else {
        c.output_dir = *dir;
      }
    }
  }
}

// A literal number or the name of an earlier round.
study::ValueSource value_source(Loader& L, const toml::node& node, const std::string& key, SeaParam param,
                                const std::set<std::string>& earlier, const std::set<std::string>& all,
                                const std::string& current) {
  study::ValueSource v;
  if (node.is_string()) {
    v.from_round = *node.value<std::string>();
    if (!earlier.contains(v.from_round)) {
      L.error(node.source(), key,
              v.from_round == current      ? "round " + in_quotes(v.from_round) + " refers to itself"
              : all.contains(v.from_round) ? "round " + in_quotes(v.from_round) + " comes later"
                                           : "no round is named " + in_quotes(v.from_round),
              "a number or the name of an earlier round");
    }
    return v;
  }
  if (!node.is_number()) {
    L.error(node.source(), key, type_name(node) + " is not a number or a round name",
            sea_allowed(param).text + " or the name of an earlier round");
    return v;
  }
  L.number_of(node, key, sea_allowed(param), v.value);
  return v;
}

std::optional<SeaParam> param_of(Loader& L, const toml::table& t, const std::string& p) {
  const std::string expected = join_names(kParamNames);
  const toml::node* node = t.get("param");
  if (node == nullptr) {
    L.error(t.source(), p + ".param", "missing", expected);
    return std::nullopt;
  }
  const auto s = L.string(t, p, "param", expected);
  if (!s) return std::nullopt;
  const auto param = study::parse_sea_param(*s);
  if (!param) L.error(node->source(), p + ".param", "unknown parameter " + in_quotes(*s), expected);
  return param;
}

void load_rounds(Loader& L, const toml::table& root, study::StudyConfig& c) {
  const toml::node* node = root.get("rounds");
  if (node == nullptr) return;
  const toml::array* a = node->as_array();
  if (a == nullptr || !a->is_array_of_tables() || a->empty()) {
    L.error(node->source(), "rounds", a == nullptr ? type_name(*node) + " is not an array" : "not a list of tables",
            "one or more [[rounds]] tables");
    return;
  }
  std::set<std::string> all;
  for (const toml::node& r : *a) {
    if (const auto* name = r.as_table()->get("name"); name != nullptr && name->is_string())
      all.insert(*name->value<std::string>());
  }
  c.rounds.clear();
  std::set<std::string> earlier;
  for (std::size_t r = 0; r < a->size(); ++r) {
    const toml::table& t = *a->get(r)->as_table();
    const std::string p = "rounds[" + std::to_string(r) + "]";
    L.check_keys(t, p, {"name", "x", "y", "fixed", "criterion"});
    study::RoundSpec round;
    if (auto name = L.string(t, p, "name", "a non-empty round name")) round.name = *name;
    if (t.get("name") == nullptr) L.error(t.source(), p + ".name", "missing", "a non-empty round name");
    else if (round.name.empty()) L.error(t.get("name")->source(), p + ".name", "empty", "a non-empty round name");
    else if (earlier.contains(round.name))
      L.error(t.get("name")->source(), p + ".name", "a second round named " + in_quotes(round.name),
              "a name no other round has");

    std::set<SeaParam> used;
    bool params_ok = true;
    for (auto [axis_key, axis] : {std::pair{"x", &round.x}, std::pair{"y", &round.y}}) {
      const std::string ap = p + "." + axis_key;
      const toml::table* at = L.table(t, p, axis_key);
      if (at == nullptr) {
        if (t.get(axis_key) == nullptr) L.error(t.source(), ap, "missing", "{param, min, max, points}");
        params_ok = false;
        continue;
      }
      L.check_keys(*at, ap, {"param", "min", "max", "points"});
      const auto param = param_of(L, *at, ap);
      if (!param) {
        params_ok = false;
        continue;
      }
      axis->param = *param;
      if (used.contains(*param)) {
        L.error(at->get("param")->source(), ap + ".param", "parameter swept twice", "two different parameters");
        params_ok = false;
      }
      used.insert(*param);
      for (auto [end_key, end] : {std::pair{"min", &axis->min}, std::pair{"max", &axis->max}}) {
        if (const toml::node* e = at->get(end_key)) *end = value_source(L, *e, ap + "." + end_key, *param, earlier, all, round.name);
        else L.error(at->source(), ap + "." + end_key, "missing", "a number or the name of an earlier round");
      }
      if (axis->min.from_round.empty() && axis->max.from_round.empty() && at->get("min") && at->get("max") &&
          !(axis->min.value < axis->max.value)) {
        L.error(at->get("min")->source(), ap + ".min",
                "min " + format_number(axis->min.value) + " is not below max " + format_number(axis->max.value),
                "min < max (a sweep needs two distinct ends)");
      }
      axis->points = static_cast<int>(L.integer(*at, ap, "points", 5, 2, 1000));
    }

    const std::string fp = p + ".fixed";
    const toml::table* ft = L.table(t, p, "fixed");
    if (ft == nullptr) {
      if (t.get("fixed") == nullptr) L.error(t.source(), fp, "missing", "the two parameters not swept, with values");
    } else {
      std::vector<study::FixedValue> fixed;
      for (auto&& [key, value] : *ft) {
        const auto param = study::parse_sea_param(key.str());
        if (!param) {
          L.error(key.source(), dotted(fp, key.str()), "unknown parameter", join_names(kParamNames));
          continue;
        }
        if (used.contains(*param)) {
          L.error(key.source(), dotted(fp, key.str()), "the parameter is also swept", "the two parameters not swept");
          continue;
        }
        fixed.push_back({*param, value_source(L, value, dotted(fp, key.str()), *param, earlier, all, round.name)});
      }
      if (params_ok && fixed.size() != 2 && used.size() == 2) {
        L.error(ft->source(), fp, std::to_string(fixed.size()) + " fixed parameters",
                "exactly the two parameters not swept");
      } else if (fixed.size() == 2) {
        round.fixed = {fixed[0], fixed[1]};
      }
    }

    const std::string cp = p + ".criterion";
    if (const toml::table* ct = L.table(t, p, "criterion")) {
      L.check_keys(*ct, cp, {"kind", "value", "round"});
      auto& cr = round.criterion;
      cr.kind = static_cast<study::Criterion::Kind>(
          L.choice(*ct, cp, "kind", static_cast<int>(cr.kind), {"rmse_max_m", "reduction_min", "rmse_of_round"}));
      if (!ct->get("kind")) L.error(ct->source(), cp + ".kind", "missing", "\"reduction_min\", \"rmse_max_m\" or \"rmse_of_round\"");
      if (cr.kind == study::Criterion::Kind::reduction_min) {
        cr.value = L.number(*ct, cp, "value", cr.value, open_interval(0.0, 1.0));
      } else if (cr.kind == study::Criterion::Kind::rmse_max) {
        if (!ct->get("value")) L.error(ct->source(), cp + ".value", "missing", "the largest RMSE allowed, m > 0");
        cr.value = L.number(*ct, cp, "value", 0.0, positive());
      } else {
        cr.value = 0.0;
        if (const toml::node* v = ct->get("value"))
          L.error(v->source(), cp + ".value", "not used by rmse_of_round", "no value (the round's RMSE is the bound)");
      }
      if (const toml::node* rn = ct->get("round")) {
        if (cr.kind == study::Criterion::Kind::rmse_max) {
          L.error(rn->source(), cp + ".round", "not used by rmse_max_m", "no round");
        } else if (auto name = L.string(*ct, cp, "round", "the name of an earlier round")) {
          cr.round = *name;
          if (!earlier.contains(*name))
            L.error(rn->source(), cp + ".round",
                    all.contains(*name) ? "round " + in_quotes(*name) + " comes later" : "no round is named " + in_quotes(*name),
                    "the name of an earlier round");
        }
      } else if (cr.kind == study::Criterion::Kind::rmse_of_round) {
        L.error(ct->source(), cp + ".round", "missing", "the name of an earlier round");
      }
    }
    earlier.insert(round.name);
    c.rounds.push_back(std::move(round));
  }
}

}  // namespace

study::StudyConfig load_config_text(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": invalid TOML: " + std::string(e.description()));
  }
  Loader L(source);
  study::StudyConfig c = study::paper_study();
  L.check_keys(root, "", {"robot", "controller", "slip", "sampling", "shooting", "integration", "sea", "rounds",
                          "requirements", "output"});
  load_robot(L, root, c);
  load_sections(L, root, c);
  load_rounds(L, root, c);
  if (L.errors().empty()) {
    try {  // what the study checks itself (nothing should remain after the checks above)
      study::validate_rounds(c);
    } catch (const InputError& e) {
      L.error(root.source(), "rounds", e.what(), "a consistent set of rounds");
    }
  }
  if (!L.errors().empty()) {
    std::string message;
    for (const std::string& line : L.errors()) message.append(message.empty() ? "" : "\n").append(line);
    throw InputError(message);
  }
  return c;
}

study::StudyConfig load_config_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ":1:1: cannot read the config file; expected a readable TOML file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_config_text(text.str(), path.string());
}

std::string fnv1a64_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

}  // namespace seareq::io
