#include "seareq/io/actuator_file.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::io {
namespace {

using sim::ActuatorModel;

enum class Range { positive, non_negative, zero_only, positive_or_inf };

std::string expected_text(Range r) {
  switch (r) {
    case Range::positive: return "a finite number > 0";
    case Range::non_negative: return "a finite number >= 0 (0: no limit)";
    case Range::zero_only: return "0 (continuous; a sampled torque loop is not implemented yet)";
    case Range::positive_or_inf: return "a number > 0, or inf for no filter";
  }
  return "";
}

bool in_range(Range r, double v) {
  switch (r) {
    case Range::positive: return std::isfinite(v) && v > 0.0;
    case Range::non_negative: return std::isfinite(v) && v >= 0.0;
    case Range::zero_only: return v == 0.0;
    case Range::positive_or_inf: return v > 0.0;  // +inf passes, NaN fails
  }
  return false;
}

// Collects every problem of the file with its position.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  void error(const toml::source_region& where, const std::string& key, const std::string& what,
             const std::string& expected) {
    const auto line = where.begin.line == 0 ? 1u : where.begin.line;
    const auto column = where.begin.column == 0 ? 1u : where.begin.column;
    errors_.push_back(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": key '" + key +
                      "': " + what + "; expected " + expected);
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // A validate() error "<table>.<key>: <value> is not allowed; expected <allowed>", at the key's position.
  void error_from(const InputError& e, const toml::table& t, const std::string& table) {
    const std::string message = e.what();
    const std::size_t value_at = message.find(": ") + 2, expected_at = message.find("; expected ");
    const toml::node* at = t.get(e.key().substr(table.size() + 1));
    error(at ? at->source() : t.source(), e.key(), message.substr(value_at, expected_at - value_at),
          message.substr(expected_at + 11));
  }

  // A number; nullopt when absent (required: reported) or invalid (reported).
  std::optional<double> number(const toml::table& t, const std::string& joint, std::string_view key, Range range,
                               bool required) {
    const toml::node* node = t.get(key);
    const std::string name = joint + "." + std::string(key);
    if (node == nullptr) {
      if (required) error(t.source(), name, "missing", expected_text(range));
      return std::nullopt;
    }
    if (!node->is_number()) {
      error(node->source(), name, "not a number", expected_text(range));
      return std::nullopt;
    }
    const double v = node->value<double>().value_or(0.0);
    if (!in_range(range, v)) {
      error(node->source(), name, format_number(v) + " is out of range", expected_text(range));
      return std::nullopt;
    }
    return v;
  }

  void check_keys(const toml::table& t, const std::string& joint, const std::vector<std::string_view>& allowed) {
    for (auto&& [key, node] : t) {
      bool known = false;
      for (std::string_view a : allowed) known = known || key.str() == a;
      if (known) continue;
      std::string list;
      for (std::string_view a : allowed) list.append(list.empty() ? "" : ", ").append(a);
      error(key.source(), joint + "." + std::string(key.str()), "unknown key for this model", "one of " + list);
    }
  }

  sim::JointActuator joint(const toml::table& t, const std::string& name) {
    sim::JointActuator out;
    const toml::node* model = t.get("model");
    const std::string expected_model = "\"parametric\", \"physical\" or \"ideal\"";
    if (model == nullptr || !model->is_string()) {
      error(model ? model->source() : t.source(), name + ".model", model ? "not a string" : "missing", expected_model);
      return out;
    }
    const std::string m = model->value<std::string>().value_or("");
    const std::vector<std::string_view> limit_keys{"peak_torque_nm", "no_load_speed_rad_s", "max_deflection_rad"};
    auto read_limits = [&](actuator::ActuatorLimits& l) {
      l.peak_torque_nm = number(t, name, "peak_torque_nm", Range::non_negative, false).value_or(0.0);
      l.no_load_speed_rad_s = number(t, name, "no_load_speed_rad_s", Range::non_negative, false).value_or(0.0);
      l.max_deflection_rad = number(t, name, "max_deflection_rad", Range::non_negative, false).value_or(0.0);
    };
    const std::size_t errors_before = errors_.size();
    if (m == "ideal") {
      check_keys(t, name, {"model"});
    } else if (m == "parametric") {
      std::vector<std::string_view> keys{"model", "omega_n_hz", "bandwidth_hz", "xi", "ks_nm_per_rad", "rho_per_s"};
      keys.insert(keys.end(), limit_keys.begin(), limit_keys.end());
      check_keys(t, name, keys);
      out.model = ActuatorModel::parametric;
      actuator::SeaParams& p = out.parametric.sea;
      p.xi = number(t, name, "xi", Range::positive, true).value_or(1.0);
      p.ks_nm_per_rad = number(t, name, "ks_nm_per_rad", Range::non_negative, true).value_or(0.0);
      p.rho_per_s = number(t, name, "rho_per_s", Range::non_negative, true).value_or(0.0);
      const bool has_wn = t.contains("omega_n_hz"), has_bw = t.contains("bandwidth_hz");
      if (has_wn == has_bw) {
        error(t.source(), name + ".omega_n_hz", has_wn ? "given with bandwidth_hz" : "missing",
              "exactly one of omega_n_hz and bandwidth_hz");
      } else if (has_wn) {
        p.omega_n_rad_s = hz_to_rad_s(number(t, name, "omega_n_hz", Range::positive, true).value_or(1.0));
      } else {  // the −3 dB bandwidth is Ω(ξ)·ωn (sea.hpp)
        const double bw_hz = number(t, name, "bandwidth_hz", Range::positive, true).value_or(1.0);
        p.omega_n_rad_s = hz_to_rad_s(bw_hz) / actuator::torque_bandwidth_ratio(p.xi);
      }
      read_limits(out.parametric.limits);
    } else if (m == "physical") {
      std::vector<std::string_view> keys{"model", "rotor_inertia_kg_m2", "gear_ratio", "rotor_damping_nms_per_rad",
                                         "ks_nm_per_rad", "kp", "kd", "ka", "derivative_filter_hz",
                                         "torque_loop_rate_hz"};
      keys.insert(keys.end(), limit_keys.begin(), limit_keys.end());
      check_keys(t, name, keys);
      out.model = ActuatorModel::physical;
      const double jr = number(t, name, "rotor_inertia_kg_m2", Range::positive, true).value_or(1.0);
      const double n = number(t, name, "gear_ratio", Range::positive, true).value_or(1.0);
      const double br = number(t, name, "rotor_damping_nms_per_rad", Range::non_negative, true).value_or(0.0);
      const double ks = number(t, name, "ks_nm_per_rad", Range::positive, true).value_or(1.0);
      const double kp = number(t, name, "kp", Range::positive, true).value_or(1.0);
      const double kd = number(t, name, "kd", Range::positive, true).value_or(1.0);
      const double ka = number(t, name, "ka", Range::positive, true).value_or(1.0);
      number(t, name, "torque_loop_rate_hz", Range::zero_only, false);
      out.physical.derivative_filter_hz =
          number(t, name, "derivative_filter_hz", Range::positive_or_inf, false).value_or(actuator::kNoFilter);
      if (errors_.size() == errors_before) out.physical.sea = actuator::reflect_rotor(jr, n, br, ks, kp, kd, ka, name);
      read_limits(out.physical.limits);
    } else {
      error(model->source(), name + ".model", "\"" + m + "\" is not a model", expected_model);
      return out;
    }
    // The checks that involve several keys (a line without a peak, a limited unfiltered loop).
    if (errors_.size() == errors_before) {
      try {
        out.validate(name);
      } catch (const InputError& e) {
        error_from(e, t, name);
      }
    }
    return out;
  }

  sim::ControllerSampling controller(const toml::table& t) {
    check_keys(t, "controller", {"rate_hz", "delay_samples", "encoder_counts_per_rev", "angle_noise_rad",
                                 "velocity_filter_hz"});
    sim::ControllerSampling c;
    const std::size_t errors_before = errors_.size();
    c.rate_hz = number(t, "controller", "rate_hz", Range::non_negative, false).value_or(0.0);
    const double delay = number(t, "controller", "delay_samples", Range::non_negative, false).value_or(0.0);
    if (const toml::node* d = t.get("delay_samples"); d != nullptr && (!d->is_integer() || delay > 64.0)) {
      error(d->source(), "controller.delay_samples", "not an integer in range", "an integer in [0, 64]");
    }
    c.delay_samples = static_cast<int>(delay);
    c.sensors.encoder_counts_per_rev = number(t, "controller", "encoder_counts_per_rev", Range::non_negative, false).value_or(0.0);
    c.sensors.angle_noise_rad = number(t, "controller", "angle_noise_rad", Range::non_negative, false).value_or(0.0);
    c.sensors.velocity_filter_hz = number(t, "controller", "velocity_filter_hz", Range::non_negative, false).value_or(0.0);
    if (errors_.size() == errors_before) {
      try {
        c.validate();
      } catch (const InputError& e) {
        error_from(e, t, "controller");
      }
    }
    return c;
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

}  // namespace

sim::ActuatorSet load_actuator_text(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                     ": not valid TOML: " + std::string(e.description()));
  }
  Reader reader(source);
  sim::ActuatorSet set;
  const bool has_all = root.contains("all");
  for (auto&& [key, node] : root) {
    const std::string name(key.str());
    int joint = -1;
    for (int j = 0; j < 3; ++j)
      if (sim::kJointNames[j] == name) joint = j;
    if (name == "controller") {
      if (const toml::table* t = node.as_table()) set.controller = reader.controller(*t);
      else reader.error(node.source(), name, "not a table", "a table of controller keys");
      continue;
    }
    if (name != "all" && joint < 0) {
      reader.error(key.source(), name, "unknown table", "[all], or [ankle], [knee] and optionally [hip], and [controller]");
      continue;
    }
    const toml::table* t = node.as_table();
    if (t == nullptr) {
      reader.error(node.source(), name, "not a table", "a table of actuator keys");
      continue;
    }
    if (has_all && name != "all" && name != "hip") {
      reader.error(key.source(), name, "given with [all]", "either [all] or per-joint tables for ankle and knee");
      continue;
    }
    const sim::JointActuator a = reader.joint(*t, name);
    if (name == "all") set.joints[0] = set.joints[1] = a;
    else set.joints[joint] = a;
  }
  if (!has_all) {
    for (const char* required : {"ankle", "knee"}) {
      if (!root.contains(required))
        reader.error(root.source(), required, "missing", "a table [" + std::string(required) + "] (or one [all])");
    }
  }
  if (!reader.errors().empty()) {
    std::string message;
    for (const std::string& line : reader.errors()) message.append(message.empty() ? "" : "\n").append(line);
    throw InputError(message);
  }
  return set;
}

sim::ActuatorSet load_actuator_file(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError("ACTUATOR", path.string(), "a readable actuator file (TOML)");
  std::ostringstream text;
  text << file.rdbuf();
  return load_actuator_text(text.str(), path.string());
}

}  // namespace seareq::io
