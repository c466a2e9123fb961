#include "seareq/io/figure_data.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include <tbb/parallel_for.h>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/spectrum.hpp"

namespace seareq::io {
namespace {

actuator::SeaParams sea_params(const std::array<double, 4>& v) { return {hz_to_rad_s(v[0]), v[1], v[2], v[3]}; }

sim::SeaLegTrial run_at(const study::StudyResult& result, const study::SampleOutcome& o,
                        const std::array<double, 4>& v, bool keep) {
  const actuator::SeaParams sea = sea_params(v);
  const sim::SeaConfig config{sea, sea, result.config.sea_initial, result.config.ideal_actuators_in_rounds};
  return sim::run_sea_leg(result.config.leg, config, o.params, o.slip, o.leg, keep);
}

// Up to `count` evenly spread entries of values, both ends included, in order.
std::vector<double> spread(const std::vector<double>& values, std::size_t count) {
  if (values.size() <= count) return values;
  std::vector<double> out;
  for (std::size_t k = 0; k < count; ++k) out.push_back(values[k * (values.size() - 1) / (count - 1)]);
  return out;
}

}  // namespace

TrajectoryPlan plan_trajectories(const study::StudyResult& result) {
  TrajectoryPlan plan;
  const auto round = std::find_if(result.rounds.begin(), result.rounds.end(), [](const study::RoundResult& r) {
    return r.ran && (r.spec.x.param == study::SeaParam::omega_n || r.spec.y.param == study::SeaParam::omega_n);
  });
  std::vector<std::size_t> ok;
  for (std::size_t k = 0; k < result.outcomes.size(); ++k)
    if (result.outcomes[k].leg.status == sim::LegStatus::ok && !result.outcomes[k].leg.trajectory.empty()) ok.push_back(k);
  if (round == result.rounds.end() || ok.empty() || round->grid.empty()) return plan;

  const std::size_t nx = round->x_values.size(), ny = round->y_values.size();
  const bool chosen = round->requirement.chosen.has_value();
  const std::size_t i = chosen ? static_cast<std::size_t>(round->requirement.chosen->i) : nx / 2;
  const std::size_t j = chosen ? static_cast<std::size_t>(round->requirement.chosen->j) : ny / 2;
  const study::PointValues& at = round->grid[i * ny + j].values;
  const std::array<double, 4> reference{at[0], at[1], at[2], at[3]};  // the Eq. 10 values (run_sea_leg's)

  // Per-sample RMSE at the reference point, written by index.
  std::vector<double> rmse(ok.size());
  tbb::parallel_for(std::size_t{0}, ok.size(),
                    [&](std::size_t s) { rmse[s] = run_at(result, result.outcomes[ok[s]], reference, false).rmse_m; });
  std::vector<std::size_t> order(ok.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rmse[a] != rmse[b] ? rmse[a] < rmse[b] : result.outcomes[ok[a]].id < result.outcomes[ok[b]].id;
  });
  const std::size_t median = order[(order.size() - 1) / 2];
  std::size_t worst = order.back();
  // Ties for the worst go to the smaller id too.
  for (std::size_t s : order)
    if (rmse[s] == rmse[worst] && result.outcomes[ok[s]].id < result.outcomes[ok[worst]].id) worst = s;

  plan.available = true;
  plan.round = round->spec.name;
  plan.basis = chosen ? "chosen" : "middle";
  plan.typical_index = static_cast<int>(ok[median]);
  plan.worst_index = static_cast<int>(ok[worst]);
  plan.typical_rmse_m = rmse[median];
  plan.worst_rmse_m = rmse[worst];

  const bool omega_is_x = round->spec.x.param == study::SeaParam::omega_n;
  const std::vector<double>& omegas = omega_is_x ? round->x_values : round->y_values;
  std::array<double, 4> base = reference;
  const auto xi = static_cast<std::size_t>(study::SeaParam::xi);
  if (!chosen && (round->spec.x.param == study::SeaParam::xi || round->spec.y.param == study::SeaParam::xi)) {
    const std::vector<double>& xis = round->spec.x.param == study::SeaParam::xi ? round->x_values : round->y_values;
    base[xi] = *std::min_element(xis.begin(), xis.end());
  }
  for (double w : spread(omegas, 5)) {
    std::array<double, 4> v = base;
    v[0] = w;
    plan.points.push_back(v);
  }
  return plan;
}

void write_trajectories_csv(std::ostream& out, const study::StudyResult& result, const TrajectoryPlan& plan) {
  out << "sample_id,role,omega_n_hz,xi,ks,rho,basis,sea_status,t_s,y_ideal_m,y_sea_m\n";
  if (!plan.available) return;
  const std::array<std::pair<const char*, int>, 2> shown{{{"typical", plan.typical_index}, {"worst", plan.worst_index}}};
  // Every (sample, point) run by index, then written in a fixed order.
  std::vector<sim::SeaLegTrial> runs(shown.size() * plan.points.size());
  tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t k) {
    const study::SampleOutcome& o = result.outcomes[shown[k / plan.points.size()].second];
    runs[k] = run_at(result, o, plan.points[k % plan.points.size()], true);
  });
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const study::SampleOutcome& o = result.outcomes[shown[k / plan.points.size()].second];
    const std::array<double, 4>& v = plan.points[k % plan.points.size()];
    const std::vector<sim::LegSample>& ideal = o.leg.trajectory;
    const std::vector<sim::SeaLegSample>& sea = runs[k].trajectory;
    std::string prefix = std::to_string(o.id);
    prefix.append(",").append(shown[k / plan.points.size()].first);
    for (double p : v) prefix.append(",").append(format_number(p));
    prefix.append(",").append(plan.basis).append(",").append(sim::to_string(runs[k].status));
    for (std::size_t n = 0; n < ideal.size() && n < sea.size(); ++n)
      out << prefix << ',' << format_number(ideal[n].t_s) << ',' << format_number(ideal[n].hip_y_m) << ',' << format_number(sea[n].hip_y_m) << '\n';
  }
}

void write_joints_csv(std::ostream& out, const study::StudyResult& result, int stride) {
  out << "sample_id,t_s";
  for (std::string_view joint : sim::kJointNames) out << ",speed_" << joint << "_rad_s,torque_" << joint << "_nm";
  out << '\n';
  const std::size_t step = static_cast<std::size_t>(std::max(1, stride));
  const int links = result.config.leg.chain.link_count();
  for (const study::SampleOutcome& o : result.outcomes) {
    if (o.leg.status != sim::LegStatus::ok) continue;
    const std::vector<sim::LegSample>& tr = o.leg.trajectory;
    for (std::size_t n = 0; n < tr.size(); ++n) {
      if (n % step != 0 && n + 1 != tr.size()) continue;
      out << o.id << ',' << format_number(tr[n].t_s);
      for (int k = 0; k < 3; ++k) {
        if (!sim::has_joint(links, k)) {  // a two-link leg's ankle: empty cells
          out << ",,";
          continue;
        }
        out << ',' << format_number(tr[n].joint_rate_rad_s[k]) << ',' << format_number(tr[n].torque_nm[k]);
      }
      out << '\n';
    }
  }
}

void write_figure_data(const study::StudyResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream trajectories, joints;
  write_trajectories_csv(trajectories, result, plan_trajectories(result));
  write_file_atomically(dir / "trajectories.csv", trajectories.str());
  write_joints_csv(joints, result);
  write_file_atomically(dir / "joints.csv", joints.str());
  std::ostringstream spectrum;
  write_spectrum_csv(spectrum, torque_spectrum(result));
  write_file_atomically(dir / "spectrum.csv", spectrum.str());
}

}  // namespace seareq::io
