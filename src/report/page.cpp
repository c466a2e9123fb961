#include <numbers>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/figures.hpp"
#include "seareq/report/report.hpp"
#include "seareq/report/svg.hpp"
#include "seareq/study/actuators.hpp"

namespace seareq::report {
namespace {

constexpr const char* kCss = R"css(
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, Helvetica, sans-serif; color: #1a1a1a;
       max-width: 1160px; margin: 24px auto; padding: 0 20px; line-height: 1.45; font-size: 15px; }
h1 { font-size: 24px; margin-bottom: 4px; } h2 { font-size: 19px; border-bottom: 1px solid #bbb; padding-bottom: 3px;
     margin-top: 34px; }
p.meta { color: #555; margin-top: 0; } pre.statement { font-family: inherit; white-space: pre-wrap; font-size: 15px; background: #f3f6fa; border-left: 4px solid #0072b2;
     padding: 8px 12px; }
table.data { border-collapse: collapse; margin: 14px 0 22px; font-size: 14px; }
table.data caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 6px; }
table.data th, table.data td { border-bottom: 1px solid #ddd; padding: 4px 12px; text-align: left; vertical-align: top; }
table.data th { background: #f0f0f0; border-bottom: 2px solid #999; }
figure { margin: 18px 0 30px; } figcaption { font-size: 14px; color: #333; max-width: 1000px; margin-top: 6px; }
svg.plot { display: block; max-width: 100%; height: auto; font-family: inherit; }
svg .frame { fill: none; stroke: #333; stroke-width: 1; }
svg .grid { stroke: #e3e3e3; stroke-width: 1; }
svg .tick { stroke: #333; stroke-width: 1; }
svg .tick-label { font-size: 12px; fill: #222; } svg .axis-title { font-size: 13px; fill: #111; }
svg .panel-title { font-size: 14px; font-weight: bold; fill: #111; } svg .legend { font-size: 12px; fill: #222; }
svg .cell { stroke: #fff; stroke-width: 1; }
svg .cell-label { font-size: 11px; fill: #fff; paint-order: stroke; stroke: #000; stroke-width: 2px; }
svg .cell-label.dark { fill: #111; stroke: #fff; }
svg .meets { stroke: none; } svg .threshold { stroke: #000; stroke-width: 2.5; }
svg .threshold-label { font-size: 12px; fill: #111; font-weight: bold; }
svg .chosen { fill: none; stroke: #e4002b; stroke-width: 3; } svg .pareto { fill: #fff; stroke: #111; stroke-width: 1.5; }
svg .frontier { fill: none; stroke: #e4002b; stroke-width: 2.5; stroke-linejoin: round; stroke-linecap: round; }
svg .frontier-halo { fill: none; stroke: #fff; stroke-width: 6; stroke-linejoin: round; stroke-linecap: round; }
svg .ci95-bar { stroke: #000; stroke-width: 2; } svg .ci95-halo { stroke: #fff; stroke-width: 5; }
svg .requirement-point { fill: #fff; stroke: #000; stroke-width: 2; }
svg .lookup { fill: none; stroke: #0072b2; stroke-width: 2.2; } svg .lookup-band { fill: #0072b2; fill-opacity: 0.22; stroke: none; }
svg .lookup-point { fill: #0072b2; } svg .lookup-edge { fill: #fff; stroke: #555; stroke-width: 1.5; }
svg .actuator-point { fill: #e69f00; stroke: #000; stroke-width: 1.5; }
svg .trajectory { fill: none; stroke-width: 1.6; } svg .trajectory.ideal { stroke: #000; stroke-width: 2.2;
     stroke-dasharray: 6 4; }
svg .error { fill: none; stroke-width: 1.6; } svg .zero { stroke: #888; stroke-width: 1; }
svg .bode { fill: none; stroke: #000; stroke-width: 2; } svg .minus3db { stroke: #777; stroke-width: 1.2; stroke-dasharray: 4 3; }
svg .bandwidth { stroke: #e4002b; stroke-width: 2; stroke-dasharray: 7 4; }
svg .spectrum { fill: none; stroke-width: 1.8; } svg .spectrum.knee { stroke: #0072b2; } svg .spectrum.ankle { stroke: #d55e00; }
svg .spectrum.p95 { stroke-dasharray: 5 3; }
svg .legend-ideal { stroke: #000; stroke-width: 2.2; stroke-dasharray: 6 4; } svg .legend-sea { stroke-width: 2.5; }
svg .sample { stroke: none; fill-opacity: 0.8; }
svg .point, svg .legend-point { fill: #0072b2; fill-opacity: 0.25; }
svg .envelope { fill: none; stroke: #d55e00; stroke-width: 1.8; stroke-dasharray: 5 3; }
svg .sea-envelope { fill: none; stroke: #0072b2; stroke-width: 1.6; }
svg .torque-speed-line { fill: none; stroke: #0072b2; stroke-width: 1.2; stroke-dasharray: 2 2; }
svg .torque-speed-line.given { stroke: #009e73; stroke-width: 1.6; stroke-dasharray: 8 3; }
p.empty { color: #a00; }
)css";

}  // namespace

std::string_view page_css() { return kCss; }

std::string report_html(const ResultsData& data) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>seareq report</title><style>";
  html.append(kCss).append("</style></head><body>");
  html.append("<h1>SEA requirements for a three-link leg</h1><p class=\"meta\">seareq report of <code>");
  html.append(escape(data.dir.string())).append("</code>: ").append(std::to_string(data.samples.rows.size()));
  html.append(" samples of the SLIP box, ").append(std::to_string(data.rounds.size())).append(" SEA rounds.</p>");
  html.append(requirement_tables(data));
  html.append(studied_table(data));
  int figure = 1;
  html.append("<section id=\"rounds\"><h2>3 Pooled RMSE per round (paper Figs. 5, 7, 8)</h2>");
  if (data.rounds.empty()) html.append("<p class=\"empty\">No round ran.</p>");
  for (const RoundTable& r : data.rounds)
    html.append(r.info.value("design", false) ? design_figure(r, figure++) : heatmap_figure(data, r, figure++));
  html.append("</section><section id=\"lookup-section\"><h2>4 Lookup: one bound as a function of another parameter</h2>");
  html.append(lookup_figure(data, figure++));
  html.append("</section><section id=\"frequency-section\"><h2>5 Why this ωn: bandwidth against the task's torques</h2>");
  html.append(frequency_figure(data, figure++));
  html.append("</section><section id=\"trajectory-section\"><h2>6 Ideal versus SEA trajectories (paper Fig. 6)</h2>");
  html.append(trajectory_figure(data, figure++));
  html.append(tracking_error_figure(data, figure++));
  html.append("</section><section id=\"coverage-section\"><h2>7 Sampling coverage of the SLIP box</h2>");
  html.append(coverage_figure(data, figure++));
  html.append("</section><section id=\"torque-speed-section\"><h2>8 Joint torque–speed envelopes</h2>");
  html.append(torque_speed_figure(data, figure++));
  html.append("</section></body></html>\n");
  return html;
}

std::vector<ActuatorPoint> actuator_points(const sim::ActuatorSet& actuators, const std::string& source, int links) {
  std::vector<ActuatorPoint> points;
  std::vector<std::string> joints;
  for (int j = 0; j < 3; ++j) {
    if (!sim::has_joint(links, j)) continue;  // a two-link leg's ankle: no actuator there to mark
    const sim::JointActuator& a = actuators.joints[j];
    actuator::SeaParams p{};
    if (a.model == sim::ActuatorModel::parametric) p = a.parametric.sea;
    else if (a.model == sim::ActuatorModel::physical) p = actuator::equivalent_parametric(a.physical).params;
    else continue;
    const std::array<double, 4> v{p.omega_n_rad_s / (2.0 * std::numbers::pi), p.xi, p.ks_nm_per_rad, p.rho_per_s};
    std::size_t k = 0;
    while (k < points.size() && points[k].values != v) ++k;
    if (k == points.size()) {
      points.push_back({"", v});
      joints.emplace_back();
    }
    joints[k].append(joints[k].empty() ? "" : " and ").append(sim::kJointNames[j]);
  }
  for (std::size_t k = 0; k < points.size(); ++k) points[k].label = joints[k] + (source.empty() ? "" : " (" + source + ")");
  return points;
}

std::filesystem::path write_report(const std::filesystem::path& dir, const std::filesystem::path& shown_as,
                                   const std::optional<sim::ActuatorSet>& actuator, const std::string& actuator_source) {
  std::string html;
  try {
    ResultsData data = read_results_dir(dir);
    data.config = load_studied_config(dir);
    const int links = data.config ? data.config->leg.chain.link_count() : 3;
    if (actuator) {
      data.actuators = actuator_points(*actuator, actuator_source, links);
      for (int j = 0; j < 3; ++j) {  // its torque–speed lines (the study's own limits are in actuator_envelopes)
        const sim::JointActuator& a = actuator->joints[j];
        if (!sim::has_joint(links, j) || a.model == sim::ActuatorModel::ideal || !a.limits().limits_torque()) continue;
        data.actuator_lines.push_back({std::string(sim::kJointNames[j]), a.limits().peak_torque_nm,
                                       a.limits().no_load_speed_rad_s, actuator_source});
      }
    } else if (data.config) {
      try {  // the config's tables, when they fix the actuator (in the paper's study the rounds give its values)
        data.actuators = actuator_points(study::fixed_actuators(data.config->actuators, data.config->controller_sampling),
                                         "[actuator.*] of the study config", links);
      } catch (const InputError&) {
      }
    }
    if (!shown_as.empty()) data.dir = shown_as;
    html = report_html(data);
  } catch (const nlohmann::json::exception& e) {
    std::string what = (dir / "requirements.json").string();
    what.append(": unexpected content (").append(e.what()).append("); expected requirements.json as written by `seareq run`");
    throw InputError(what);
  }
  const std::filesystem::path path = dir / "report.html";
  io::write_file_atomically(path, html);
  return path;
}

}  // namespace seareq::report
