// The table of config keys, continued (issue 18, actuators as they are built): [controller]'s sampling keys and
// the [actuator.all] / [actuator.ankle] / [actuator.knee] / [actuator.hip] tables (study/actuators.hpp). The
// actuator file of `seareq check` reads its [all], [ankle], [knee], [hip] and [controller] tables through these
// same entries (io/actuator_file.cpp), so each key has one definition. What relates the keys of a table (which
// model takes which key, [all] against per-joint tables) is checked in config_cross_actuator.cpp.
#include <limits>
#include <type_traits>

#include "config_detail.hpp"
#include "config_keys.hpp"

namespace seareq::io::detail {

using sim::ActuatorModel;
using study::ActuatorTable;
using study::StudyConfig;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Whether table J holds values in `c` ([actuator.all] when one table stands for both SEA joints, a per-joint
// table otherwise, the hip's when it is not ideal), and the joint it is read from.
template <int J>
bool shown(const StudyConfig& c) {
  if (J == kAllTable) return !c.actuators.per_joint;
  if (J == 2) return c.actuators.joints[2].model != ActuatorModel::ideal;
  return c.actuators.per_joint;
}
template <int J>
const ActuatorTable& read(const StudyConfig& c) {
  return c.actuators.joints[J == kAllTable ? 1 : J];
}
// Applies `f` to the joint(s) table J sets.
template <int J, class F>
void write(StudyConfig& c, F f) {
  if (J == kAllTable) {
    f(c.actuators.joints[0]);
    f(c.actuators.joints[1]);
  } else {
    f(c.actuators.joints[J]);
  }
}

// One key of a joint table: the field, the models that take it and its bounds for each (nullopt: not taken).
// `none` is the value that means "not given" (written as nothing): 0 for a limit, ∞ for the filter.
struct OptionalField {
  std::optional<double> ActuatorTable::*field;
};
struct NumberField {
  double ActuatorTable::*field;
  double none;
};

template <int J, auto Field, Bounds Parametric, Bounds Physical, bool P, bool Q>
struct Key {
  static bool takes(ActuatorModel m) {
    return (P && m == ActuatorModel::parametric) || (Q && m == ActuatorModel::physical);
  }
  static std::optional<Bounds> bounds(const StudyConfig& c, int) {
    const ActuatorModel m = read<J>(c).model;
    if (!takes(m)) return std::nullopt;  // the checks across keys say it is not this model's
    return m == ActuatorModel::physical ? Physical : Parametric;
  }
  static ConfigValue get(const StudyConfig& c, int) {
    const ActuatorTable& t = read<J>(c);
    if (!shown<J>(c) || !takes(t.model)) return std::monostate{};
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(Field)>, OptionalField>) {
      const auto& v = t.*(Field.field);
      return v ? ConfigValue{*v} : ConfigValue{};
    } else {
      const double v = t.*(Field.field);
      return v == Field.none ? ConfigValue{} : ConfigValue{v};
    }
  }
  static void set(StudyConfig& c, int, const ConfigValue& v) {
    write<J>(c, [&](ActuatorTable& t) { t.*(Field.field) = std::get<double>(v); });
  }
};

// The limits live in a nested struct: their own accessors.
template <int J, double actuator::ActuatorLimits::*L>
struct LimitKey {
  static bool takes(ActuatorModel m) { return m != ActuatorModel::ideal; }
  static ConfigValue get(const StudyConfig& c, int) {
    const ActuatorTable& t = read<J>(c);
    if (!shown<J>(c) || !takes(t.model) || t.limits.*L == 0.0) return std::monostate{};
    return t.limits.*L;
  }
  static void set(StudyConfig& c, int, const ConfigValue& v) {
    write<J>(c, [&](ActuatorTable& t) { t.limits.*L = std::get<double>(v); });
  }
};
template <int J, double actuator::ActuatorLimits::*L, Bounds B>
std::optional<Bounds> limit_bounds(const StudyConfig& c, int) {
  if (read<J>(c).model == ActuatorModel::ideal) return std::nullopt;
  return B;
}

constexpr Bounds kNone{};  // a model that does not take the key

template <class K>
ConfigKey key_of(const std::string& table, std::string_view leaf, std::string_view unit, Bounds docs_bounds,
                 std::string doc) {
  return {.path = table + "." + std::string(leaf), .type = KeyType::number, .unit = unit, .bounds = docs_bounds,
          .doc = std::move(doc), .access = {K::get, K::set}, .bounds_at = K::bounds, .needs = "model"};
}

template <int J>
void add_joint_table(std::vector<ConfigKey>& keys, const std::string& table, const std::string& which) {
  keys.push_back(
      {.path = table + ".model", .type = KeyType::choice, .unit = "", .choices = {"ideal", "parametric", "physical"},
       .doc = which + ": ideal (delivers the command), parametric (paper Eq. 10) or physical (paper Eq. 4 with "
                      "motor states, docs/method.md §5)",
       .access = {[](const StudyConfig& c, int) -> ConfigValue {
                    return shown<J>(c) ? to_value(read<J>(c).model) : ConfigValue{};
                  },
                  [](StudyConfig& c, int, const ConfigValue& v) {
                    if (J != 2) c.actuators.per_joint = J != kAllTable;
                    write<J>(c, [&](ActuatorTable& t) { from_value(v, t.model); });
                  }},
       .required = true, .choice_noun = "model"});
  constexpr Bounds wn = in_open_closed(0.0, 1000.0), xi = in_open_closed(0.0, 10.0), rho = in_closed(0.0, 1000.0);
  constexpr Bounds ks_param = in_closed(0.0, 1e5), ks_phys = in_open_closed(0.0, 1e5);
  keys.push_back(key_of<Key<J, OptionalField{&ActuatorTable::omega_n_hz}, wn, kNone, true, false>>(
      table, "omega_n_hz", "Hz", wn,
      "parametric: ωn/2π (Eq. 10), the round's axis range; in a study, unset takes the round's value"));
  keys.push_back(key_of<Key<J, OptionalField{&ActuatorTable::bandwidth_hz}, in_open_closed(0.0, 3000.0), kNone, true,
                            false>>(
      table, "bandwidth_hz", "Hz", in_open_closed(0.0, 3000.0),
      "parametric, instead of omega_n_hz: the −3 dB torque bandwidth Ω(ξ)·ωn (Ω ≤ 2.5 for ξ ≥ 0.3, so ωn ≤ 1 kHz)"));
  keys.push_back(key_of<Key<J, OptionalField{&ActuatorTable::xi}, xi, kNone, true, false>>(
      table, "xi", "", xi, "parametric: damping ratio ξ (Eq. 10); unset in a study: the round's"));
  keys.push_back(key_of<Key<J, OptionalField{&ActuatorTable::ks_nm_per_rad}, ks_param, ks_phys, true, true>>(
      table, "ks_nm_per_rad", "N·m/rad", ks_param,
      "the spring Ks, up to 10⁵ (stiffer than a rigid hobby servo); physical: > 0, its gains divide by it; "
      "parametric, unset in a study: the round's. Not a round axis: a parametric table's Ks is the round's \"ks\", "
      "and with a physical table's gains fixed a stiffer spring speeds the torque loop (Eqs. 6, 8) and couples the "
      "load more, so neither direction is harder to build"));
  keys.push_back(key_of<Key<J, OptionalField{&ActuatorTable::rho_per_s}, rho, kNone, true, false>>(
      table, "rho_per_s", "1/s", rho, "parametric: load-feedback zero ρ = bm/Jm (Eqs. 9–10); unset in a study: the round's"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::rotor_inertia_kg_m2, 0.0}, kNone, in_open_closed(0.0, 1.0),
                            false, true>>(
      table, "rotor_inertia_kg_m2", "kg·m²", in_open_closed(0.0, 1.0),
      "physical (required): the rotor's inertia Jr, motor side; up to 1 kg·m² (far above any joint motor's)"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::gear_ratio, 0.0}, kNone, in_open_closed(0.0, 1e4), false,
                            true>>(
      table, "gear_ratio", "", in_open_closed(0.0, 1e4),
      "physical (required): N, rotor turns per joint turn; Jm = N² Jr and bm = N² br at the joint"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::rotor_damping_nms_per_rad, -1.0}, kNone, in_closed(0.0, 1.0),
                            false, true>>(
      table, "rotor_damping_nms_per_rad", "N·m·s/rad", in_closed(0.0, 1.0),
      "physical (required): the rotor's viscous damping br, motor side; 0 allowed"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::kp, 0.0}, kNone, in_open_closed(0.0, 1e6), false, true>>(
      table, "kp", "", in_open_closed(0.0, 1e6), "physical (required): the torque loop's proportional gain Kp (Eq. 4)"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::kd, 0.0}, kNone, in_open_closed(0.0, 1e3), false, true>>(
      table, "kd", "s", in_open_closed(0.0, 1e3), "physical (required): the torque loop's derivative gain Kd (Eq. 4)"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::ka, 0.0}, kNone, in_open_closed(0.0, 1e3), false, true>>(
      table, "ka", "", in_open_closed(0.0, 1e3), "physical (required): the amplifier gain Ka (Eq. 4)"));
  constexpr Bounds filter{0.0, kInf, true, false};
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::derivative_filter_hz, kInf}, kNone, filter, false, true>>(
      table, "derivative_filter_hz", "Hz", filter,
      "physical: corner of the first-order filter on the derivative term; absent or inf: none (Eq. 4 exactly); "
      "a torque limit needs a finite one"));
  // The sampled torque loop and its spring-deflection sensor (physical_dynamics.hpp).
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::torque_loop_rate_hz, 0.0}, kNone, in_closed(0.0, 1e5),
                            false, true>>(
      table, "torque_loop_rate_hz", "Hz", in_closed(0.0, 1e5),
      "physical: the torque loop's sample rate, zero-order hold of its motor-torque command; 0: continuous; up to "
      "100 kHz"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::deflection_counts_per_rev, 0.0}, kNone, in_closed(0.0, 1e9),
                            false, true>>(
      table, "deflection_counts_per_rev", "counts", in_closed(0.0, 1e9),
      "physical: the spring-deflection sensor's resolution (θm − θl rounded to a count); 0: infinite; needs "
      "torque_loop_rate_hz > 0"));
  keys.push_back(key_of<Key<J, NumberField{&ActuatorTable::torque_noise_nm, 0.0}, kNone, in_closed(0.0, 100.0),
                            false, true>>(
      table, "torque_noise_nm", "N·m", in_closed(0.0, 100.0),
      "physical: standard deviation of the Gaussian noise on the measured spring torque (counter-based: the same for "
      "any threads); 0: none; needs torque_loop_rate_hz > 0"));
  keys.push_back({.path = table + ".peak_torque_nm", .type = KeyType::number, .unit = "N·m",
                  .bounds = in_closed(0.0, 1e5),
                  .doc = "limit, joint side: the peak torque τp; absent or 0: none; up to 10⁵ (beyond industrial joints)",
                  .access = {LimitKey<J, &actuator::ActuatorLimits::peak_torque_nm>::get,
                             LimitKey<J, &actuator::ActuatorLimits::peak_torque_nm>::set},
                  .bounds_at = limit_bounds<J, &actuator::ActuatorLimits::peak_torque_nm, in_closed(0.0, 1e5)>,
                  .needs = "model"});
  keys.push_back({.path = table + ".no_load_speed_rad_s", .type = KeyType::number, .unit = "rad/s",
                  .bounds = in_closed(0.0, 1e4),
                  .doc = "limit, joint side: the torque–speed line falls from τp at rest to 0 here; absent or 0: none; "
                         "needs peak_torque_nm",
                  .access = {LimitKey<J, &actuator::ActuatorLimits::no_load_speed_rad_s>::get,
                             LimitKey<J, &actuator::ActuatorLimits::no_load_speed_rad_s>::set},
                  .bounds_at = limit_bounds<J, &actuator::ActuatorLimits::no_load_speed_rad_s, in_closed(0.0, 1e4)>,
                  .needs = "model"});
  keys.push_back({.path = table + ".max_deflection_rad", .type = KeyType::number, .unit = "rad",
                  .bounds = in_closed(0.0, 3.15),
                  .doc = "limit: the spring's travel |θm − θl|, checked, not simulated; absent or 0: none; up to π",
                  .access = {LimitKey<J, &actuator::ActuatorLimits::max_deflection_rad>::get,
                             LimitKey<J, &actuator::ActuatorLimits::max_deflection_rad>::set},
                  .bounds_at = limit_bounds<J, &actuator::ActuatorLimits::max_deflection_rad, in_closed(0.0, 3.15)>,
                  .needs = "model"});
}

}  // namespace

void add_controller_sampling_keys(std::vector<ConfigKey>& keys) {
  keys.insert(keys.end(), {
    {.path = "controller.rate_hz", .type = KeyType::number, .unit = "Hz", .bounds = in_closed(0.0, 1e5),
     .doc = "the impedance controller's sample rate, zero-order hold of its torques; 0: continuous (the paper's); "
            "up to 100 kHz (a trial then restarts its integration 10⁵ times a second)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.controller_sampling.rate_hz; })},
    {.path = "controller.delay_samples", .type = KeyType::integer, .unit = "samples",
     .bounds = in_closed(0.0, sim::ControllerSampling::kMaxDelaySamples),
     .doc = "the command applied is the one computed this many samples earlier; needs rate_hz > 0. Not a round "
            "axis (a whole number, where a round refines between grid points): one study per delay, or sweep "
            "rate_hz at yours",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.controller_sampling.delay_samples; })},
    {.path = "controller.encoder_counts_per_rev", .type = KeyType::number, .unit = "counts",
     .bounds = in_closed(0.0, 1e9),
     .doc = "joint encoders' resolution (the angle rounded to a count); 0: infinite; needs rate_hz > 0",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.controller_sampling.sensors.encoder_counts_per_rev; })},
    {.path = "controller.angle_noise_rad", .type = KeyType::number, .unit = "rad", .bounds = in_closed(0.0, 0.1),
     .doc = "standard deviation of the Gaussian joint-angle noise (counter-based: the same for any threads); "
            "0: none; up to 0.1 rad (6°); needs rate_hz > 0",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.controller_sampling.sensors.angle_noise_rad; })},
    {.path = "controller.velocity_filter_hz", .type = KeyType::number, .unit = "Hz", .bounds = in_closed(0.0, 1e5),
     .doc = "corner of the first-order filter on the backward-difference joint rates; 0: unfiltered; needs "
            "rate_hz > 0; a round axis (higher is harder: less lag, more sensor noise passed)",
     .access = ref([](StudyConfig& c, int) -> auto& { return c.controller_sampling.sensors.velocity_filter_hz; })},
  });
}

void add_actuator_keys(std::vector<ConfigKey>& keys) {
  add_joint_table<kAllTable>(keys, "actuator.all", "ankle and knee");
  add_joint_table<0>(keys, "actuator.ankle", "the ankle");
  add_joint_table<1>(keys, "actuator.knee", "the knee");
  add_joint_table<2>(keys, "actuator.hip", "the hip (ideal when absent)");
}

}  // namespace seareq::io::detail
