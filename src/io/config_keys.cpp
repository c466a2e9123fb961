// The table of config keys: [robot] … [sea]. The [[rounds]], [requirements] and [output] keys and the round
// axes are in config_keys_rounds.cpp; the docs' section prose in config_sections.cpp.
//
// Adding a key
// ------------
// Add one entry below, in the place its key should appear in the file (the loader applies keys in this order,
// the writer writes them in it). Give the path (the section's table path, then the key; "[]" for an element of
// a table array), the type, the unit, the allowed values, a one-line description that also says why the range
// is what it is, and an accessor: `ref([](StudyConfig& c, int) -> auto& { return c.my.field; })` for a
// plain field (double, int, bool, std::string, an enum for a choice), or a pair of get/set functions when
// the value is converted. The default is whatever study::paper_study() holds. E.g.
//
//     {.path = "sampling.bootstrap_n", .type = KeyType::integer, .unit = "resamples",
//      .bounds = in_closed(0, 100000), .doc = "bootstrap resamples of each RMSE (0: none); each costs O(n)",
//      .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.bootstrap_n; })},
//
// A check that involves two keys goes into config_cross.cpp. Then run `seareq config --markdown >
// docs/config.md` (a test compares the checked-in file with it). A choice's names are in the enum's order, so
// adding one is appending its name to `choices`.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "config_detail.hpp"
#include "config_keys.hpp"
#include "seareq/core/units.hpp"

namespace seareq::io::detail {

using study::StudyConfig;

namespace {

// The posture rule's knee branch and fold margin, whichever rule it is.
leg::KneeBranch& knee_of(StudyConfig& c) {
  return std::visit([](auto& r) -> leg::KneeBranch& { return r.knee; }, c.leg.posture);
}
double& min_fold_rad_of(StudyConfig& c) {
  return std::visit([](auto& r) -> double& { return r.min_fold_rad; }, c.leg.posture);
}

// Degrees from radians: a number of degrees that converts back to exactly these radians (so a written config
// reads back to the same double), the shortest decimal one when there is one.
ConfigValue get_min_fold_deg(const StudyConfig& c, int) {
  const double rad = leg::min_fold_rad_of(c.leg.posture);
  for (int digits = 15; digits <= 16; ++digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, rad_to_deg(rad));
    const double deg = std::strtod(buffer, nullptr);
    if (deg_to_rad(deg) == rad) return deg;
  }
  // Not every double of degrees is reached from its radians: look at the neighbours of rad_to_deg(rad).
  double up = rad_to_deg(rad), down = up;
  for (int ulps = 0; ulps < 64; ++ulps) {
    if (deg_to_rad(up) == rad) return up;
    if (deg_to_rad(down) == rad) return down;
    up = std::nextafter(up, 180.0);
    down = std::nextafter(down, 0.0);
  }
  return rad_to_deg(rad);
}
void set_min_fold_deg(StudyConfig& c, int, const ConfigValue& v) {
  min_fold_rad_of(c) = deg_to_rad(std::get<double>(v));
}

// Second posture rule (issue 14): choosing the rule keeps the knee branch and fold margin; the coupled rule's
// ratio starts at 1 (the pantograph's shape) and reads as not set with the pantograph.
void set_posture(StudyConfig& c, int, const ConfigValue& v) {
  const leg::KneeBranch knee = knee_of(c);
  const double fold = min_fold_rad_of(c);
  if (std::get<std::int64_t>(v) == 0) c.leg.posture = leg::Pantograph{knee, fold};
  else if (!std::holds_alternative<leg::CoupledAnkle>(c.leg.posture)) c.leg.posture = leg::CoupledAnkle{knee, fold, 1.0};
}
ConfigValue get_ankle_knee_ratio(const StudyConfig& c, int) {
  if (c.leg.chain.links.size() == 2) return std::monostate{};  // two segments: no posture rule
  if (const auto* r = std::get_if<leg::CoupledAnkle>(&c.leg.posture)) return r->ankle_knee_ratio;
  return std::monostate{};
}
std::optional<Bounds> ratio_bounds(const StudyConfig& c, int) {
  if (!std::holds_alternative<leg::CoupledAnkle>(c.leg.posture)) return std::nullopt;  // config_cross.cpp says so
  return in_closed(-2.0, 2.0);
}

// URDF import (issue 14): the urdf keys are inputs of the loader's import, never written back (the written
// config spells the imported links out), so they read as not set.
ConfigValue no_value(const StudyConfig&, int) { return std::monostate{}; }
std::string check_not_empty(std::string_view s) { return s.empty() ? "an empty string" : ""; }

// Setting the mass model, a link's length or its mass re-derives the links' COM offset and inertia from the
// mass model (com_offset_m and inertia_kg_m2 come after them in the table, so given values win).
void set_mass_model(StudyConfig& c, int, const ConfigValue& v) {
  from_value(v, c.mass_model);
  for (leg::Link& link : c.leg.chain.links) link = leg::make_link(link.length_m, link.mass_kg, c.mass_model);
}
// A new number of links (2 or 3): links beyond the old count start as the paper's (0.25 m, 0.5 kg).
void set_link_count(StudyConfig& c, int, const ConfigValue& v) {
  c.leg.chain.links.resize(static_cast<std::size_t>(std::get<std::int64_t>(v)), leg::make_link(0.25, 0.5, c.mass_model));
}
void set_link_length(StudyConfig& c, int k, const ConfigValue& v) {
  leg::Link& link = c.leg.chain.links[k];
  link = leg::make_link(std::get<double>(v), link.mass_kg, c.mass_model);
}
void set_link_mass(StudyConfig& c, int k, const ConfigValue& v) {
  leg::Link& link = c.leg.chain.links[k];
  link = leg::make_link(link.length_m, std::get<double>(v), c.mass_model);
}

// The three integration tables share their keys; `T` picks the stage's tolerances.
template <class T>
void add_tolerances(std::vector<ConfigKey>& keys, std::string_view table, std::string_view stage) {
  const std::string t(table);
  const std::string abs_doc = "absolute error per step, in state units (" + std::string(stage) +
                              "); above 0.01 the result is meaningless, below 1e-14 steps shrink to round-off and "
                              "a trial never ends (1e-300 ran for minutes in 8 GB)";
  const std::string rel_doc = "relative error per step (" + std::string(stage) + "); bounds as abs_tol";
  keys.push_back({.path = t + ".abs_tol", .type = KeyType::number, .unit = "", .bounds = in_closed(1e-14, 0.01),
                  .doc = abs_doc, .access = ref([](StudyConfig& c, int) -> auto& { return T{}(c).abs; })});
  keys.push_back({.path = t + ".rel_tol", .type = KeyType::number, .unit = "", .bounds = in_closed(1e-14, 0.01),
                  .doc = rel_doc, .access = ref([](StudyConfig& c, int) -> auto& { return T{}(c).rel; })});
  keys.push_back({.path = t + ".initial_step_s", .type = KeyType::number, .unit = "s", .bounds = in_closed(1e-9, 0.1),
                  .doc = "first step tried (the stepper adapts it), at most max_step_s; 1 ns to 0.1 s",
                  .access = ref([](StudyConfig& c, int) -> auto& { return T{}(c).initial_step_s; })});
  keys.push_back({.path = t + ".max_step_s", .type = KeyType::number, .unit = "s", .bounds = in_closed(1e-5, 0.1),
                  .doc = "largest step; at least 10 µs, so a 2 s stance has at most 200000 steps (time and memory)",
                  .access = ref([](StudyConfig& c, int) -> auto& { return T{}(c).max_step_s; })});
  // Issue 12, the step budget: bounds a run whatever the tolerances and parameters (a stiff SEA loop).
  keys.push_back({.path = t + ".max_steps", .type = KeyType::integer, .unit = "steps", .bounds = in_closed(10, 100000),
                  .doc = "step budget of one run (" + std::string(stage) + "): a run not ended by then stops with "
                         "the sample's status step_budget; a stance of the paper study takes hundreds, 10⁵ bounds "
                         "a SEA trial at about 200 MB of history and seconds of CPU",
                  .access = ref([](StudyConfig& c, int) -> auto& { return T{}(c).max_steps; })});
}
struct SlipTolerances {
  ode::Tolerances& operator()(StudyConfig& c) const { return c.shooting.stance.tolerances; }
};
struct IdealLegTolerances {
  ode::Tolerances& operator()(StudyConfig& c) const { return c.leg.tolerances; }
};
struct SeaLegTolerances {
  ode::Tolerances& operator()(StudyConfig& c) const { return c.leg.sea_tolerances; }
};

}  // namespace

void add_robot_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "robot.g_m_s2", .type = KeyType::number, .unit = "m/s²", .bounds = in_closed(0.0, 30.0),
     .doc = "gravity, along −y; 0 (none) to 30 (beyond Jupiter's 24.8)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.chain.gravity_m_s2; })},
    {.path = "robot.body_mass_kg", .type = KeyType::number, .unit = "kg", .bounds = in_closed(1e-3, 1000.0),
     .doc = "body, a point mass at the hip, also the SLIP mass of stage 2; 1 g to a tonne (the heaviest legged machines)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.chain.body_mass_kg; })},
    {.path = "robot.mass_model", .type = KeyType::choice, .unit = "", .choices = {"distal_point", "uniform_rod"},
     .doc = "distal_point: each link's mass at its upper joint (paper Table 2); uniform_rod: COM mid-link, I = mL²/12",
     .access = {[](const StudyConfig& c, int) { return to_value(c.mass_model); }, set_mass_model}},
    {.path = "robot.posture", .type = KeyType::choice, .unit = "", .choices = {"pantograph", "coupled"},
     .doc = "the posture rule: pantograph, foot parallel to thigh; coupled, ankle angle = −ankle_knee_ratio × knee angle",
     .access = {[](const StudyConfig& c, int) -> ConfigValue {
                  if (c.leg.chain.links.size() == 2) return std::monostate{};  // two segments: no posture rule
                  return std::int64_t(c.leg.posture.index());
                },
                set_posture}},
    // ---- Second posture rule (issue 14) ----
    {.path = "robot.ankle_knee_ratio", .type = KeyType::number, .unit = "", .bounds = in_closed(-2.0, 2.0),
     .doc = "posture = \"coupled\": λ in θ_ankle = −λ θ_knee; 1 is the pantograph, 0 a locked ankle, < 0 curls "
            "the leg and reaches shorter; beyond ±2 the knee can hardly bend before the ankle's fold limit",
     .access = {get_ankle_knee_ratio,
                [](StudyConfig& c, int, const ConfigValue& v) {
                  std::get<leg::CoupledAnkle>(c.leg.posture).ankle_knee_ratio = std::get<double>(v);
                }},
     .bounds_at = ratio_bounds, .default_doc = "1 (with posture = \"coupled\")"},
    // ---- end of the second posture rule ----
    {.path = "robot.knee", .type = KeyType::choice, .unit = "", .choices = {"forward", "backward"},
     .doc = "knee branch: forward puts the ankle behind and the knee ahead of the paw–hip line (two segments: "
            "the knee ahead; backward mirrors it)",
     .access = ref([](StudyConfig& c, int) -> auto& { return knee_of(c); })},
    {.path = "robot.min_fold_deg", .type = KeyType::number, .unit = "deg", .bounds = in_open(0.0, 180.0),
     .doc = "smallest interior angle allowed at ankle and knee",
     .access = {get_min_fold_deg, set_min_fold_deg}},
    // ---- URDF import (issue 14): the loader imports the file into [[robot.links]] (config_load.cpp) ----
    {.path = "robot.urdf", .type = KeyType::string, .unit = "",
     .doc = "a URDF file to import the links from, relative to the config file (then no [[robot.links]] nor "
            "mass_model); a written config spells the imported links out and names the file in a comment",
     .access = {no_value, [](StudyConfig& c, int, const ConfigValue& v) { c.urdf.path = std::get<std::string>(v); }},
     .expected = "the path of a URDF file", .check_string = check_not_empty, .default_doc = "none"},
    {.path = "robot.urdf_joints", .type = KeyType::string_list, .unit = "", .bounds = in_closed(2.0, 3.0),
     .doc = "with urdf: the leg's revolute joints from the body down (hip, knee, ankle; or hip, knee for a "
            "two-segment leg)",
     .access = {no_value,
                [](StudyConfig& c, int, const ConfigValue& v) {
                  c.urdf.joints = std::get<std::vector<std::string>>(v);
                }},
     .expected = "2 or 3 joint names from the body down, e.g. [\"hip\", \"knee\", \"ankle\"]",
     .default_doc = "none"},
    {.path = "robot.urdf_tip", .type = KeyType::string, .unit = "",
     .doc = "with urdf: the link whose origin is the contact point (the paw)",
     .access = {no_value, [](StudyConfig& c, int, const ConfigValue& v) { c.urdf.tip = std::get<std::string>(v); }},
     .expected = "the name of a URDF link", .check_string = check_not_empty, .default_doc = "none"},
    // ---- end of URDF import ----
    // Two-segment legs (issue 14): two tables are a shank and a thigh, joints knee and hip, no posture rule.
    {.path = "robot.links", .type = KeyType::table_array, .unit = "", .bounds = in_closed(2.0, 3.0),
     .doc = "three [[robot.links]] tables, foot, shin, thigh (from the ground up), or two, shank and thigh (a "
            "two-segment leg: joints knee and hip, no posture rule); absent: the paper's three",
     .access = {[](const StudyConfig& c, int) -> ConfigValue {
                  return static_cast<std::int64_t>(c.leg.chain.links.size());
                },
                set_link_count},
     .expected = "2 or 3 [[robot.links]] tables: foot, shin, thigh, or shank, thigh"},
    {.path = "robot.links[].length_m", .type = KeyType::number, .unit = "m", .bounds = in_closed(1e-3, 5.0),
     .doc = "lower joint to upper joint; 1 mm to 5 m", .access = {ref([](StudyConfig& c, int k) -> auto& {
       return c.leg.chain.links[k].length_m;
     }).get, set_link_length}, .default_doc = "0.25"},
    {.path = "robot.links[].mass_kg", .type = KeyType::number, .unit = "kg", .bounds = in_closed(1e-3, 500.0),
     .doc = "1 g to 500 kg; a massless link would leave the leg's mass matrix singular",
     .access = {ref([](StudyConfig& c, int k) -> auto& { return c.leg.chain.links[k].mass_kg; }).get,
                set_link_mass}, .default_doc = "0.5"},
    {.path = "robot.links[].com_offset_m", .type = KeyType::number, .unit = "m", .bounds = in_closed(-5.0, 10.0),
     .doc = "COM from the lower joint along the link, in [−length_m, 2 length_m] (farther is a unit slip)",
     .access = ref([](StudyConfig& c, int k) -> auto& { return c.leg.chain.links[k].com_offset_m; }),
     .default_doc = "from mass_model: L (distal_point) or L/2"},
    // ---- URDF import (issue 14): a COM off the link's line ----
    {.path = "robot.links[].com_lateral_m", .type = KeyType::number, .unit = "m", .bounds = in_closed(-5.0, 5.0),
     .doc = "COM across the link, + to the left of lower→upper joint; in [−length_m, length_m]",
     .access = ref([](StudyConfig& c, int k) -> auto& { return c.leg.chain.links[k].com_lateral_m; }),
     .default_doc = "0"},
    // ---- end of URDF import ----
    {.path = "robot.links[].inertia_kg_m2", .type = KeyType::number, .unit = "kg·m²",
     .bounds = in_closed(0.0, 1e4),
     .doc = "about the COM, out of the plane; up to 10⁴ (a 500 kg, 5 m rod has mL²/12 ≈ 1042)",
     .access = ref([](StudyConfig& c, int k) -> auto& { return c.leg.chain.links[k].inertia_com_kg_m2; }),
     .default_doc = "from mass_model: 0 (distal_point) or mL²/12"},
  });
}

void add_control_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "controller.kp_per_s2", .type = KeyType::number, .unit = "1/s²", .bounds = in_open_closed(0.0, 1e6),
     .doc = "posture stiffness (Eq. 3); up to 10⁶, a 160 Hz posture loop, beyond any joint servo's bandwidth",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.gains.kp_per_s2; })},
    {.path = "controller.kd_per_s", .type = KeyType::number, .unit = "1/s", .bounds = in_closed(0.0, 1e4),
     .doc = "posture damping (Eq. 3); up to 10⁴ (critical damping of kp = 10⁶ is 2000)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.gains.kd_per_s; })},
  });
  add_controller_sampling_keys(keys);  // [controller] is one table: its keys stay together
  keys.insert(keys.end(), {
    {.path = "slip.box.l0_m", .type = KeyType::range, .unit = "m", .bounds = in_closed(1e-3, 15.0),
     .doc = "leg length at touchdown; 1 mm to the three links' longest reach (3 × 5 m)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.box.ranges[0]; })},
    {.path = "slip.box.u_m_s", .type = KeyType::range, .unit = "m/s", .bounds = in_closed(-30.0, 30.0),
     .doc = "forward speed at touchdown; ±30 m/s covers every running animal and machine",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.box.ranges[1]; })},
    {.path = "slip.box.v_m_s", .type = KeyType::range, .unit = "m/s", .bounds = in_closed(-30.0, 30.0),
     .doc = "vertical speed at touchdown, positive up; ±30 m/s (a fall from 45 m)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.box.ranges[2]; })},
    {.path = "slip.box.theta0_deg", .type = KeyType::range, .unit = "deg", .bounds = in_open(-90.0, 90.0),
     .doc = "leg angle from the vertical at touchdown",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.box.ranges[3]; })},
    {.path = "sampling.method", .type = KeyType::choice, .unit = "", .choices = {"ihs", "lhs", "random", "sobol"},
     .doc = "ihs: improved distributed hypercube; lhs: random Latin hypercube; random: independent points; "
            "sobol: scrambled Sobol' points, O(N), for very large N",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.method; })},
    {.path = "sampling.n", .type = KeyType::integer, .unit = "samples", .bounds = in_closed(2.0, 1000000.0),
     .doc = "number of gaits; each is one SLIP and one ideal-leg trial, so the work grows linearly (IHS: see below)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.n; })},
    {.path = "sampling.seed", .type = KeyType::integer, .unit = "", .bounds = in_closed(1.0, 2147483646.0),
     .doc = "the study seed, the minimal standard generator's range",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.seed; })},
    {.path = "sampling.duplication", .type = KeyType::integer, .unit = "", .bounds = in_closed(1.0, 1000.0),
     .doc = "IHS candidates per free slot and dimension (IHS only); the IHS cost grows linearly with it",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.duplication; })},
    {.path = "sampling.jitter", .type = KeyType::boolean, .unit = "",
     .doc = "true: a uniform point in each cell instead of its centre (ihs, lhs)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sampling.jitter; })},
  });
}

void add_shooting_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "shooting.k_dimless_min", .type = KeyType::number, .unit = "", .bounds = in_open_closed(0.0, 1e5),
     .doc = "scan start of k l0/(m g), below k_dimless_max",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.k_dimless_min; })},
    {.path = "shooting.k_dimless_max", .type = KeyType::number, .unit = "", .bounds = in_open_closed(0.0, 1e5),
     .doc = "scan end of k l0/(m g); up to 10⁵, where a stance lasts about a millisecond",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.k_dimless_max; })},
    {.path = "shooting.scan_points", .type = KeyType::integer, .unit = "", .bounds = in_closed(2.0, 10000.0),
     .doc = "logarithmic grid of the scan; each point is one SLIP stance, so at most 10⁴ per sample",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.scan_points; })},
    {.path = "shooting.k_rel_tol", .type = KeyType::number, .unit = "", .bounds = in_closed(1e-15, 0.1),
     .doc = "relative width of the final bracket on k (TOMS 748); down to 1e-15, about round-off",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.k_rel_tol; })},
    {.path = "shooting.symmetry_tol", .type = KeyType::number, .unit = "", .bounds = in_open_closed(0.0, 1.0),
     .doc = "relative mismatch of lift-off against touchdown a root may have",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.symmetry_tol; })},
    {.path = "shooting.t_max_s", .type = KeyType::number, .unit = "s", .bounds = in_open_closed(0.0, 10.0),
     .doc = "a stance not lifted off by then has failed; a running stance lasts well under a second",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.stance.t_max_s; })},
    {.path = "shooting.collapse_fraction", .type = KeyType::number, .unit = "", .bounds = in_open(0.0, 1.0),
     .doc = "a leg shorter than this fraction of l0 has collapsed",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.shooting.stance.collapse_fraction; })},
  });
  add_tolerances<SlipTolerances>(keys, "shooting.integration", "the SLIP stance, stage 2");
  add_tolerances<IdealLegTolerances>(keys, "integration", "the ideal leg, stage 3");
  keys.push_back({.path = "integration.t_max_s", .type = KeyType::number, .unit = "s",
                  .bounds = in_open_closed(0.0, 10.0),
                  .doc = "an ideal stance not lifted off by then has failed; a running stance lasts well under a second",
                  .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.t_max_s; })});
}

void add_sea_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "sea.initial", .type = KeyType::choice, .unit = "", .choices = {"steady", "unloaded"},
     .doc = "the SEA's state at touchdown: steady, τs(0) = τd(0); unloaded, τs(0) = 0",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.sea_initial; })},
    {.path = "sea.rmse_points", .type = KeyType::integer, .unit = "", .bounds = in_closed(2.0, 100000.0),
     .doc = "N_pts of Eq. 11, instants compared per trial; each costs one interpolation, at most 10⁵",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.leg.rmse_points; })},
    {.path = "sea.ideal_actuators", .type = KeyType::boolean, .unit = "",
     .doc = "diagnostic: ideal knee and ankle in every round, at [integration]'s tolerance (RMSE must be 0)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.ideal_actuators_in_rounds; })},
  });
  add_tolerances<SeaLegTolerances>(keys, "sea.integration", "the SEA leg trials, stage 4");
}

}  // namespace seareq::io::detail
