#include "seareq/io/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"

namespace seareq::io {
namespace {

using study::SeaParam;

std::string num(double v) { return format_number(v); }

std::string symbol(SeaParam p) {
  switch (p) {
    case SeaParam::omega_n: return "ωn";
    case SeaParam::xi: return "ξ";
    case SeaParam::ks: return "Ks";
    case SeaParam::rho: return "ρ";
  }
  return "?";
}

std::string unit(SeaParam p) {
  switch (p) {
    case SeaParam::omega_n: return " Hz";
    case SeaParam::xi: return "";
    case SeaParam::ks: return " N·m/rad";
    case SeaParam::rho: return " 1/s";
  }
  return "";
}

std::string fixed_precision(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

nlohmann::json corner_json(const study::Corner& c, const study::RoundResult& r) {
  return {{std::string(study::key_of(r.spec.x.param)), c.x},
          {std::string(study::key_of(r.spec.y.param)), c.y},
          {"worst_rmse_m", c.worst_rmse_m},
          {"demand", c.demand}};
}

}  // namespace

std::vector<ParameterRequirement> final_requirements(const study::StudyResult& result) {
  std::vector<ParameterRequirement> out;
  for (SeaParam p : study::kSeaParams) {
    for (auto r = result.rounds.rbegin(); r != result.rounds.rend(); ++r) {
      if (!r->ran || !r->requirement.chosen) continue;
      const bool is_x = r->spec.x.param == p, is_y = r->spec.y.param == p;
      if (!is_x && !is_y) continue;
      ParameterRequirement req{p, result.config.demanding[static_cast<int>(p)],
                               is_x ? r->requirement.chosen->x : r->requirement.chosen->y, r->spec.name, std::nullopt};
      if (p == SeaParam::omega_n) {
        // The bandwidth depends on ξ too: take the ξ that holds at this corner.
        const auto& g = r->grid[static_cast<std::size_t>(r->requirement.chosen->i) * r->y_values.size() +
                                r->requirement.chosen->j];
        req.bandwidth_hz = actuator::torque_bandwidth_ratio(g.values[1]) * req.bound;
      }
      out.push_back(req);
      break;
    }
  }
  return out;
}

std::string requirement_statement(const study::StudyResult& result) {
  const auto reqs = final_requirements(result);
  std::string s;
  for (const ParameterRequirement& r : reqs) {
    if (!s.empty()) s += ", ";
    s += symbol(r.param) + (r.direction == study::Demanding::higher ? " ≥ " : " ≤ ") + fixed_precision(r.bound, 6) +
         unit(r.param);
    if (r.bandwidth_hz) s += " (bandwidth ≥ " + fixed_precision(*r.bandwidth_hz, 4) + " Hz)";
  }
  for (const study::RoundResult& r : result.rounds) {
    if (!r.ran) s += (s.empty() ? "" : "; ") + std::string("round ") + r.spec.name + " skipped: " + r.skipped_because;
    else if (!r.requirement.chosen)
      s += (s.empty() ? "" : "; ") + std::string("round ") + r.spec.name + ": no corner of the grid meets the criterion";
  }
  return s.empty() ? "no requirement: the study has no rounds" : s;
}

std::string study_status(const study::StudyResult& result) {
  const auto ok = result.leg_counts.find("ok");
  if (ok == result.leg_counts.end() || ok->second == 0) return "no_feasible_sample";
  for (const study::RoundResult& r : result.rounds)
    if (!r.ran || !r.requirement.chosen) return "no_admissible_point";
  return "ok";
}

nlohmann::json requirements_json(const study::StudyResult& result) {
  nlohmann::json j;
  j["status"] = study_status(result);
  nlohmann::json params = nlohmann::json::object();
  for (const ParameterRequirement& r : final_requirements(result)) {
    nlohmann::json p;
    p[r.direction == study::Demanding::higher ? "min" : "max"] = r.bound;
    p["direction"] = r.direction == study::Demanding::higher ? "higher_is_harder" : "lower_is_harder";
    p["round"] = r.round;
    if (r.bandwidth_hz) p["bandwidth_hz_min"] = *r.bandwidth_hz;
    params[std::string(study::key_of(r.param))] = p;
  }
  j["requirements"] = params;
  j["statement"] = requirement_statement(result);
  nlohmann::json rounds = nlohmann::json::array();
  for (const study::RoundResult& r : result.rounds) {
    nlohmann::json rj;
    rj["name"] = r.spec.name;
    rj["file"] = "round-" + r.spec.name + ".csv";
    rj["swept"] = {std::string(study::key_of(r.spec.x.param)), std::string(study::key_of(r.spec.y.param))};
    rj["ran"] = r.ran;
    if (!r.ran) {
      rj["skipped_because"] = r.skipped_because;
      rounds.push_back(rj);
      continue;
    }
    rj["ranges"] = {{std::string(study::key_of(r.spec.x.param)), {r.x_values.front(), r.x_values.back(), r.x_values.size()}},
                    {std::string(study::key_of(r.spec.y.param)), {r.y_values.front(), r.y_values.back(), r.y_values.size()}}};
    for (const study::FixedValue& f : r.spec.fixed) rj["fixed"][std::string(study::key_of(f.param))] = f.value.value;
    rj["criterion"] = {{"kind", std::string(study::to_string(r.spec.criterion.kind))},
                       {"value", r.spec.criterion.value},
                       {"threshold_m", r.requirement.threshold_m}};
    if (r.spec.criterion.kind == study::Criterion::Kind::reduction_min)
      rj["criterion"]["reference_rmse_m"] = r.requirement.reference_rmse_m;
    if (r.spec.criterion.kind == study::Criterion::Kind::rmse_of_round) rj["criterion"]["round"] = r.spec.criterion.round;
    rj["chosen"] = r.requirement.chosen ? corner_json(*r.requirement.chosen, r) : nlohmann::json(nullptr);
    rj["pareto"] = nlohmann::json::array();
    for (const study::Corner& c : r.requirement.pareto) rj["pareto"].push_back(corner_json(c, r));
    rounds.push_back(rj);
  }
  j["rounds"] = rounds;
  nlohmann::json env;
  for (int k = 0; k < 3; ++k) {
    const auto& e = result.envelopes.max;
    nlohmann::json joint = {{"peak_torque_nm", e.peak_torque_nm[k]},
                            {"peak_torque_sample", result.envelopes.peak_torque_sample[k]},
                            {"rms_torque_nm", e.rms_torque_nm[k]},
                            {"peak_speed_rad_s", e.peak_speed_rad_s[k]},
                            {"peak_power_w", e.peak_power_w[k]}};
    env[std::string(sim::kJointNames[k])] = joint;
  }
  j["joint_envelopes"] = env;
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
  out << "id,l0,u,v,theta0_deg,slip_status,k_opt,stance_time,r_min,vaulting,leg_status,"
         "peak_torque_ankle_nm,peak_torque_knee_nm,peak_torque_hip_nm\n";
  for (const study::SampleOutcome& o : result.outcomes) {
    const bool slip_ok = o.slip.status == slip::SlipStatus::ok;
    const bool leg_ok = o.leg.status == sim::LegStatus::ok;
    out << o.id << ',' << num(o.params.l0_m) << ',' << num(o.params.u_m_s) << ',' << num(o.params.v_m_s) << ','
        << num(rad_to_deg(o.params.theta0_rad)) << ',' << slip::to_string(o.slip.status) << ','
        << (slip_ok ? num(o.slip.k_opt_n_per_m) : "") << ',' << (slip_ok ? num(o.slip.stance_time_s) : "") << ','
        << (slip_ok ? num(o.slip.r_min_m) : "") << ',' << (slip_ok ? (o.slip.vaulting ? "true" : "false") : "") << ','
        << (slip_ok ? std::string(sim::to_string(o.leg.status)) : "not_run");
    for (int k = 0; k < 3; ++k) out << ',' << (leg_ok ? num(o.leg.envelope.peak_torque_nm[k]) : "");
    out << '\n';
  }
}

void write_round_csv(std::ostream& out, const study::RoundResult& round) {
  out << "omega_n_hz,xi,ks,rho,rmse_m,rmse_max_m,rmse_p95_m,n_ok,n_failed,worst_ids\n";
  for (const study::GridPoint& g : round.grid) {
    for (double v : g.values) out << num(v) << ',';
    out << num(g.rmse_m) << ',' << num(g.rmse_max_m) << ',' << num(g.rmse_p95_m) << ',' << g.n_ok << ',' << g.n_failed
        << ',';
    for (std::size_t k = 0; k < g.worst_ids.size(); ++k) out << (k ? " " : "") << g.worst_ids[k];
    out << '\n';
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
    write_round_csv(round, r);
    write_file_atomically(dir / ("round-" + r.spec.name + ".csv"), round.str());
  }
  write_file_atomically(dir / "requirements.json", requirements_json(result).dump(2) + "\n");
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
    int failed = 0;
    for (const auto& g : r.grid) failed += g.n_failed;
    out << "round " << r.spec.name << ": " << r.x_values.size() << " x " << r.y_values.size() << " points, threshold "
        << fixed_precision(r.requirement.threshold_m * 1e3, 4) << " mm, " << failed << " failed SEA runs";
    if (r.requirement.chosen)
      out << ", chosen " << study::key_of(r.spec.x.param) << " = " << num(r.requirement.chosen->x) << ", "
          << study::key_of(r.spec.y.param) << " = " << num(r.requirement.chosen->y);
    out << '\n';
  }
  out << "requirement: " << requirement_statement(result) << '\n';
  out << "status: " << study_status(result) << '\n';
  if (timings) {
    out << "timings (CPU: all threads together):\n";
    out << "  stage               wall s     CPU s    trials   trials/s   CPU us/trial\n";
    for (const study::StageTiming& t : result.timings) {
      std::string name = t.stage;
      name.resize(std::max<std::size_t>(name.size(), 18), ' ');
      char line[160];
      if (t.trials > 0) {
        std::snprintf(line, sizeof line, "  %s %9.3f %9.3f %9ld %10.0f %14.1f\n", name.c_str(), t.wall_s, t.cpu_s,
                      t.trials, t.trials_per_s(), 1e6 * t.cpu_s / static_cast<double>(t.trials));
      } else {
        std::snprintf(line, sizeof line, "  %s %9.3f %9.3f\n", name.c_str(), t.wall_s, t.cpu_s);
      }
      out << line;
    }
  }
  out << "wall time: " << fixed_precision(wall_s, 3) << " s\n";
}

}  // namespace seareq::io
