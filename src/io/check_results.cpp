#include "seareq/io/check_results.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/io/input_file.hpp"
#include "seareq/io/results.hpp"

namespace seareq::io {
namespace {

double rad_s_to_hz(double omega) { return omega / (2.0 * std::numbers::pi); }

// The Eq. 10 point a joint's actuator corresponds to (its own, or a physical SEA's Eqs. 6–9).
std::optional<actuator::SeaParams> parametric_point(const sim::JointActuator& a) {
  if (a.model == sim::ActuatorModel::parametric) return a.parametric.sea;
  if (a.model == sim::ActuatorModel::physical) return actuator::equivalent_parametric(a.physical).params;
  return std::nullopt;
}

nlohmann::json point_json(const actuator::SeaParams& p) {
  return {{"omega_n_hz", rad_s_to_hz(p.omega_n_rad_s)},
          {"xi", p.xi},
          {"ks", p.ks_nm_per_rad},
          {"rho", p.rho_per_s},
          {"bandwidth_hz", actuator::torque_bandwidth_hz(p)}};
}

nlohmann::json limits_json(const actuator::ActuatorLimits& l) {
  return {{"peak_torque_nm", l.peak_torque_nm},
          {"no_load_speed_rad_s", l.no_load_speed_rad_s},
          {"max_deflection_rad", l.max_deflection_rad}};
}

}  // namespace

nlohmann::json check_margins(const sim::ActuatorSet& actuators, const nlohmann::json& requirements, int links) {
  nlohmann::json out = nlohmann::json::object();
  for (int j = 0; j < 3; ++j) {
    if (!sim::has_joint(links, j)) continue;  // a two-link leg's ankle: no SEA there
    const auto point = parametric_point(actuators.joints[j]);
    if (!point) continue;
    const nlohmann::json values = point_json(*point);
    for (const char* key : {"omega_n_hz", "xi", "ks", "rho"}) {
      if (!requirements.contains(key)) continue;
      const nlohmann::json& r = requirements[key];
      const double value = values[key].get<double>();
      nlohmann::json m = {{"actuator", value}};
      if (r.contains("min")) {
        const double bound = r["min"].get<double>();
        m["required_min"] = bound;
        m["margin"] = value / bound;
        m["meets"] = value >= bound;
      } else if (r.contains("max")) {
        const double bound = r["max"].get<double>();
        m["required_max"] = bound;
        // An actuator value of 0 meets any maximum; its margin would be infinite, which JSON cannot carry.
        if (value > 0.0) m["margin"] = bound / value;
        m["meets"] = value <= bound;
      }
      out[std::string(sim::kJointNames[j])][key] = m;
    }
  }
  return out;
}

namespace {

constexpr int kUsageCount = 7;
const char* kUsageColumns[kUsageCount] = {"peak_motor_torque_nm", "peak_motor_speed_rad_s", "peak_deflection_rad",
                                          "peak_spring_torque_nm", "rms_spring_torque_nm", "peak_torque_limited_s",
                                          "torque_speed_limited_s"};

std::array<double, kUsageCount> usage_values(const sim::JointUsage& u) {
  return {u.peak_motor_torque_nm, u.peak_motor_speed_rad_s, u.peak_deflection_rad, u.peak_spring_torque_nm,
          u.rms_spring_torque_nm, u.peak_torque_s, u.torque_speed_s};
}

}  // namespace

namespace {

// requirements.json is input here: every value the check uses is checked, a wrong one named (exit status 2).
[[noreturn]] void refuse_study(const std::filesystem::path& file, const std::string& what) {
  throw InputError("--study", file.string(), "requirements.json as `seareq run` writes it; " + what);
}

// The SEA parameters' bounds (check_margins reads them): each {"min": x} or {"max": x} with x finite and > 0.
void check_requirement_bounds(const nlohmann::json& requirements, const std::filesystem::path& file) {
  if (!requirements.is_object()) refuse_study(file, "'requirements' is not an object");
  for (const char* key : {"omega_n_hz", "xi", "ks", "rho"}) {
    if (!requirements.contains(key)) continue;
    const nlohmann::json& r = requirements[key];
    if (!r.is_object()) refuse_study(file, std::string("requirements.") + key + " is not an object");
    for (const char* side : {"min", "max"}) {
      if (!r.contains(side)) continue;
      const nlohmann::json& v = r[side];
      if (!v.is_number() || !std::isfinite(v.get<double>()) || !(v.get<double>() > 0.0))
        refuse_study(file, std::string("requirements.") + key + "." + side + " is " + v.dump() +
                               ", not a finite number > 0");
    }
  }
}

}  // namespace

StudyRequirements read_study_requirements(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "requirements.json";
  constexpr std::uintmax_t kMaxBytes = 256u << 20;  // the largest study's requirements.json is a few MB
  std::string why;
  const std::optional<std::string> text = read_input_file(file, kMaxBytes, why);
  if (!text) {
    throw InputError("--study", dir.string(),
                     "a results directory of `seareq run` (with requirements.json); " + file.string() + ": " + why);
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception&) {
    throw InputError("--study", file.string(), "a readable requirements.json");
  }
  StudyRequirements out;
  const nlohmann::json* last = nullptr;
  if (j.is_object() && j.contains("rounds") && j["rounds"].is_array()) {
    for (const nlohmann::json& r : j["rounds"]) {
      if (!r.is_object() || !r.contains("ran") || r["ran"] != true) continue;
      if (r.contains("criterion") && r["criterion"].is_object() && r["criterion"].contains("threshold_m")) last = &r;
    }
  }
  if (last == nullptr) throw InputError("--study", dir.string(), "a study with a round that ran");
  const nlohmann::json& criterion = (*last)["criterion"];
  const nlohmann::json& threshold = criterion["threshold_m"];
  // A criterion's RMSE bound is at most 1 m (a leg length; criterion.value of rmse_m): anything else is no
  // threshold a study can have written.
  if (!threshold.is_number() || !(threshold.get<double>() > 0.0) || !(threshold.get<double>() <= 1.0))
    refuse_study(file, "the last round's criterion.threshold_m is " + threshold.dump() + ", not a number in (0, 1] m");
  const auto text_of = [&](const nlohmann::json& object, const char* key, const char* absent) {
    if (!object.contains(key)) return std::string(absent);
    if (!object[key].is_string()) refuse_study(file, std::string("'") + key + "' of the last round is not a string");
    return object[key].get<std::string>();
  };
  out.threshold_m = threshold.get<double>();
  out.threshold_source =
      "study " + dir.string() + ", round " + text_of(*last, "name", "?") + " (" + text_of(criterion, "kind", "?") + ")";
  const std::string statistic = text_of(criterion, "statistic", "pooled");
  bool known = false;
  for (study::Statistic s : {study::Statistic::pooled, study::Statistic::p95, study::Statistic::max}) {
    if (statistic != study::to_string(s)) continue;
    out.statistic = s;
    known = true;
  }
  if (!known) refuse_study(file, "criterion.statistic '" + statistic + "' is not pooled, p95 or max");
  out.requirements = j.contains("requirements") ? j["requirements"] : nlohmann::json::object();
  check_requirement_bounds(out.requirements, file);
  return out;
}

nlohmann::json actuators_json(const sim::ActuatorSet& actuators, int links) {
  nlohmann::json out = nlohmann::json::object();
  for (int j = 0; j < 3; ++j) {
    if (!sim::has_joint(links, j)) continue;  // a two-link leg has no ankle for an [all] table to stand for
    const sim::JointActuator& a = actuators.joints[j];
    nlohmann::json aj = {{"model", std::string(sim::to_string(a.model))}};
    if (a.model == sim::ActuatorModel::parametric) {
      aj["parameters"] = point_json(a.parametric.sea);
      aj["limits"] = limits_json(a.parametric.limits);
    } else if (a.model == sim::ActuatorModel::physical) {
      const actuator::PhysicalSea& s = a.physical.sea;
      aj["parameters"] = {{"jm_kg_m2", s.jm_kg_m2},         {"bm_nms_per_rad", s.bm_nms_per_rad},
                          {"ks_nm_per_rad", s.ks_nm_per_rad}, {"kp", s.kp},
                          {"kd", s.kd},                     {"ka", s.ka}};
      // JSON has no infinity, and a number is never null: an unfiltered derivative (derivative_filter_hz = inf in
      // the actuator file) is "derivative_filter": "none" with no corner; a filtered one names its corner.
      const bool filtered = std::isfinite(a.physical.derivative_filter_hz);
      aj["parameters"]["derivative_filter"] = filtered ? "first_order" : "none";
      if (filtered) aj["parameters"]["derivative_filter_hz"] = a.physical.derivative_filter_hz;
      aj["parameters"]["torque_loop_rate_hz"] = a.physical.torque_loop_rate_hz;
      aj["parameters"]["deflection_counts_per_rev"] = a.physical.deflection_counts_per_rev;
      aj["parameters"]["torque_noise_nm"] = a.physical.torque_noise_nm;
      aj["limits"] = limits_json(a.physical.limits);
      const actuator::Equivalent eq = actuator::equivalent_parametric(a.physical);
      aj["equivalent"] = point_json(eq.params);
      aj["warnings"] = eq.warnings;
    }
    out[std::string(sim::kJointNames[j])] = aj;
  }
  return out;
}

void write_check(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                 const std::optional<StudyRequirements>& study, const std::filesystem::path& dir,
                 const nlohmann::json& lookup_margins) {
  std::filesystem::create_directories(dir);
  nlohmann::json j;
  const int links = result.links;
  j["actuators"] = actuators_json(actuators, links);
  j["threshold_m"] = result.threshold_m;
  j["threshold_source"] = result.threshold_source;
  j["pooled_rmse_m"] = result.pooled_rmse_m;
  j["statistic"] = std::string(study::to_string(result.statistic));
  j["statistic_m"] = result.statistic_m;
  j["pass"] = result.pass;
  j["verdict"] = study::check_verdict(result);
  j["gaits"] = {{"checked", result.n_gaits}, {"pass", result.n_pass}, {"fail", result.n_gaits - result.n_pass}};
  j["reasons"] = result.reason_counts;
  if (study) j["margins"] = check_margins(actuators, study->requirements, links);
  if (!lookup_margins.is_null()) j["lookup_margins"] = lookup_margins;
  nlohmann::json rows = nlohmann::json::array();
  for (const study::GaitCheck& g : result.gaits) {
    nlohmann::json row = {{"id", g.id},         {"status", std::string(sim::to_string(g.status))},
                          {"rmse_m", g.rmse_m}, {"pass", g.pass},
                          {"reason", g.reason}, {"stance_time_s", g.stance_time_s}};
    for (int k = 0; k < 3; ++k) {
      if (!sim::has_joint(links, k)) continue;
      const auto values = usage_values(g.usage[k]);
      for (int c = 0; c < kUsageCount; ++c) row[std::string(sim::kJointNames[k])][kUsageColumns[c]] = values[c];
    }
    rows.push_back(row);
  }
  j["per_gait"] = rows;
  // The envelope a motor is chosen by, per SEA joint over the gaits whose run completed.
  const study::ActuatorEnvelope env = study::actuator_envelope(result.gaits);
  for (int k = 0; k < 3; ++k) {
    if (actuators.joints[k].model == sim::ActuatorModel::ideal || !sim::has_joint(links, k)) continue;
    nlohmann::json e;
    const auto values = usage_values(env.max[k]);
    for (int c = 0; c < kUsageCount; ++c) e[kUsageColumns[c]] = values[c];
    e["peak_motor_torque_gait"] = env.peak_motor_torque_gait[k];
    j["envelope"][std::string(sim::kJointNames[k])] = e;
  }
  // Through write_file_atomically: a write that fails (a full disk) is an EnvironmentError naming the file, never
  // a file cut short (a buffered ofstream's failure at close went unseen).
  write_file_atomically(dir / "check.json", j.dump(2) + "\n");

  std::ostringstream csv;
  csv << "id,status,rmse_m,pass,reason,stance_time_s";
  for (int k = 0; k < 3; ++k)
    for (const char* c : kUsageColumns) csv << ',' << sim::kJointNames[k] << '_' << c;
  csv << '\n';
  for (const study::GaitCheck& g : result.gaits) {
    csv << g.id << ',' << sim::to_string(g.status) << ',' << format_number(g.rmse_m) << ','
        << (g.pass ? "true" : "false") << ',' << g.reason << ',' << format_number(g.stance_time_s);
    // A joint the leg does not have (a two-link leg's ankle): empty cells, as samples.csv leaves them.
    for (int k = 0; k < 3; ++k)
      for (double v : usage_values(g.usage[k])) csv << ',' << (sim::has_joint(links, k) ? format_number(v) : "");
    csv << '\n';
  }
  write_file_atomically(dir / "check.csv", csv.str());
}

}  // namespace seareq::io
