#include "seareq/study/accuracy.hpp"

#include <algorithm>
#include <cmath>

#include "seareq/core/error.hpp"

namespace seareq::study {
namespace {

ode::Tolerances& tolerances_of(StudyConfig& config, IntegrationStage stage) {
  switch (stage) {
    case IntegrationStage::slip: return config.shooting.stance.tolerances;
    case IntegrationStage::ideal_leg: return config.leg.tolerances;
    case IntegrationStage::sea_leg: return config.leg.sea_tolerances;
  }
  return config.leg.sea_tolerances;
}

double relative_change(double value, double reference) {
  if (value == reference) return 0.0;
  return std::fabs(value - reference) / std::max(std::fabs(reference), 1e-300);
}

void compare_samples(const StudyResult& a, const StudyResult& ref, ResultChanges& c) {
  if (a.outcomes.size() != ref.outcomes.size()) {
    c.same_statuses = false;
    return;
  }
  for (std::size_t k = 0; k < a.outcomes.size(); ++k) {
    const SampleOutcome& x = a.outcomes[k];
    const SampleOutcome& r = ref.outcomes[k];
    if (x.slip.status != r.slip.status || x.leg.status != r.leg.status) c.same_statuses = false;
    if (x.slip.status != slip::SlipStatus::ok || r.slip.status != slip::SlipStatus::ok) continue;
    c.k_opt = std::max(c.k_opt, relative_change(x.slip.k_opt_n_per_m, r.slip.k_opt_n_per_m));
    c.slip_stance_time = std::max(c.slip_stance_time, relative_change(x.slip.stance_time_s, r.slip.stance_time_s));
    if (x.leg.status != sim::LegStatus::ok || r.leg.status != sim::LegStatus::ok) continue;
    c.leg_stance_time = std::max(c.leg_stance_time, relative_change(x.leg.stance_time_s, r.leg.stance_time_s));
    for (int j = 0; j < 3; ++j) {
      c.peak_torque = std::max(
          c.peak_torque, relative_change(x.leg.envelope.peak_torque_nm[j], r.leg.envelope.peak_torque_nm[j]));
    }
  }
}

// The ids of the samples that are ok at stage 3, in the order of GridPoint::per_sample_rmse_m.
std::vector<int> stage3_ok_ids(const StudyResult& result) {
  std::vector<int> ids;
  for (const SampleOutcome& o : result.outcomes)
    if (o.slip.status == slip::SlipStatus::ok && o.leg.status == sim::LegStatus::ok) ids.push_back(o.id);
  return ids;
}

bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (relative_change(a[k], b[k]) > 1e-9) return false;
  return true;
}

bool same_fixed(const std::vector<FixedValue>& a, const std::vector<FixedValue>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].param != b[k].param || a[k].value.value != b[k].value.value) return false;
  return true;
}

void compare_round(const RoundResult& a, const RoundResult& ref, const std::vector<int>& ids, ResultChanges& c) {
  if (a.ran != ref.ran || a.point.line != ref.point.line || a.frontier.size() != ref.frontier.size()) {
    c.same_requirements = false;
    return;
  }
  for (std::size_t l = 0; l < a.frontier.size(); ++l) {
    const FrontierLine &x = a.frontier[l], &r = ref.frontier[l];
    if (x.status != r.status) c.same_requirements = false;
    else if (x.refined()) c.crossing = std::max(c.crossing, relative_change(x.crossing, r.crossing));
  }
  // A round whose grid comes from an earlier round's refined crossing sits at slightly different points in
  // the two runs: its per-sample RMSEs are not comparable (its crossings are).
  if (a.grid.size() != ref.grid.size() || !same_values(a.x_values, ref.x_values) ||
      !same_values(a.y_values, ref.y_values) || !same_fixed(a.spec.fixed, ref.spec.fixed)) {
    return;
  }
  for (std::size_t p = 0; p < a.grid.size(); ++p) {
    const GridPoint& g = a.grid[p];
    const GridPoint& gr = ref.grid[p];
    if (g.per_sample_rmse_m.size() != gr.per_sample_rmse_m.size() || g.n_failed != gr.n_failed) {
      c.same_statuses = false;
      continue;
    }
    for (std::size_t s = 0; s < g.per_sample_rmse_m.size(); ++s) {
      const double value = g.per_sample_rmse_m[s], reference = gr.per_sample_rmse_m[s];
      c.rmse_abs_m = std::max(c.rmse_abs_m, std::fabs(value - reference));
      const double change = relative_change(value, reference);
      if (change <= c.rmse) continue;
      c.rmse = change;
      c.worst_rmse_m = reference;
      c.worst_rmse_where = "round " + a.spec.name + ", ωn " + format_number(g.values[0]) + " Hz, ξ " +
                           format_number(g.values[1]) + ", Ks " + format_number(g.values[2]) + ", ρ " +
                           format_number(g.values[3]) + ", sample id " +
                           (s < ids.size() ? std::to_string(ids[s]) : "?");
    }
  }
}

}  // namespace

StudyConfig with_scaled_tolerances(StudyConfig config, IntegrationStage stage, double factor) {
  ode::Tolerances& t = tolerances_of(config, stage);
  t.abs *= factor;
  t.rel *= factor;
  return config;
}

StudyConfig with_scaled_tolerances(StudyConfig config, double factor) {
  for (IntegrationStage stage : {IntegrationStage::slip, IntegrationStage::ideal_leg, IntegrationStage::sea_leg})
    config = with_scaled_tolerances(std::move(config), stage, factor);
  return config;
}

StudyConfig with_tolerance(StudyConfig config, IntegrationStage stage, double tolerance) {
  ode::Tolerances& t = tolerances_of(config, stage);
  t.abs = tolerance;
  t.rel = tolerance;
  return config;
}

ResultChanges compare_results(const StudyResult& result, const StudyResult& reference) {
  ResultChanges changes;
  compare_samples(result, reference, changes);
  if (result.rounds.size() != reference.rounds.size()) {
    changes.same_requirements = false;
    return changes;
  }
  const std::vector<int> ids = stage3_ok_ids(result);
  for (std::size_t r = 0; r < result.rounds.size(); ++r)
    compare_round(result.rounds[r], reference.rounds[r], ids, changes);
  return changes;
}

}  // namespace seareq::study
