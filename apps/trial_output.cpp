#include "trial_output.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::app {

actuator::SeaParams parse_sea_spec(const std::string& spec) {
  const char* allowed = "omega_n_hz=W,xi=X,ks=K,rho=R with omega_n_hz > 0, xi > 0, ks >= 0, rho >= 0 (wn_hz: omega_n_hz)";
  std::map<std::string, double> values;
  std::map<std::string, std::string> typed_as;  // the name the user typed, for the messages
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--sea", spec, allowed);
    // The config's key names (omega_n_hz); wn_hz is the older name, still accepted.
    const std::string typed = item.substr(0, eq), text = item.substr(eq + 1);
    const std::string key = typed == "wn_hz" ? "omega_n_hz" : typed;
    if (key != "omega_n_hz" && key != "xi" && key != "ks" && key != "rho")
      throw InputError("--sea key '" + typed + "'", spec, allowed);
    if (values.contains(key)) throw InputError("--sea " + typed, spec, "each key given once");
    typed_as[key] = typed;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
      throw InputError("--sea " + typed, text.empty() ? "(empty)" : text, "a number");
    values[key] = value;
  }
  for (const char* key : {"omega_n_hz", "xi", "ks", "rho"}) {
    if (!values.contains(key)) throw InputError("--sea " + std::string(key), "(missing)", allowed);
  }
  // Ranges checked here so the message names the key the user typed (SeaParams::validate names its fields).
  auto require = [&](const char* key, bool ok, const char* range) {
    if (!ok) throw InputError("--sea " + typed_as[key], format_number(values[key]), range);
  };
  require("omega_n_hz", values["omega_n_hz"] > 0.0, "omega_n_hz (wn_hz) > 0 Hz");
  require("xi", values["xi"] > 0.0, "xi > 0");
  require("ks", values["ks"] >= 0.0, "ks >= 0 N*m/rad");
  require("rho", values["rho"] >= 0.0, "rho >= 0 1/s");
  const actuator::SeaParams params{hz_to_rad_s(values["omega_n_hz"]), values["xi"], values["ks"], values["rho"]};
  params.validate("--sea");
  return params;
}

namespace {

nlohmann::json per_joint(const sim::PerJoint& v, bool with_hip = true) {
  nlohmann::json j;
  for (int i = 0; i < 3; ++i) {
    if (i == 2 && !with_hip) continue;
    j[std::string(sim::kJointNames[i])] = v[i];
  }
  return j;
}

}  // namespace

nlohmann::json slip_json(const slip::SlipRecord& r) {
  nlohmann::json j;
  j["status"] = std::string(slip::to_string(r.status));
  j["roots"] = r.roots;
  if (r.status == slip::SlipStatus::ok) {
    j["k_opt"] = r.k_opt_n_per_m;
    j["stance_time"] = r.stance_time_s;
    j["r_min"] = r.r_min_m;
    j["t_r_min"] = r.t_r_min_s;
    j["y_mid"] = r.y_mid_m;
    j["vaulting"] = r.vaulting;
    j["compressions"] = r.compressions;
    j["symmetry_error"] = r.symmetry_error;
    j["liftoff"] = {{"theta_deg", rad_to_deg(r.liftoff.theta_rad)}, {"u", r.liftoff.u_m_s}, {"v", r.liftoff.v_m_s}};
  }
  return j;
}

nlohmann::json leg_json(const sim::IdealLegTrial& t) {
  nlohmann::json j;
  j["status"] = std::string(sim::to_string(t.status));
  j["r_reach_min"] = t.r_reach_min_m;
  if (t.status == sim::LegStatus::ok) {
    j["stance_time"] = t.stance_time_s;
    j["peak_torque_nm"] = per_joint(t.envelope.peak_torque_nm);
    j["rms_torque_nm"] = per_joint(t.envelope.rms_torque_nm);
    j["peak_speed_rad_s"] = per_joint(t.envelope.peak_speed_rad_s, false);
    j["peak_power_w"] = per_joint(t.envelope.peak_power_w);
  }
  return j;
}

nlohmann::json sea_json(const sim::SeaLegTrial* t, const actuator::SeaParams& params) {
  nlohmann::json j;
  j["bandwidth_hz"] = actuator::torque_bandwidth_hz(params);
  if (t == nullptr) {
    j["status"] = "not_run";
    return j;
  }
  j["status"] = std::string(sim::to_string(t->status));
  j["rmse_m"] = t->rmse_m;
  if (t->status != sim::SeaStatus::ok) j["t_failed"] = t->t_failed_s;
  j["peak_torque_nm"] = {{"ankle", t->peak_torque_ankle_nm}, {"knee", t->peak_torque_knee_nm}};
  return j;
}

void write_trajectory_csv(std::ostream& out, const sim::IdealLegTrial* ideal, const sim::SeaLegTrial* sea) {
  out << "t_s,hip_x_m,hip_y_m,phi_foot_rad,phi_shin_rad,phi_thigh_rad,"
         "rate_ankle_rad_s,rate_knee_rad_s,rate_hip_rad_s,tau_ankle_nm,tau_knee_nm,tau_hip_nm";
  const bool with_sea = sea != nullptr && !sea->trajectory.empty();
  if (with_sea) out << ",sea_hip_x_m,sea_hip_y_m,sea_tau_ankle_nm,sea_tau_knee_nm";
  out << '\n';
  if (ideal == nullptr) return;
  for (std::size_t i = 0; i < ideal->trajectory.size(); ++i) {
    const sim::LegSample& s = ideal->trajectory[i];
    out << format_number(s.t_s) << ',' << format_number(s.hip_x_m) << ',' << format_number(s.hip_y_m);
    for (double v : s.phi_rad) out << ',' << format_number(v);
    for (double v : s.joint_rate_rad_s) out << ',' << format_number(v);
    for (double v : s.torque_nm) out << ',' << format_number(v);
    if (with_sea && i < sea->trajectory.size()) {
      const sim::SeaLegSample& e = sea->trajectory[i];
      out << ',' << format_number(e.hip_x_m) << ',' << format_number(e.hip_y_m) << ','
          << format_number(e.tau_ankle_nm) << ',' << format_number(e.tau_knee_nm);
    }
    out << '\n';
  }
}

}  // namespace seareq::app
