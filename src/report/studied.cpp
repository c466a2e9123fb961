// "What was studied": the config a reader needs to judge the result — the robot, the controller, the gaits and
// how they were sampled, the SEA model and each round's criterion — from the run's resolved config.toml.
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"
#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

std::string list(const std::vector<leg::Link>& links, double leg::Link::*field, int digits = 4) {
  std::string s;
  for (const leg::Link& l : links) s.append(s.empty() ? "" : ", ").append(label(l.*field, digits));
  return s;
}

std::string row(const char* group, const char* key, const std::string& item, const std::string& value_html) {
  std::string s = "<tr class=\"studied\" data-group=\"";
  s.append(group).append("\" data-key=\"").append(key).append("\"><td>").append(group).append("</td><td>");
  return s.append(escape(item)).append("</td><td>").append(value_html).append("</td></tr>");
}

std::string value_of(const study::ValueSource& v) {
  if (!v.from_round.empty()) return std::string("round ").append(v.from_round).append("'s bound");
  return label(v.value);
}

// The statistic judged: Eq. 11's pooled RMSE, or the 95th percentile or worst of the per-sample RMSEs.
std::string statistic_text(study::Statistic statistic) {
  switch (statistic) {
    case study::Statistic::pooled: return "pooled RMSE";
    case study::Statistic::p95: return "95th percentile of the per-sample RMSE";
    case study::Statistic::max: return "worst per-sample RMSE";
  }
  return "";
}

// Where a relative criterion's reference lies, as the criterion states it (docs/method.md §6).
std::string reference_text(const study::Criterion& c) {
  std::string explicit_entries;
  for (study::SeaParam p : study::kSeaParams) {
    const std::optional<double>& v = c.reference[static_cast<int>(p)];
    if (!v) continue;
    if (!explicit_entries.empty()) explicit_entries.append(", ");
    explicit_entries.append(study::key_of(p)).append(" = ").append(label(*v));
  }
  if (!explicit_entries.empty()) {
    return "the reference point " + explicit_entries + " (other parameters at the round's least demanding end or "
                                                       "fixed value)";
  }
  if (!c.round.empty()) return "round " + c.round + "'s reference point";
  return "the least demanding corner of this round's grid";
}

std::string criterion_text(const study::Criterion& c) {
  const std::string statistic = statistic_text(c.statistic);
  switch (c.kind) {
    case study::Criterion::Kind::rmse:
      return statistic + " ≤ " + label(c.value * 1e3) + " mm";
    case study::Criterion::Kind::reduction_min:
      return statistic + " ≤ (1 − " + label(c.value) + ") × its value at " + reference_text(c);
    case study::Criterion::Kind::rmse_of_round:
      return statistic + " ≤ the threshold round " + c.round + " held its requirement to";
  }
  return "";
}

std::string tolerance(const ode::Tolerances& t) {
  return std::string("abs ").append(label(t.abs)).append(", rel ").append(label(t.rel));
}

}  // namespace

std::optional<study::StudyConfig> load_studied_config(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "config.toml";
  if (!std::filesystem::exists(file)) return std::nullopt;
  return io::load_config_file(file);
}

std::string studied_table(const ResultsData& data) {
  std::string s = "<section id=\"studied\"><h2>2 What was studied</h2>";
  if (!data.config) {
    return s.append("<p class=\"empty\">config.toml is absent from the results directory, so the robot, the "
                    "gaits and the criteria cannot be shown; <code>seareq run</code> writes it.</p></section>");
  }
  const study::StudyConfig& c = *data.config;
  const leg::LegChain& chain = c.leg.chain;
  const bool two = chain.link_count() == 2;  // a two-segment leg: knee and hip, no posture rule
  const leg::Reach reach = sim::leg_reach(c.leg);
  s.append("<table id=\"studied-table\" class=\"data\"><caption>Table 5. What was studied (the run's config.toml; "
           "docs/method.md explains every entry).</caption><thead><tr><th>Part</th><th>Item</th><th>Value</th></tr>"
           "</thead><tbody>");
  const std::string links = std::string(two ? "shank, thigh: L = " : "foot, shin, thigh: L = ") + list(chain.links, &leg::Link::length_m) + " m; m = " +
                            list(chain.links, &leg::Link::mass_kg) + " kg; COM " +
                            list(chain.links, &leg::Link::com_offset_m) + " m above the lower joint; I = " +
                            list(chain.links, &leg::Link::inertia_com_kg_m2) + " kg·m² about the COM";
  s.append(row("robot", "robot.links",
               two ? "links (paw pivot passive; knee SEA; hip ideal)" : "links (paw pivot passive; ankle, knee SEAs; hip ideal)",
               escape(links)));
  s.append(row("robot", "robot.body_mass_kg", "body mass (point mass at the hip; also the SLIP mass)",
               label(chain.body_mass_kg) + " kg; g = " + label(chain.gravity_m_s2) + " m/s²"));
  s.append(row("robot", "robot.mass_model", "mass model",
               c.mass_model == leg::MassModel::distal_point ? "distal_point (link mass at its upper joint)"
                                                           : "uniform_rod (COM mid-link, I = mL²/12)"));
  s.append(row("robot", "robot.posture", "posture rule",
               (two ? std::string("none (two segments: no redundancy)")
                : std::holds_alternative<leg::Pantograph>(c.leg.posture)
                    ? std::string("pantograph (foot parallel to thigh)")
                    : "coupled (ankle angle = −" + label(std::get<leg::CoupledAnkle>(c.leg.posture).ankle_knee_ratio) +
                          " × knee angle)") +
                   ", knee " + (leg::knee_of(c.leg.posture) == leg::KneeBranch::forward ? "forward" : "backward")));
  s.append(row("robot", "robot.min_fold_deg",
               two ? "fold margin (smallest interior angle at the knee)"
                   : "fold margin (smallest interior angle at ankle and knee)",
               label(rad_to_deg(leg::min_fold_rad_of(c.leg.posture))) + "°: reachable leg length " + label(reach.r_min_m) +
                   " m ≤ r &lt; " + label(reach.r_max_m) + " m"));
  s.append(row("controller", "controller", "impedance control (Eq. 3): posture PD",
               "kp = " + label(c.leg.gains.kp_per_s2) + " 1/s², kd = " + label(c.leg.gains.kd_per_s) +
                   " 1/s; leg stiffness k_opt per gait from Shooting K"));
  std::string box;
  for (const sampling::ParameterRange& r : c.box.ranges) {
    if (!box.empty()) box.append("; ");
    box.append(r.name == "theta0_deg" ? std::string("θ0") : escape(r.name)).append(" ∈ [").append(label(r.lo)).append(", ").append(label(r.hi)).append("]");
    if (!r.unit.empty()) box.append(" ").append(escape(r.unit));
  }
  s.append(row("gaits", "slip.box", "SLIP box (touchdown l0, u, v, θ0)", box));
  s.append(row("gaits", "sampling", "sampling",
               std::string(sampling::to_string(c.sampling.method)) + ", N = " + std::to_string(c.sampling.n) +
                   ", seed " + std::to_string(c.sampling.seed) +
                   (c.sampling.method == sampling::SamplingMethod::ihs
                        ? ", duplication D = " + std::to_string(c.sampling.duplication)
                        : std::string()) +
                   (c.sampling.method != sampling::SamplingMethod::ihs && c.sampling.method != sampling::SamplingMethod::lhs
                        ? std::string()
                        : c.sampling.jitter ? ", jittered in each cell" : ", cell centres")));
  s.append(row("gaits", "shooting", "Shooting K scan",
               "k l0/(m g) ∈ [" + label(c.shooting.k_dimless_min) + ", " + label(c.shooting.k_dimless_max) + "], " +
                   std::to_string(c.shooting.scan_points) + " points, relative tolerance " +
                   label(c.shooting.k_rel_tol)));
  s.append(row("SEA", "sea", two ? "SEA model (Eq. 10) at the knee" : "SEA model (Eq. 10) at knee and ankle",
               std::string("initial state ") + (c.sea_initial == actuator::SeaInitial::steady ? "steady (τs(0) = τd(0))"
                                                                                             : "unloaded (τs(0) = 0)") +
                   "; RMSE over N_pts = " + std::to_string(c.leg.rmse_points) + " instants per stance" +
                   (c.ideal_actuators_in_rounds ? "; DIAGNOSTIC: ideal actuators in every round" : "")));
  s.append(row("SEA", "integration", "integration tolerances",
               "SLIP " + tolerance(c.shooting.stance.tolerances) + "; ideal leg " + tolerance(c.leg.tolerances) +
                   "; SEA leg " + tolerance(c.leg.sea_tolerances)));
  for (const study::RoundSpec& r : c.rounds) {
    std::string fixed;
    for (const study::FixedValue& f : r.fixed)
      fixed.append(fixed.empty() ? "" : ", ").append(study::key_of(f.param)).append(" = ").append(value_of(f.value));
    std::string what = escape(study::key_of(c, r.x.param)) + " ∈ [" + escape(value_of(r.x.min)) + ", " +
                       escape(value_of(r.x.max)) + "] × " + escape(study::key_of(c, r.y.param)) + " ∈ [" +
                       escape(value_of(r.y.min)) + ", " + escape(value_of(r.y.max)) + "], " +
                       std::to_string(r.x.points) + " × " + std::to_string(r.y.points) + " points" +
                       (fixed.empty() ? "" : "; fixed " + escape(fixed)) + "; criterion: " +
                       escape(criterion_text(r.criterion)) +
                       (r.lookup ? "; a lookup (maps the trade-off, sets no requirement)" : "");
    s.append(row("criteria", "rounds", "round " + r.name, what));
  }
  std::string demanding;
  for (study::SeaParam p : study::kSeaParams) {
    if (!demanding.empty()) demanding.append(", ");
    demanding.append(symbol(std::string(study::key_of(p)))).append(" ");
    demanding.append(c.demanding[static_cast<int>(p)] == study::Demanding::higher ? "higher" : "lower");
  }
  for (std::size_t k = 0; k < c.key_params.size(); ++k)  // the swept keys'
    demanding.append(", ").append(c.key_params[k].path).append(" ").append(
        c.key_params[k].demanding == study::Demanding::higher ? "higher" : "lower");
  s.append(row("criteria", "requirements", "harder to build when", escape(demanding)));
  return s.append("</tbody></table></section>");
}

}  // namespace seareq::report
