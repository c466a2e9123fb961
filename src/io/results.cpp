#include "seareq/io/results.hpp"

#include "seareq/study/envelope.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/study/envelope.hpp"

namespace seareq::io {
namespace {

using study::RoundParam;
using study::SeaParam;
using study::StudyConfig;

std::string num(double v) { return format_number(v); }

// A swept key is named by its path ("actuator.knee.peak_torque_nm"), a SEA parameter by its symbol.
std::string symbol(const StudyConfig& c, RoundParam rp) {
  if (!rp.is_sea()) return study::key_of(c, rp);
  switch (rp.sea()) {
    case SeaParam::omega_n: return "ωn";
    case SeaParam::xi: return "ξ";
    case SeaParam::ks: return "Ks";
    case SeaParam::rho: return "ρ";
  }
  return "?";
}

std::string unit(const StudyConfig& c, RoundParam rp) {  // " Hz", "" for none
  const std::string u = study::unit_of(c, rp);
  return u.empty() ? u : " " + u;
}

std::string fixed_precision(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

nlohmann::json corner_json(const study::Corner& c, const study::RoundResult& r, const StudyConfig& config) {
  return {{study::key_of(config, r.spec.x.param), c.x},
          {study::key_of(config, r.spec.y.param), c.y},
          {"worst_rmse_m", c.worst_rmse_m},
          {"demand", c.demand}};
}

}  // namespace

std::vector<ParameterRequirement> final_requirements(const study::StudyResult& result) {
  std::vector<ParameterRequirement> out;
  for (int index = 0; index < study::param_count(result.config); ++index) {
    const RoundParam p(index);
    if (const study::RoundResult* r = study::requirement_round(result, p)) {
      const study::FrontierLine& line = r->frontier[static_cast<std::size_t>(r->point.line)];
      const study::Demanding d = result.config.demanding[static_cast<int>(p)];
      ParameterRequirement req;
      req.param = p;
      req.direction = d;
      req.bound = r->point.values[static_cast<int>(p)];
      req.round = r->spec.name;
      req.at = r->point.values;
      const bool is_bound = line.param == p;
      req.refined = is_bound && line.refined();
      req.grid = req.refined ? line.grid_holding : req.bound;
      const study::Axis& axis = r->spec.x.param == p ? r->spec.x : r->spec.y;
      const double least = d == study::Demanding::higher ? axis.min.value : axis.max.value;
      req.edge = !req.refined && req.bound == least;
      if (req.refined && !std::isnan(line.ci95_lo)) req.ci95 = std::array<double, 2>{line.ci95_lo, line.ci95_hi};
      if (req.refined) req.bound_for_any = r->point.bound_for_any;
      if (p == RoundParam(SeaParam::omega_n)) {
        // The bandwidth depends on ξ too: take the ξ that holds at this point.
        const double ratio = actuator::torque_bandwidth_ratio(r->point.values[1]);
        req.bandwidth_hz = ratio * req.bound;
        if (req.ci95) req.bandwidth_ci95 = std::array<double, 2>{ratio * (*req.ci95)[0], ratio * (*req.ci95)[1]};
      }
      out.push_back(req);
    }
  }
  return out;
}

namespace {

std::string value_with_unit(const StudyConfig& c, RoundParam p, double v) { return fixed_precision(v, 4) + unit(c, p); }

std::string range_text(const StudyConfig& c, const study::Axis& a) {
  return std::string("[") + fixed_precision(a.min.value, 6) + ", " + fixed_precision(a.max.value, 6) + "]" + unit(c, a.param);
}

const study::Axis& axis_of(const study::RoundSpec& spec, RoundParam p) { return spec.x.param == p ? spec.x : spec.y; }

std::string op(study::Demanding d) { return d == study::Demanding::higher ? " ≥ " : " ≤ "; }

// "ωn ≥ 46.5 Hz [45.9, 47.1]" for a refined crossing, "no bound on ωn within [10, 60] Hz" for an edge.
std::string bound_text(const study::FrontierLine& line, const study::RoundSpec& spec, const StudyConfig& c, double xi) {
  const auto& demanding = c.demanding;
  const RoundParam p = line.param;
  if (!line.refined()) return std::string("no bound on ") + symbol(c, p) + " within " + range_text(c, axis_of(spec, p));
  std::string s = symbol(c, p) + op(demanding[static_cast<int>(p)]) + value_with_unit(c, p, line.crossing);
  if (!std::isnan(line.ci95_lo)) s += std::string(" [") + fixed_precision(line.ci95_lo, 4) + ", " + fixed_precision(line.ci95_hi, 4) + "]";
  if (p == RoundParam(SeaParam::omega_n))
    s += std::string(" (bandwidth") + op(demanding[0]) + fixed_precision(actuator::torque_bandwidth_ratio(xi) * line.crossing, 4) + " Hz)";
  return s;
}

// ξ on a line of round r (fixed or swept), for the bandwidth.
double xi_on(const study::RoundResult& r, const study::FrontierLine& line) {
  if (line.fixed_param == RoundParam(SeaParam::xi)) return line.fixed_value;
  for (const study::FixedValue& f : r.spec.fixed)
    if (f.param == SeaParam::xi) return f.value.value;
  return r.point.values[1];  // ξ varies along the line: the point's
}

std::string fixed_text(const study::RoundResult& r, const StudyConfig& c) {
  std::string s;
  for (const study::FixedValue& f : r.spec.fixed)
    s.append(s.empty() ? "" : ", ").append(symbol(c, f.param)).append(" = ").append(value_with_unit(c, f.param, f.value.value));
  return s;
}

// One round's requirement: the bound, the condition on the other swept parameter, the fixed values.
std::string round_statement(const study::RoundResult& r, const StudyConfig& c) {
  const auto& demanding = c.demanding;
  const study::FrontierLine& line = r.frontier[static_cast<std::size_t>(r.point.line)];
  const RoundParam q = line.fixed_param;
  const study::Axis& qa = axis_of(r.spec, q);
  const double least_q = demanding[static_cast<int>(q)] == study::Demanding::higher ? qa.min.value : qa.max.value;
  std::string s = bound_text(line, r.spec, c, xi_on(r, line));
  const std::string any_q = std::string("for any ") + symbol(c, q) + " in " + range_text(c, qa);
  if (!line.refined()) {
    s += line.fixed_value == least_q ? std::string(" and no bound on ") + symbol(c, q) + " within " + range_text(c, qa)
                                     : std::string(" at ") + symbol(c, q) + " = " + value_with_unit(c, q, line.fixed_value);
  } else if (line.fixed_value == least_q && r.point.bound_for_any &&
             std::fabs(*r.point.bound_for_any - line.crossing) <= 1e-3 * std::fabs(line.crossing)) {
    s += " " + any_q;
  } else {
    s += std::string(" at ") + symbol(c, q) + " = " + value_with_unit(c, q, line.fixed_value);
    if (r.point.bound_for_any)
      s += std::string(" (") + any_q + ": " + symbol(c, line.param) + op(demanding[static_cast<int>(line.param)]) +
           value_with_unit(c, line.param, *r.point.bound_for_any) + ")";
    else
      s += std::string(" (at some ") + symbol(c, q) + " in " + range_text(c, qa) + " no " + symbol(c, line.param) +
           " in range suffices)";
  }
  return s + " — at " + fixed_text(r, c);
}

}  // namespace

std::string requirement_statement(const study::StudyResult& result) {
  std::vector<std::string> rounds_used;
  for (const ParameterRequirement& p : final_requirements(result))
    if (std::find(rounds_used.begin(), rounds_used.end(), p.round) == rounds_used.end()) rounds_used.push_back(p.round);
  std::string s;
  for (const study::RoundResult& r : result.rounds) {
    if (std::find(rounds_used.begin(), rounds_used.end(), r.spec.name) == rounds_used.end()) continue;
    s.append(s.empty() ? "" : "; ").append(round_statement(r, result.config));
  }
  for (const study::RoundResult& r : result.rounds) {
    if (!r.ran) s += (s.empty() ? "" : "; ") + std::string("round ") + r.spec.name + " skipped: " + r.skipped_because;
    else if (r.design) continue;  // a leg-design round reports per leg (round-<name>.csv), not a requirement
    else if (r.point.line < 0)
      s += (s.empty() ? "" : "; ") + std::string("round ") + r.spec.name +
           ": the criterion holds on no grid line up to its demanding end";
  }
  return s.empty() ? "no requirement: the study has no rounds" : s;
}

std::string summary_statement(const study::StudyResult& result) {
  std::string s = "requirement: " + requirement_statement(result) + "\n";
  for (const study::RoundResult& r : result.rounds)
    if (r.spec.lookup) s += "lookup " + lookup_statement(r, result.config) + "\n";
  return s;
}

std::string study_status(const study::StudyResult& result) {
  const auto ok = result.leg_counts.find("ok");
  if (ok == result.leg_counts.end() || ok->second == 0) return "no_feasible_sample";
  for (const study::RoundResult& r : result.rounds)
    if (!r.design && (!r.ran || r.point.line < 0)) return "no_admissible_point";  // no grid line has a bound
  return "ok";
}

std::string lookup_statement(const study::RoundResult& r, const StudyConfig& c) {
  if (!r.ran || r.frontier.empty()) return "round " + r.spec.name + ": not run";
  const RoundParam p = r.spec.x.param, q = r.spec.y.param;
  std::string s = "round " + r.spec.name + ", " + symbol(c, p) + " against " + symbol(c, q) + ":";
  for (const study::FrontierLine& line : r.frontier) {
    if (line.param != p) continue;
    s += std::string("\n  ") + symbol(c, q) + " = " + value_with_unit(c, q, line.fixed_value) + ": ";
    if (line.refined()) s += bound_text(line, r.spec, c, xi_on(r, line));
    else if (line.status == study::LineStatus::holds_everywhere)
      s += std::string("no bound on ") + symbol(c, p) + " within " + range_text(c, r.spec.x);
    else s += std::string("no ") + symbol(c, p) + " within " + range_text(c, r.spec.x) + " suffices";
    if (line.status == study::LineStatus::crossed_more_than_once) s += " (crosses more than once)";
  }
  return s + "\n  at " + fixed_text(r, c);
}

namespace {

std::string uncrossed_reason(const study::FrontierLine& line, const study::RoundResult& r, const StudyConfig& c,
                             double threshold_m, int ok_samples);

// Numbers are numbers (issue 12): a value that does not exist is left out, never written as null, and a sibling
// says so: `crossed` false and `why` (the terminal's reason) for a line without a crossing; a ci95 is absent
// when the round's bootstrap_resamples is 0.
void put_crossing(nlohmann::json& j, const study::FrontierLine& l, const char* crossing_key,
                  const study::RoundResult& r, const StudyConfig& c) {
  j["crossed"] = l.refined();
  if (l.refined()) {
    j[crossing_key] = l.crossing;
    if (!std::isnan(l.ci95_lo)) j["ci95"] = {l.ci95_lo, l.ci95_hi};
  } else {
    const int ok_samples = r.grid.empty() ? 0 : r.grid.front().n_ok + r.grid.front().n_failed;
    j["why"] = uncrossed_reason(l, r, c, r.requirement.threshold_m, ok_samples);
  }
}

// Every round parameter's value at a point, by key (the swept keys after the four SEA parameters).
nlohmann::json values_json(const study::PointValues& v, const StudyConfig& c,
                           std::optional<RoundParam> skip = std::nullopt) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < study::param_count(c); ++k)
    if (RoundParam(k) != skip) j[study::key_of(c, RoundParam(k))] = v[static_cast<std::size_t>(k)];
  return j;
}

nlohmann::json frontier_json(const study::RoundResult& r, const StudyConfig& c) {
  nlohmann::json lines = nlohmann::json::array();
  for (const study::FrontierLine& l : r.frontier) {
    nlohmann::json flagged = nlohmann::json::array();
    for (const study::LineEvaluation& e : l.points)
      if (e.decided_by_failed) flagged.push_back({{"value", e.value}, {"failed_ids", e.failed_ids}});
    nlohmann::json line = {{"param", study::key_of(c, l.param)},
                           {"fixed_param", study::key_of(c, l.fixed_param)},
                           {"fixed_value", l.fixed_value},
                           {"status", std::string(study::to_string(l.status))},
                           {"decided_by_failed_runs", flagged}};
    put_crossing(line, l, "crossing", r, c);
    lines.push_back(line);
  }
  return lines;
}

// Issue 18: what a motor is chosen by, per SEA joint at the point that meets every requirement (envelope.hpp).
// Absent (nullopt) when no round set a requirement: requirements.json then has no such key.
std::optional<nlohmann::json> actuator_envelopes_json(const study::StudyResult& result) {
  const std::optional<study::RequirementEnvelope>& e = result.requirement_envelope;
  if (!e) return std::nullopt;
  nlohmann::json out = {{"at", values_json(e->at, result.config)}, {"round", e->round}, {"gaits", e->completed}};
  const int links = result.config.leg.chain.link_count();
  for (int k = 0; k < 3; ++k) {
    if (e->models[k] == sim::ActuatorModel::ideal || !sim::has_joint(links, k)) continue;  // two links: no ankle
    const sim::JointUsage& u = e->envelope.max[k];
    const actuator::ActuatorLimits& l = e->limits[k];
    out[std::string(sim::kJointNames[k])] = {
        {"model", std::string(sim::to_string(e->models[k]))},
        {"peak_spring_torque_nm", u.peak_spring_torque_nm},
        {"rms_spring_torque_nm", u.rms_spring_torque_nm},
        {"peak_deflection_rad", u.peak_deflection_rad},
        {"peak_motor_speed_rad_s", u.peak_motor_speed_rad_s},
        {"peak_motor_torque_nm", u.peak_motor_torque_nm},
        {"peak_motor_torque_sample", e->envelope.peak_motor_torque_gait[k]},
        {"peak_torque_limited_s", u.peak_torque_s},
        {"torque_speed_limited_s", u.torque_speed_s},
        {"limits", {{"peak_torque_nm", l.peak_torque_nm}, {"no_load_speed_rad_s", l.no_load_speed_rad_s},
                    {"max_deflection_rad", l.max_deflection_rad}}}};
  }
  return out;
}

}  // namespace

nlohmann::json requirements_json(const study::StudyResult& result) {
  nlohmann::json j;
  j["status"] = study_status(result);
  nlohmann::json params = nlohmann::json::object();
  for (const ParameterRequirement& r : final_requirements(result)) {
    nlohmann::json p;
    p[r.direction == study::Demanding::higher ? "min" : "max"] = r.bound;
    p["direction"] = r.direction == study::Demanding::higher ? "higher_is_harder" : "lower_is_harder";
    p["grid"] = r.grid;
    p["edge"] = r.edge;
    p["refined"] = r.refined;
    p["at"] = values_json(r.at, result.config, r.param);
    if (r.ci95) p["ci95"] = *r.ci95;  // absent unless refined with a bootstrap
    p["round"] = r.round;
    // A refined bound holds for any value of the line's other parameter, or (for_any_other_found false) at some
    // value of it no value in range suffices.
    if (r.refined) {
      p["for_any_other_found"] = r.bound_for_any.has_value();
      if (r.bound_for_any) p["for_any_other"] = *r.bound_for_any;
    }
    if (r.bandwidth_hz) {
      p["bandwidth_hz_min"] = *r.bandwidth_hz;
      if (r.bandwidth_ci95) p["bandwidth_ci95"] = *r.bandwidth_ci95;
    }
    params[study::key_of(result.config, r.param)] = p;
  }
  j["requirements"] = params;
  j["statement"] = requirement_statement(result);
  j["summary_statement"] = summary_statement(result);
  nlohmann::json lookups = nlohmann::json::array();
  for (const study::RoundResult& r : result.rounds) {
    if (!r.spec.lookup || !r.ran) continue;
    nlohmann::json table = nlohmann::json::array();
    const std::string p = study::key_of(result.config, r.spec.x.param), q = study::key_of(result.config, r.spec.y.param);
    const bool higher = result.config.demanding[static_cast<int>(r.spec.x.param)] == study::Demanding::higher;
    for (const study::FrontierLine& l : r.frontier) {
      if (l.param != r.spec.x.param) continue;
      nlohmann::json row = {{q, l.fixed_value}, {"status", std::string(study::to_string(l.status))}};
      put_crossing(row, l, higher ? "min" : "max", r, result.config);
      table.push_back(row);
    }
    nlohmann::json at = nlohmann::json::object();
    for (const study::FixedValue& f : r.spec.fixed) at[study::key_of(result.config, f.param)] = f.value.value;
    lookups.push_back({{"round", r.spec.name}, {"param", p}, {"as_function_of", q}, {"at", at}, {"table", table}});
  }
  j["lookup"] = lookups;
  nlohmann::json rounds = nlohmann::json::array();
  for (const study::RoundResult& r : result.rounds) {
    nlohmann::json rj;
    rj["name"] = r.spec.name;
    rj["file"] = "round-" + r.spec.name + ".csv";
    rj["swept"] = {study::key_of(result.config, r.spec.x.param), study::key_of(result.config, r.spec.y.param)};
    rj["ran"] = r.ran;
    rj["lookup"] = r.spec.lookup;
    if (!r.ran) {
      rj["skipped_because"] = r.skipped_because;
      rounds.push_back(rj);
      continue;
    }
    if (r.design) {  // leg design: per point, the leg's reachable fraction and the repeated round's bound
      rj["design"] = true;
      rj["ranges"] = {{study::key_of(result.config, r.spec.x.param), {r.x_values.front(), r.x_values.back(), r.x_values.size()}},
                      {study::key_of(result.config, r.spec.y.param), {r.y_values.front(), r.y_values.back(), r.y_values.size()}}};
      if (!r.spec.repeat.empty()) rj["repeat"] = r.spec.repeat;  // absent: no round repeated on each leg
      rounds.push_back(rj);
      continue;
    }
    rj["ranges"] = {{study::key_of(result.config, r.spec.x.param), {r.x_values.front(), r.x_values.back(), r.x_values.size()}},
                    {study::key_of(result.config, r.spec.y.param), {r.y_values.front(), r.y_values.back(), r.y_values.size()}}};
    for (const study::FixedValue& f : r.spec.fixed) rj["fixed"][study::key_of(result.config, f.param)] = f.value.value;
    rj["criterion"] = {{"kind", std::string(study::to_string(r.spec.criterion.kind))},
                       {"value", r.spec.criterion.value},
                       {"statistic", std::string(study::to_string(r.spec.criterion.statistic))},
                       {"threshold_m", r.requirement.threshold_m}};
    if (r.spec.criterion.kind == study::Criterion::Kind::reduction_min) {
      rj["criterion"]["reference_rmse_m"] = r.requirement.reference_rmse_m;
      rj["criterion"]["reference"] = values_json(r.reference_values, result.config);
      rj["criterion"]["reference_evaluated"] = r.reference_evaluated;
    }
    if (r.spec.criterion.kind == study::Criterion::Kind::rmse_of_round) rj["criterion"]["round"] = r.spec.criterion.round;
    rj["bootstrap_resamples"] = result.config.frontier.bootstrap_resamples;  // 0: no line has a ci95
    rj["admissible"] = r.requirement.chosen.has_value();  // false: no corner of the grid meets the criterion
    if (r.requirement.chosen) rj["chosen"] = corner_json(*r.requirement.chosen, r, result.config);
    rj["pareto"] = nlohmann::json::array();
    for (const study::Corner& c : r.requirement.pareto) rj["pareto"].push_back(corner_json(c, r, result.config));
    rj["frontier_file"] = "round-" + r.spec.name + "-frontier.csv";
    if (r.point.line >= 0) {
      const study::FrontierLine& l = r.frontier[static_cast<std::size_t>(r.point.line)];
      rj["requirement_point"] = {{"values", values_json(r.point.values, result.config)},
                                 {"demand", r.point.demand},
                                 {"line", {{"param", study::key_of(result.config, l.param)},
                                           {"fixed_param", study::key_of(result.config, l.fixed_param)},
                                           {"fixed_value", l.fixed_value},
                                           {"status", std::string(study::to_string(l.status))}}}};
    }  // else no line has a bound: no requirement point (the statement says why)
    rj["frontier"] = frontier_json(r, result.config);
    rounds.push_back(rj);
  }
  j["rounds"] = rounds;
  nlohmann::json env;
  for (int k = 0; k < 3; ++k) {
    if (!sim::has_joint(result.config.leg.chain.link_count(), k)) continue;  // a two-link leg has no ankle
    const auto& e = result.envelopes.max;
    nlohmann::json joint = {{"peak_torque_nm", e.peak_torque_nm[k]},
                            {"peak_torque_sample", result.envelopes.peak_torque_sample[k]},
                            {"rms_torque_nm", e.rms_torque_nm[k]},
                            {"peak_speed_rad_s", e.peak_speed_rad_s[k]},
                            {"peak_power_w", e.peak_power_w[k]}};
    env[std::string(sim::kJointNames[k])] = joint;
  }
  j["joint_envelopes"] = env;
  if (auto e = actuator_envelopes_json(result)) j["actuator_envelopes"] = std::move(*e);
  const int n = result.samples.n;
  const int reachable = result.leg_counts.contains("ok") ? result.leg_counts.at("ok") : 0;
  j["counts"] = {{"samples", n},
                 {"slip", result.slip_counts},
                 {"leg", result.leg_counts},
                 {"vaulting", result.vaulting},
                 {"leg_ok_fraction", n > 0 ? static_cast<double>(reachable) / n : 0.0}};
  return j;
}

void write_samples_csv(std::ostream& out, const study::StudyResult& result) {
  const int links = result.config.leg.chain.link_count();
  out << "id,l0_m,u_m_s,v_m_s,theta0_deg,slip_status,k_opt_n_per_m,stance_time_s,r_min_m,vaulting,leg_status,"
         "peak_torque_ankle_nm,peak_torque_knee_nm,peak_torque_hip_nm\n";
  for (const study::SampleOutcome& o : result.outcomes) {
    const bool slip_ok = o.slip.status == slip::SlipStatus::ok;
    const bool leg_ok = o.leg.status == sim::LegStatus::ok;
    out << o.id << ',' << num(o.params.l0_m) << ',' << num(o.params.u_m_s) << ',' << num(o.params.v_m_s) << ','
        << num(rad_to_deg(o.params.theta0_rad)) << ',' << slip::to_string(o.slip.status) << ','
        << (slip_ok ? num(o.slip.k_opt_n_per_m) : "") << ',' << (slip_ok ? num(o.slip.stance_time_s) : "") << ','
        << (slip_ok ? num(o.slip.r_min_m) : "") << ',' << (slip_ok ? (o.slip.vaulting ? "true" : "false") : "") << ','
        << (slip_ok ? std::string(sim::to_string(o.leg.status)) : "not_run");
    // A joint the leg does not have (a two-link leg's ankle): an empty cell, as for a gait the leg did not run.
    for (int k = 0; k < 3; ++k)
      out << ',' << (leg_ok && sim::has_joint(links, k) ? num(o.leg.envelope.peak_torque_nm[k]) : "");
    out << '\n';
  }
}

// A leg-design round's rows: the round parameters, then per leg the gaits reached and the repeated round's bound.
void write_design_csv(std::ostream& out, const study::RoundResult& round, const StudyConfig& config) {
  out << "omega_n_hz,xi,ks,rho,";
  for (const study::KeyParam& k : config.key_params) out << k.path << ',';
  out << "n_slip_ok,n_ok,reachable_fraction";
  for (std::string_view j : sim::kJointNames) out << ",peak_torque_" << j << "_nm";
  for (std::string_view j : sim::kJointNames) out << ",peak_speed_" << j << "_rad_s";
  out << ",repeat_param,repeat_bound,repeat_status\n";
  const int columns = study::param_count(config);
  const int links = config.leg.chain.link_count();  // a design round sweeps lengths and masses, never the count
  for (std::size_t p = 0; p < round.grid.size(); ++p) {
    const study::DesignPoint& d = round.design_points[p];
    for (int k = 0; k < columns; ++k) out << num(round.grid[p].values[static_cast<std::size_t>(k)]) << ',';
    out << d.n_slip_ok << ',' << d.n_ok << ',' << num(d.reachable_fraction);
    const auto cell = [&](double v, int j) { return d.n_ok > 0 && sim::has_joint(links, j) ? num(v) : std::string(); };
    for (int j = 0; j < 3; ++j) out << ',' << cell(d.envelopes.max.peak_torque_nm[j], j);
    for (int j = 0; j < 3; ++j) out << ',' << cell(d.envelopes.max.peak_speed_rad_s[j], j);
    out << ',' << d.repeat_param << ',' << (std::isnan(d.repeat_bound) ? "" : num(d.repeat_bound)) << ','
        << d.repeat_status << '\n';
  }
}

void write_round_csv(std::ostream& out, const study::RoundResult& round, const StudyConfig& config) {
  if (round.design) return write_design_csv(out, round, config);
  // The four SEA columns, then one per swept key of the study (none for a study that sweeps no key).
  out << "omega_n_hz,xi,ks,rho,";
  for (const study::KeyParam& k : config.key_params) out << k.path << ',';
  out << "rmse_m,rmse_max_m,rmse_p95_m,n_ok,n_failed,worst_ids\n";
  const int columns = study::param_count(config);
  for (const study::GridPoint& g : round.grid) {
    for (int k = 0; k < columns; ++k) out << num(g.values[static_cast<std::size_t>(k)]) << ',';
    out << num(g.rmse_m) << ',' << num(g.rmse_max_m) << ',' << num(g.rmse_p95_m) << ',' << g.n_ok << ',' << g.n_failed
        << ',';
    for (std::size_t k = 0; k < g.worst_ids.size(); ++k) out << (k ? " " : "") << g.worst_ids[k];
    out << '\n';
  }
}

void write_frontier_csv(std::ostream& out, const study::RoundResult& round, const StudyConfig& config) {
  out << "fixed_param,fixed_value,param,crossing,ci95_lo,ci95_hi,status,grid_holding,grid_failing,sign_changes,"
         "evaluations,converged,bootstrap_undetermined,failed_decided\n";
  const auto maybe = [](double v) { return std::isnan(v) ? std::string() : num(v); };
  for (const study::FrontierLine& l : round.frontier) {
    std::string flagged;
    for (const study::LineEvaluation& e : l.points) {
      if (!e.decided_by_failed) continue;
      flagged.append(flagged.empty() ? "" : ";").append(num(e.value)).append(":");
      for (std::size_t k = 0; k < e.failed_ids.size(); ++k)
        flagged.append(k ? " " : "").append(std::to_string(e.failed_ids[k]));
    }
    out << study::key_of(config, l.fixed_param) << ',' << num(l.fixed_value) << ',' << study::key_of(config, l.param) << ','
        << maybe(l.crossing) << ',' << maybe(l.ci95_lo) << ',' << maybe(l.ci95_hi) << ',' << study::to_string(l.status)
        << ',' << maybe(l.grid_holding) << ',' << maybe(l.grid_failing) << ',' << l.sign_changes << ','
        << l.refine_evaluations << ',' << (l.converged ? "true" : "false") << ',' << l.bootstrap_undetermined << ','
        << flagged << '\n';
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  // A name no other process uses (two runs never share a temporary), hidden, in the same directory.
  static std::atomic<unsigned> counter{0};
  std::string name(1, '.');
  name.append(path.filename().string()).append(1, '.').append(std::to_string(getpid())).append(1, '-');
  name.append(std::to_string(counter++)).append(".partial");
  const std::filesystem::path temporary = path.parent_path() / name;
  auto fail = [&](const std::string& what, int error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw EnvironmentError("cannot " + what + " " + path.string() + ": " + std::strerror(error));
  };
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", errno);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      close(fd);
      fail("write", error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (close(fd) != 0) fail("write", errno);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) fail("rename into", errno);
  // Fault injection for the transaction tests (io/transaction.hpp): a crash after the N-th file.
  static const long fault_after = [] {
    const char* v = std::getenv("SEAREQ_FAULT_AFTER_FILES");
    return v ? std::atol(v) : 0L;
  }();
  static std::atomic<long> written{0};
  if (++written == fault_after && fault_after > 0) raise(SIGKILL);
}

void write_results(const study::StudyResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream samples;
  write_samples_csv(samples, result);
  write_file_atomically(dir / "samples.csv", samples.str());
  for (const study::RoundResult& r : result.rounds) {
    if (!r.ran) continue;
    std::ostringstream round;
    write_round_csv(round, r, result.config);
    write_file_atomically(dir / ("round-" + r.spec.name + ".csv"), round.str());
    std::ostringstream frontier;
    write_frontier_csv(frontier, r, result.config);
    write_file_atomically(dir / ("round-" + r.spec.name + "-frontier.csv"), frontier.str());
  }
  write_file_atomically(dir / "requirements.json", requirements_json(result).dump(2) + "\n");
}

void print_timings(std::ostream& out, const std::vector<study::StageTiming>& timings) {
  out << "timings (CPU: all threads together):\n";
  out << "  stage               wall s     CPU s    trials   trials/s   CPU us/trial\n";
  for (const study::StageTiming& t : timings) {
    std::string name = t.stage;
    name.resize(std::max<std::size_t>(name.size(), 18), ' ');
    char line[160];
    if (t.trials > 0 && t.from_store) {  // read, not run: a rate would measure the cache
      std::snprintf(line, sizeof line, "  %s %9.3f %9.3f %9ld   (stored)\n", name.c_str(), t.wall_s, t.cpu_s, t.trials);
    } else if (t.trials > 0) {
      std::snprintf(line, sizeof line, "  %s %9.3f %9.3f %9ld %10.0f %14.1f\n", name.c_str(), t.wall_s, t.cpu_s,
                    t.trials, t.trials_per_s(), 1e6 * t.cpu_s / static_cast<double>(t.trials));
    } else {
      std::snprintf(line, sizeof line, "  %s %9.3f %9.3f\n", name.c_str(), t.wall_s, t.cpu_s);
    }
    out << line;
  }
}

namespace {

// The grid points of a line (its refinement runs left out), ascending in value.
std::vector<const study::LineEvaluation*> grid_points_of(const study::FrontierLine& line) {
  std::vector<const study::LineEvaluation*> points;
  for (const study::LineEvaluation& e : line.points)
    if (e.on_grid) points.push_back(&e);
  return points;
}

std::string values_text(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s.append(s.empty() ? "" : ", ").append(num(v));
  return s;
}

// Why one line has no crossing, without naming the line: the text after "P at Q = v: ".
std::string uncrossed_reason(const study::FrontierLine& line, const study::RoundResult& r, const StudyConfig& c,
                             double threshold_m, int ok_samples) {
  const std::string p = symbol(c, line.param);
  const std::string range = range_text(c, axis_of(r.spec, line.param));
  if (line.status == study::LineStatus::holds_everywhere)
    return "every grid point holds (an edge: no bound within " + range + ")";
  // holds_nowhere: nothing holds, or what holds lies on the less demanding side of a failure.
  std::vector<double> holding, failing;
  int failed_runs = 0, runs = 0;
  for (const study::LineEvaluation* e : grid_points_of(line)) {
    if (e->statistic_m <= threshold_m) {
      holding.push_back(e->value);
    } else {
      failing.push_back(e->value);
      failed_runs += static_cast<int>(e->failed_ids.size());
      runs += ok_samples;
    }
  }
  const std::string failed = failed_runs == 0 ? std::string()
                                              : " (" + std::to_string(failed_runs) + " of " + std::to_string(runs) +
                                                    " SEA runs failed there)";
  if (holding.empty()) return "no grid point holds (nothing within " + range + " suffices)" + failed;
  const bool higher = c.demanding[static_cast<int>(line.param)] == study::Demanding::higher;
  return "holds at " + p + " = " + values_text(holding) + unit(c, line.param) + " but fails at the more demanding " + p + " = " +
         values_text(failing) + unit(c, line.param) + failed + ": more demand does worse along this line, so it " +
         "gives no bound '" + p + (higher ? " ≥" : " ≤") + " …'";
}

}  // namespace

std::string uncrossed_lines_text(const study::RoundResult& r, const StudyConfig& c) {
  if (!r.ran || r.design) return "";
  const int ok_samples = r.grid.empty() ? 0 : r.grid.front().n_ok + r.grid.front().n_failed;
  // Lines with the same parameter and the same reason share one entry, their fixed values listed together.
  struct Group {
    RoundParam param, fixed_param;
    std::string reason;
    std::vector<double> fixed_values;
  };
  std::vector<Group> groups;
  for (const study::FrontierLine& line : r.frontier) {
    if (line.refined()) continue;
    std::string reason = uncrossed_reason(line, r, c, r.requirement.threshold_m, ok_samples);
    auto same = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.param == line.param && g.fixed_param == line.fixed_param && g.reason == reason;
    });
    if (same == groups.end()) groups.push_back({line.param, line.fixed_param, std::move(reason), {line.fixed_value}});
    else same->fixed_values.push_back(line.fixed_value);
  }
  std::string s;
  for (const Group& g : groups)
    s += "  " + symbol(c, g.param) + " at " + symbol(c, g.fixed_param) + " = " + values_text(g.fixed_values) +
         unit(c, g.fixed_param) + ": " + g.reason + "\n";
  return s;
}

void print_summary(std::ostream& out, const study::StudyResult& result, double wall_s, bool timings) {
  out << "samples: " << result.samples.n << '\n';
  out << "  slip:";
  for (const auto& [status, count] : result.slip_counts) out << ' ' << status << ' ' << count;
  out << " (vaulting " << result.vaulting << ")\n  leg: ";
  for (const auto& [status, count] : result.leg_counts) out << ' ' << status << ' ' << count;
  out << '\n';
  for (const study::RoundResult& r : result.rounds) {
    if (!r.ran) continue;
    if (r.design) {  // legs, not SEA points: no threshold, no frontier
      out << design_round_summary(r, result);
      continue;
    }
    int failed = 0;
    for (const auto& g : r.grid) failed += g.n_failed;
    out << "round " << r.spec.name << ": " << r.x_values.size() << " x " << r.y_values.size() << " points, threshold "
        << fixed_precision(r.requirement.threshold_m * 1e3, 4) << " mm, " << failed << " failed SEA runs";
    int crossed = 0, evaluations = 0, flagged = 0;
    std::string first_flagged;  // the first such point and whose runs decided it
    for (const auto& l : r.frontier) {
      crossed += l.refined();
      evaluations += l.refine_evaluations;
      for (const auto& e : l.points) {
        if (!e.decided_by_failed) continue;
        if (flagged++ > 0) continue;
        first_flagged.append(symbol(result.config, l.fixed_param)).append(" = ").append(num(l.fixed_value)).append(", ");
        first_flagged.append(symbol(result.config, l.param)).append(" = ").append(num(e.value)).append(": samples");
        for (int id : e.failed_ids) first_flagged.append(" ").append(std::to_string(id));
      }
    }
    out << ", " << crossed << " of " << r.frontier.size() << " lines crossed (" << evaluations << " SEA points refined)";
    if (flagged > 0)
      out << ", " << flagged << " verdicts decided by failed runs (" << first_flagged << (flagged > 1 ? "; …" : "")
          << "; see round-" << r.spec.name << "-frontier.csv)";
    out << '\n' << uncrossed_lines_text(r, result.config);
  }
  out << summary_statement(result);
  out << "status: " << study_status(result) << '\n';
  if (timings) print_timings(out, result.timings);
  out << "wall time: " << fixed_precision(wall_s, 3) << " s\n";
}

}  // namespace seareq::io
