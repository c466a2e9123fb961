// The checks across the keys of the actuator tables (config_keys_actuator.cpp): [actuator.all] or per-joint
// tables, which model takes which key, what each model needs, and the actuators' own validation (a line
// without a peak, a limited loop without a filter, sensors without a rate).
#include <limits>

#include "config_detail.hpp"
#include "config_keys.hpp"
#include "seareq/core/error.hpp"

namespace seareq::io::detail {
namespace {

using sim::ActuatorModel;
using study::StudyConfig;

constexpr std::array<const char*, 4> kTables{"actuator.ankle", "actuator.knee", "actuator.hip", "actuator.all"};

bool table_given(const KeyReport& r, const std::string& table) {
  for (const ConfigKey& key : config_keys())
    if (key.path.starts_with(table + ".") && r.given(key.path)) return true;
  return false;
}

// An InputError of a layer below ("<key>: <value> is not allowed; expected <allowed>") as a report line.
void report_error(const InputError& e, const KeyReport& r) {
  std::string what = e.what(), expected = "an actuator that validates";
  if (what.starts_with(e.key() + ": ")) what.erase(0, e.key().size() + 2);
  if (const auto at = what.find("; expected "); at != std::string::npos) {
    expected = what.substr(at + 11);
    what.resize(at);
  }
  r.error(e.key(), what, expected);
}

// The keys a model takes, as the "expected one of" list.
std::string keys_taken(const StudyConfig& c, const std::string& table) {
  std::string list;
  for (const ConfigKey& key : config_keys()) {
    if (!key.path.starts_with(table + ".")) continue;
    if (key.bounds_at != nullptr && !key.bounds_at(c, -1)) continue;
    list.append(list.empty() ? "" : ", ").append(leaf_of(key.path));
  }
  return list;
}

// One table's keys against its model; returns whether it is fine.
bool check_table(const StudyConfig& c, const KeyReport& r, const std::string& table, const study::ActuatorTable& values) {
  const ActuatorModel model = values.model;
  bool fine = true;
  const auto error = [&](const std::string& leaf, const std::string& what, const std::string& expected) {
    r.error(table + "." + leaf, what, expected);
    fine = false;
  };
  for (const ConfigKey& key : config_keys()) {
    if (!key.path.starts_with(table + ".") || !r.given(key.path)) continue;
    if (key.bounds_at != nullptr && !key.bounds_at(c, -1))
      error(std::string(leaf_of(key.path)), "unknown key for this model", "one of " + keys_taken(c, table));
    else if (r.failed(key.path))
      fine = false;
  }
  const auto given = [&](const char* leaf) { return r.given(table + "." + leaf); };
  const auto require = [&](const char* leaf) {
    if (given(leaf)) return;
    const ConfigKey* key = find_key(table + "." + leaf);
    error(leaf, "missing", "a value for the " + std::string(sim::to_string(model)) + " model, " +
                               expected_text(*key, bounds_for(*key, c, -1)));
  };
  if (model == ActuatorModel::physical) {
    for (const char* leaf : {"rotor_inertia_kg_m2", "gear_ratio", "rotor_damping_nms_per_rad", "ks_nm_per_rad", "kp",
                             "kd", "ka"})
      require(leaf);
    // Each within its range, the joint-side inertia Jm = N² Jr can still underflow (1e-300 · 1e-300²): named here,
    // at the file's keys, rather than as the model's own 'jm_kg_m2' at no location.
    const double jm = values.gear_ratio * values.gear_ratio * values.rotor_inertia_kg_m2;
    if (fine && given("rotor_inertia_kg_m2") && given("gear_ratio") && !(jm >= std::numeric_limits<double>::min()))
      error("rotor_inertia_kg_m2",
            format_number(values.rotor_inertia_kg_m2) + " with gear_ratio = " + format_number(values.gear_ratio) +
                " gives Jm = N² Jr = " + format_number(jm) + " kg·m²",
            "N² Jr a normal number > 0 (at least " + format_number(std::numeric_limits<double>::min()) + " kg·m²)");
  } else if (model == ActuatorModel::parametric) {
    if (given("omega_n_hz") && given("bandwidth_hz"))
      error("omega_n_hz", "given with bandwidth_hz", "exactly one of omega_n_hz and bandwidth_hz");
    if (r.actuator_file) {  // a study's rounds give what a table leaves unset; a file's actuators are complete
      if (!given("omega_n_hz") && !given("bandwidth_hz"))
        error("omega_n_hz", "missing", "exactly one of omega_n_hz and bandwidth_hz");
      for (const char* leaf : {"xi", "ks_nm_per_rad", "rho_per_s"}) require(leaf);
    }
  }
  return fine;
}

}  // namespace

void check_actuators(const StudyConfig& c, const KeyReport& r) {
  std::array<bool, 4> given{};
  for (int t = 0; t < 4; ++t) given[t] = table_given(r, kTables[t]);
  bool fine = true;
  const auto error = [&](const std::string& path, const std::string& what, const std::string& expected) {
    r.error(path, what, expected);
    fine = false;
  };
  const std::string file_table = r.actuator_file ? "[" : "[actuator.";
  if (given[kAllTable] && (given[0] || given[1])) {
    for (int t = 0; t < 2; ++t)
      if (given[t])
        error(kTables[t], "given with " + file_table + "all]",
              "either " + file_table + "all] or per-joint tables for ankle and knee");
  } else if (given[0] || given[1] || (r.actuator_file && !given[kAllTable])) {
    for (int t = 0; t < 2; ++t)
      if (!given[t])
        error(kTables[t], "missing",
              "a table " + file_table + std::string(sim::kJointNames[t]) + "] (or one " + file_table + "all])");
  }
  for (int t = 0; t < 4; ++t) {
    const std::string model_key = std::string(kTables[t]) + ".model";
    if (!given[t] || r.failed(model_key)) {
      fine = fine && !(given[t] && r.failed(model_key));
      continue;
    }
    fine = check_table(c, r, kTables[t], c.actuators.joints[t == kAllTable ? 1 : t]) && fine;
  }
  for (const char* key : {"controller.rate_hz", "controller.delay_samples", "controller.encoder_counts_per_rev",
                          "controller.angle_noise_rad", "controller.velocity_filter_hz"})
    fine = fine && !r.failed(key);
  if (!fine) return;
  // What the actuators check themselves; a study's unset Eq. 10 values are the paper's point here (the rounds'
  // values are checked when a round runs).
  try {
    if (r.actuator_file) study::fixed_actuators(c.actuators, c.controller_sampling);
    else study::actuators_at(c, {35.0, 0.65, 100.0, 5.0});
  } catch (const InputError& e) {
    report_error(e, r);
  }
}

}  // namespace seareq::io::detail
