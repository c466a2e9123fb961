#include "seareq/io/trial.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::io {
namespace {

constexpr const char* kSeaAllowed =
    "omega_n_hz=W,xi=X,ks=K,rho=R with omega_n_hz > 0, xi > 0, ks >= 0, rho >= 0 (wn_hz: omega_n_hz)";

bool is_sea_key(const std::string& key) { return key == "omega_n_hz" || key == "xi" || key == "ks" || key == "rho"; }

// The config's key names; wn_hz is the older name of omega_n_hz, still accepted.
std::string canonical_sea_key(const std::string& typed) { return typed == "wn_hz" ? "omega_n_hz" : typed; }

void require(bool ok, const std::string& key, double value, const char* allowed) {
  if (!ok) throw InputError(key, format_number(value), allowed);
}

// The joints the leg has (a two-link leg has no ankle).
nlohmann::json per_joint(const sim::PerJoint& v, int links, bool with_hip = true) {
  nlohmann::json j;
  for (int i = 0; i < 3; ++i) {
    if ((i == 2 && !with_hip) || !sim::has_joint(links, i)) continue;
    j[std::string(sim::kJointNames[i])] = v[i];
  }
  return j;
}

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

nlohmann::json leg_json(const sim::IdealLegTrial& t, int links) {
  nlohmann::json j;
  j["status"] = std::string(sim::to_string(t.status));
  j["r_reach_min"] = t.r_reach_min_m;
  if (t.status == sim::LegStatus::ok) {
    j["stance_time"] = t.stance_time_s;
    j["peak_torque_nm"] = per_joint(t.envelope.peak_torque_nm, links);
    j["rms_torque_nm"] = per_joint(t.envelope.rms_torque_nm, links);
    j["peak_speed_rad_s"] = per_joint(t.envelope.peak_speed_rad_s, links, false);
    j["peak_power_w"] = per_joint(t.envelope.peak_power_w, links);
  }
  return j;
}

// sea_trial is null when the ideal leg was not ok (the SEA leg then does not run).
nlohmann::json sea_json(const sim::SeaLegTrial* t, const actuator::SeaParams& params, int links) {
  nlohmann::json j;
  j["bandwidth_hz"] = actuator::torque_bandwidth_hz(params);
  if (t == nullptr) {
    j["status"] = "not_run";
    return j;
  }
  j["status"] = std::string(sim::to_string(t->status));
  j["rmse_m"] = t->rmse_m;
  if (t->status != sim::SeaStatus::ok) j["t_failed"] = t->t_failed_s;
  j["peak_torque_nm"] = {{"knee", t->peak_torque_knee_nm}};
  if (sim::has_joint(links, 0)) j["peak_torque_nm"]["ankle"] = t->peak_torque_ankle_nm;
  return j;
}

}  // namespace

actuator::SeaParams parse_sea_spec(const std::string& spec) {
  std::map<std::string, double> values;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--sea", spec, kSeaAllowed);
    const std::string typed = item.substr(0, eq), text = item.substr(eq + 1), key = canonical_sea_key(typed);
    if (!is_sea_key(key)) throw InputError("--sea key '" + typed + "'", spec, kSeaAllowed);
    if (values.contains(key)) throw InputError("--sea " + typed, spec, "each key given once");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
      throw InputError("--sea " + typed, text.empty() ? "(empty)" : text, "a number");
    values[key] = value;
  }
  return checked_sea_params(values, "--sea", spec);
}

actuator::SeaParams checked_sea_params(const std::map<std::string, double>& given, const std::string& flag,
                                       const std::string& shown) {
  std::map<std::string, double> values;
  for (const auto& [typed, value] : given) {
    const std::string key = canonical_sea_key(typed);
    if (values.contains(key)) throw InputError(flag + " " + typed, shown, "each key given once (wn_hz is omega_n_hz)");
    values[key] = value;
  }
  for (const auto& [key, value] : values) {
    if (!is_sea_key(key)) throw InputError(flag + " key '" + key + "'", shown, kSeaAllowed);
    if (!std::isfinite(value)) throw InputError(flag + " " + key, format_number(value), "a number");
  }
  for (const char* key : {"omega_n_hz", "xi", "ks", "rho"}) {
    if (!values.contains(key)) throw InputError(flag + " " + std::string(key), "(missing)", kSeaAllowed);
  }
  // Ranges checked here so the message names the key the user typed (SeaParams::validate names its fields).
  auto check = [&](const char* key, bool ok, const char* range) { require(ok, flag + " " + key, values.at(key), range); };
  check("omega_n_hz", values.at("omega_n_hz") > 0.0, "omega_n_hz (wn_hz) > 0 Hz");
  check("xi", values.at("xi") > 0.0, "xi > 0");
  check("ks", values.at("ks") >= 0.0, "ks >= 0 N*m/rad");
  check("rho", values.at("rho") >= 0.0, "rho >= 0 1/s");
  const actuator::SeaParams params{hz_to_rad_s(values.at("omega_n_hz")), values.at("xi"), values.at("ks"), values.at("rho")};
  params.validate(flag);
  return params;
}

void validate_touchdown(double l0_m, double u_m_s, double v_m_s, double theta0_deg,
                        const std::array<std::string, 4>& keys) {
  require(std::isfinite(l0_m) && l0_m > 0.0, keys[0], l0_m, "a leg length > 0 m");
  require(std::isfinite(u_m_s), keys[1], u_m_s, "a finite speed in m/s");
  require(std::isfinite(v_m_s), keys[2], v_m_s, "a finite speed in m/s");
  require(std::isfinite(theta0_deg) && std::fabs(theta0_deg) < 90.0, keys[3], theta0_deg,
          "an angle from the vertical with |theta0| < 90 deg");
}

TrialRun run_trial(const sim::LegSetup& setup, const slip::ShootingOptions& shooting, const slip::SlipParams& params,
                   const std::optional<sim::SeaConfig>& sea) {
  TrialRun run;
  run.links = setup.chain.link_count();
  run.slip = slip::shoot_k(params, shooting);
  // Without a gait the ideal leg returns at once, with the posture rule's reach (as in samples.csv).
  run.ideal = sim::run_ideal_leg(setup, params, run.slip);
  if (sea) {
    run.sea_params = sea->knee;
    if (run.slip.status == slip::SlipStatus::ok && run.ideal.status == sim::LegStatus::ok)
      run.sea = sim::run_sea_leg(setup, *sea, params, run.slip, run.ideal, /*detailed=*/true);
  }
  return run;
}

nlohmann::json trial_json(const TrialRun& run) {
  nlohmann::json out;
  out["slip"] = slip_json(run.slip);
  if (run.slip.status == slip::SlipStatus::ok) {
    out["leg"] = leg_json(run.ideal, run.links);
  } else {  // no gait to perform: the later stages are there, marked as not run (as in samples.csv)
    out["leg"] = {{"status", "not_run"}, {"r_reach_min", run.ideal.r_reach_min_m}};
  }
  if (run.sea_params) out["sea"] = sea_json(run.sea ? &*run.sea : nullptr, *run.sea_params, run.links);
  return out;
}

void write_trajectory_csv(std::ostream& out, const TrialRun& run) {
  out << "t_s,hip_x_m,hip_y_m,phi_foot_rad,phi_shin_rad,phi_thigh_rad,"
         "rate_ankle_rad_s,rate_knee_rad_s,rate_hip_rad_s,tau_ankle_nm,tau_knee_nm,tau_hip_nm";
  const sim::SeaLegTrial* sea = run.sea ? &*run.sea : nullptr;
  const bool with_sea = sea != nullptr && !sea->trajectory.empty();
  if (with_sea) out << ",sea_hip_x_m,sea_hip_y_m,sea_tau_ankle_nm,sea_tau_knee_nm";
  out << '\n';
  if (run.slip.status != slip::SlipStatus::ok) return;
  const sim::IdealLegTrial& ideal = run.ideal;
  for (std::size_t i = 0; i < ideal.trajectory.size(); ++i) {
    const sim::LegSample& s = ideal.trajectory[i];
    out << format_number(s.t_s) << ',' << format_number(s.hip_x_m) << ',' << format_number(s.hip_y_m);
    // A joint (or, for phi, the foot) the leg does not have: an empty cell.
    const auto cells = [&](const std::array<double, 3>& values) {
      for (int k = 0; k < 3; ++k) out << ',' << (sim::has_joint(run.links, k) ? format_number(values[k]) : "");
    };
    cells(s.phi_rad);
    cells(s.joint_rate_rad_s);
    cells(s.torque_nm);
    if (with_sea && i < sea->trajectory.size()) {
      const sim::SeaLegSample& e = sea->trajectory[i];
      out << ',' << format_number(e.hip_x_m) << ',' << format_number(e.hip_y_m) << ','
          << (sim::has_joint(run.links, 0) ? format_number(e.tau_ankle_nm) : "") << ',' << format_number(e.tau_knee_nm);
    }
    out << '\n';
  }
}

}  // namespace seareq::io
