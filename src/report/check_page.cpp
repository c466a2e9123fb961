// check.html: what `seareq check` found, gait by gait, and what limits the actuator (check_page.hpp).
#include "seareq/report/check_page.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seareq/core/error.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/report.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

constexpr const char* kCheckCss = R"css(
p.verdict { font-size: 17px; font-weight: bold; padding: 8px 12px; border-left: 5px solid; }
p.verdict.pass { background: #eef8f0; border-color: #1b7f3b; } p.verdict.fail { background: #fbeeee; border-color: #b3122b; }
ul.warnings { color: #8a4b00; margin: 0; padding-left: 18px; }
tr.gait.fail td, tr.limit.exceeded td { color: #b3122b; }
svg .gait { stroke: #fff; stroke-width: 0.8; } svg .gait.pass { fill: #1b7f3b; } svg .gait.fail { fill: #b3122b; }
svg .legend-gait.pass { fill: #1b7f3b; } svg .legend-gait.fail { fill: #b3122b; }
svg .operating { stroke: #fff; stroke-width: 0.6; fill-opacity: 0.8; } svg .operating.pass { fill: #1b7f3b; }
svg .operating.fail { fill: #b3122b; }
)css";

std::string td(const std::string& content) { return "<td>" + content + "</td>"; }
std::string th(const std::string& content) { return "<th>" + content + "</th>"; }
std::string number(double v, int digits = 4) { return std::isfinite(v) ? label(v, digits) : "–"; }
double rad_s_to_hz(double w) { return w / (2.0 * std::numbers::pi); }

std::string point_text(const actuator::SeaParams& p) {
  return "ωn " + number(rad_s_to_hz(p.omega_n_rad_s)) + " Hz, ξ " + number(p.xi) + ", Ks " + number(p.ks_nm_per_rad) +
         " N·m/rad, ρ " + number(p.rho_per_s) + " 1/s";
}

std::string limits_text(const actuator::ActuatorLimits& l) {
  std::string s;
  if (l.peak_torque_nm > 0.0) s += "peak torque " + number(l.peak_torque_nm) + " N·m";
  if (l.no_load_speed_rad_s > 0.0) s += (s.empty() ? "" : ", ") + ("no-load speed " + number(l.no_load_speed_rad_s) + " rad/s");
  if (l.max_deflection_rad > 0.0) s += (s.empty() ? "" : ", ") + ("travel " + number(l.max_deflection_rad) + " rad");
  return s.empty() ? "none" : s;
}

// Every table lists only the joints the leg has (a two-link leg: knee and hip, sim::has_joint).
std::string actuator_table(const sim::ActuatorSet& actuators, int links) {
  std::string s = "<table id=\"actuator-table\" class=\"data\"><caption>Table 1. The actuators checked (joint side of "
                  "the gearbox).</caption><thead><tr>" + th("Joint") + th("Model") + th("Parameters") +
                  th("Limits") + "</tr></thead><tbody>";
  for (int j = 0; j < 3; ++j) {
    if (!sim::has_joint(links, j)) continue;
    const sim::JointActuator& a = actuators.joints[j];
    std::string params;
    if (a.model == sim::ActuatorModel::parametric) {
      params = point_text(a.parametric.sea) + " (Eq. 10)";
    } else if (a.model == sim::ActuatorModel::physical) {
      const actuator::PhysicalSea& p = a.physical.sea;
      params = "Jm " + number(p.jm_kg_m2) + " kg·m², bm " + number(p.bm_nms_per_rad) + " N·m·s/rad, Ks " +
               number(p.ks_nm_per_rad) + " N·m/rad, Kp " + number(p.kp) + ", Kd " + number(p.kd) + " s, Ka " +
               number(p.ka) + "; derivative filter " +
               (std::isinf(a.physical.derivative_filter_hz) ? std::string("none")
                                                            : number(a.physical.derivative_filter_hz) + " Hz") +
               "; torque loop " +
               (a.physical.sampled() ? number(a.physical.torque_loop_rate_hz) + " Hz" : std::string("continuous"));
      if (a.physical.deflection_counts_per_rev > 0.0)
        params += ", deflection sensor " + number(a.physical.deflection_counts_per_rev) + " counts/rev";
      if (a.physical.torque_noise_nm > 0.0) params += ", torque noise " + number(a.physical.torque_noise_nm) + " N·m";
      const actuator::Equivalent eq = actuator::equivalent_parametric(a.physical);
      params += "<br>Eqs. 6–9: " + point_text(eq.params);
      if (!eq.warnings.empty()) {
        params += "<ul class=\"warnings\">";
        for (const std::string& w : eq.warnings) params += "<li>" + escape(w) + "</li>";
        params += "</ul>";
      }
    } else {
      params = "delivers the command";
    }
    s += "<tr class=\"actuator\" data-joint=\"" + std::string(sim::kJointNames[j]) + "\" data-model=\"" +
         std::string(sim::to_string(a.model)) + "\">" + td(std::string(sim::kJointNames[j])) +
         td(std::string(sim::to_string(a.model))) + td(params) +
         td(a.model == sim::ActuatorModel::ideal ? "–" : limits_text(a.limits())) + "</tr>";
  }
  const sim::ControllerSampling& c = actuators.controller;
  s += "</tbody></table><p id=\"controller\">Impedance controller: ";
  if (!c.sampled()) {
    s += "continuous (it reads the true joint state).</p>";
  } else {
    s += "sampled at " + number(c.rate_hz) + " Hz with a zero-order hold, " + std::to_string(c.delay_samples) +
         " samples of delay, encoders of " +
         (c.sensors.encoder_counts_per_rev > 0.0 ? number(c.sensors.encoder_counts_per_rev) + " counts per turn"
                                                 : std::string("infinite resolution")) +
         ", angle noise " + number(c.sensors.angle_noise_rad) + " rad, velocity filter " +
         (c.sensors.velocity_filter_hz > 0.0 ? number(c.sensors.velocity_filter_hz) + " Hz" : std::string("none")) +
         ".</p>";
  }
  return s;
}

std::string reason_table(const study::CheckResult& r) {
  if (r.reason_counts.empty()) return "<p id=\"no-reasons\">Every gait passes.</p>";
  std::string s = "<p>A gait may fail for several reasons; torque and speed say which limit acted during its "
                  "stance.</p><table id=\"reason-table\" class=\"data\"><caption>Table 2. Gaits per reason.</caption>"
                  "<thead><tr>" + th("Reason") + th("Gaits") + "</tr></thead><tbody>";
  for (const auto& [reason, count] : r.reason_counts) {
    s += "<tr class=\"reason\" data-reason=\"" + escape(reason) + "\" data-count=\"" + std::to_string(count) + "\">" +
         td(escape(reason)) + td(std::to_string(count)) + "</tr>";
  }
  return s + "</tbody></table>";
}

std::string limit_table(const study::CheckResult& r, const sim::ActuatorSet& actuators) {
  const study::ActuatorEnvelope env = study::actuator_envelope(r.gaits);
  std::string s = "<table id=\"limit-table\" class=\"data\"><caption>Table 3. Peaks over the gaits whose run "
                  "completed against the actuator's limits (joint side), and how long the torque bounds acted.</caption>"
                  "<thead><tr>" + th("Joint") + th("Quantity") + th("Peak") + th("Limit") + th("Peak / limit") +
                  th("Gaits where it acted") + "</tr></thead><tbody>";
  for (int j = 0; j < 3; ++j) {
    const sim::JointActuator& a = actuators.joints[j];
    if (a.model == sim::ActuatorModel::ideal || !sim::has_joint(r.links, j)) continue;
    const actuator::ActuatorLimits& l = a.limits();
    int at_peak = 0, on_line = 0, over_travel = 0;
    for (const study::GaitCheck& g : r.gaits) {
      at_peak += g.usage[j].peak_torque_s > 0.0;
      on_line += g.usage[j].torque_speed_s > 0.0;
      over_travel += l.max_deflection_rad > 0.0 && g.usage[j].peak_deflection_rad > l.max_deflection_rad;
    }
    const sim::JointUsage& m = env.max[j];
    const std::string joint(sim::kJointNames[j]);
    const auto row = [&](const char* quantity, const std::string& name, double peak, double limit, const std::string& unit,
                         const std::string& acted) {
      const bool exceeded = limit > 0.0 && peak > limit;
      s += "<tr class=\"limit" + std::string(exceeded ? " exceeded" : "") + "\" data-joint=\"" + joint +
           "\" data-quantity=\"" + quantity + "\" data-peak=\"" + attr(peak) + "\" data-limit=\"" + attr(limit) + "\">" +
           td(joint) + td(name) + td(number(peak) + " " + unit) +
           td(limit > 0.0 ? number(limit) + " " + unit : "none") + td(limit > 0.0 ? number(peak / limit, 3) : "–") +
           td(acted) + "</tr>";
    };
    const std::string torque_name = a.model == sim::ActuatorModel::physical ? "peak motor torque" : "peak spring torque";
    row("motor_torque", torque_name + " (gait " + std::to_string(env.peak_motor_torque_gait[j]) + ")",
        m.peak_motor_torque_nm, l.peak_torque_nm, "N·m", std::to_string(at_peak) + " at the peak");
    row("motor_speed", "peak motor speed", m.peak_motor_speed_rad_s, l.no_load_speed_rad_s, "rad/s",
        std::to_string(on_line) + " on the torque–speed line");
    row("deflection", "peak spring deflection", m.peak_deflection_rad, l.max_deflection_rad, "rad",
        std::to_string(over_travel) + " beyond the travel");
    row("peak_torque_time", "longest time at the peak torque", m.peak_torque_s * 1e3, 0.0, "ms", "–");
    row("torque_speed_time", "longest time on the torque–speed line", m.torque_speed_s * 1e3, 0.0, "ms", "–");
  }
  return s + "</tbody></table>";
}

std::string lookup_list(const std::vector<LookupMargin>& margins) {
  if (margins.empty()) return "";
  std::string s = "<p>On the study's lookup panels (the bound interpolated at the actuator's own value of the other "
                  "parameter, at the round's fixed values of the remaining two):</p><ul id=\"lookup-margins\">";
  for (const LookupMargin& m : margins) {
    s += "<li class=\"lookup-margin\" data-round=\"" + escape(m.round) + "\" data-param=\"" + escape(m.param) +
         (std::isfinite(m.margin) ? "\" data-margin=\"" + attr(m.margin) : std::string()) + "\" data-meets=\"" +
         (meets_bound(m) ? "true" : "false") + "\">round " + escape(m.round) + ": " + lookup_margin_text(m) + "</li>";
  }
  return s + "</ul>";
}

std::string margin_section(const sim::ActuatorSet& actuators, const std::optional<io::StudyRequirements>& study,
                           int links) {
  if (!study) {
    return "<p id=\"no-margin\">No study was given: <code>seareq check … --study DIR</code> with the results of a "
           "finished <code>seareq run</code> adds the margins of each SEA's (ωn, ξ, Ks, ρ) to its requirements.</p>";
  }
  const nlohmann::json margins = io::check_margins(actuators, study->requirements, links);
  std::string s = "<table id=\"margin-table\" class=\"data\"><caption>Table 4. Each SEA's point (a physical SEA's "
                  "Eq. 6–9 equivalent) against the study's requirements: a margin ≥ 1 meets it.</caption><thead><tr>" +
                  th("Joint") + th("Parameter") + th("Actuator") + th("Required") + th("Margin") + th("Meets") +
                  "</tr></thead><tbody>";
  for (const auto& [joint, params] : margins.items()) {
    for (const auto& [param, m] : params.items()) {
      const bool has_min = m.contains("required_min");
      const double margin = m.value("margin", NAN);
      const std::string required = has_min ? "≥ " + number(m.at("required_min").get<double>())
                                   : m.contains("required_max") ? "≤ " + number(m.at("required_max").get<double>())
                                                                : std::string("–");
      s += "<tr class=\"margin\" data-joint=\"" + escape(joint) + "\" data-param=\"" + escape(param) +
           "\"" + (std::isfinite(margin) ? " data-margin=\"" + attr(margin) + "\"" : std::string()) + ">" + td(escape(joint)) + td(escape(param)) +
           td(number(m.value("actuator", NAN))) + td(required) + td(number(margin, 3)) +
           td(m.value("meets", false) ? "yes" : "no") + "</tr>";
    }
  }
  return s + "</tbody></table>";
}

std::string rmse_figure(const study::CheckResult& r, bool any_sea) {  // any_sea: Fig. 1 is the operating figure
  if (r.gaits.empty()) return "<p class=\"empty\">No gait was checked.</p>";
  const double w = 900, h = 330;
  double top = r.threshold_m;
  for (const study::GaitCheck& g : r.gaits) top = std::max(top, g.rmse_m);
  const auto yr = nice_range(0.0, top * 1e3 * 1.08, 5);
  const auto xr = std::array<double, 2>{0.0, static_cast<double>(r.gaits.size() + 1)};
  const Frame f = make_frame(70, 20, w - 100, h - 100, xr, yr);
  std::string body = axes(f, nice_ticks(1.0, static_cast<double>(r.gaits.size()), 8), nice_ticks(yr[0], yr[1], 5),
                          "gait (in id order)", "RMSE [mm]");
  for (std::size_t k = 0; k < r.gaits.size(); ++k) {
    const study::GaitCheck& g = r.gaits[k];
    body += "<circle class=\"gait " + std::string(g.pass ? "pass" : "fail") + "\" data-id=\"" + std::to_string(g.id) +
            "\" data-rmse-m=\"" + attr(g.rmse_m) + "\" data-pass=\"" + (g.pass ? "true" : "false") + "\" cx=\"" +
            attr(std::round(f.x(static_cast<double>(k + 1)) * 10) / 10) + "\" cy=\"" +
            attr(std::round(f.y(std::min(g.rmse_m * 1e3, yr[1])) * 10) / 10) + "\" r=\"3.5\"><title>gait " +
            std::to_string(g.id) + ": " + number(g.rmse_m * 1e3) + " mm" + (g.reason.empty() ? "" : " (" + escape(g.reason) + ")") +
            "</title></circle>";
  }
  if (std::isfinite(r.threshold_m)) {
    const double y = f.y(r.threshold_m * 1e3);
    body += "<line class=\"threshold\" data-threshold-m=\"" + attr(r.threshold_m) + "\" x1=\"" + attr(f.left) +
            "\" y1=\"" + attr(y) + "\" x2=\"" + attr(f.left + f.width) + "\" y2=\"" + attr(y) + "\"/>";
  }
  const double ly = h - 22;
  body += "<g class=\"legend-item\"><circle class=\"legend-gait pass\" cx=\"76\" cy=\"" + attr(ly - 4) +
          "\" r=\"4\"/>" + text(86, ly, "gait passes", "start", "legend") + "</g>";
  body += "<g class=\"legend-item\"><circle class=\"legend-gait fail\" cx=\"206\" cy=\"" + attr(ly - 4) +
          "\" r=\"4\"/>" + text(216, ly, "gait fails", "start", "legend") + "</g>";
  body += "<g class=\"legend-item\">" + line("threshold", 326, ly - 4, 356, ly - 4) +
          text(364, ly, "threshold " + number(r.threshold_m * 1e3) + " mm", "start", "legend") + "</g>";
  std::string out = "<figure class=\"figure\" id=\"fig-check-rmse\">";
  out += svg_element("check-rmse", "plot", w, h, body, "RMSE of each gait against the threshold");
  out += "<figcaption><b>Fig. " + std::string(any_sea ? "2" : "1") + ".</b> The hip-height RMSE of each checked gait (" + std::to_string(r.gaits.size()) +
         ", in id order) against the study's threshold. The verdict is the criterion's " +
         std::string(study::to_string(r.statistic)) + " RMSE over all of them (" + number(r.statistic_m * 1e3) +
         " mm); a gait also fails when its run did not complete or its spring passed its travel.</figcaption></figure>";
  return out;
}

std::string gait_table(const study::CheckResult& r, const sim::ActuatorSet& actuators) {
  std::string s = "<table id=\"gait-table\" class=\"data\"><caption>Table 5. Gait by gait (check.csv has every "
                  "column).</caption><thead><tr>" + th("Gait") + th("Status") + th("RMSE [mm]") + th("Pass") +
                  th("Reason");
  for (int j = 0; j < 3; ++j) {
    if (actuators.joints[j].model == sim::ActuatorModel::ideal || !sim::has_joint(r.links, j)) continue;
    const std::string n(sim::kJointNames[j]);
    s += th(n + " peak motor torque [N·m]") + th(n + " peak motor speed [rad/s]") + th(n + " peak deflection [rad]");
  }
  s += "</tr></thead><tbody>";
  for (const study::GaitCheck& g : r.gaits) {
    s += "<tr class=\"gait" + std::string(g.pass ? "" : " fail") + "\" data-id=\"" + std::to_string(g.id) +
         "\" data-pass=\"" + (g.pass ? "true" : "false") + "\">" + td(std::to_string(g.id)) +
         td(std::string(sim::to_string(g.status))) + td(number(g.rmse_m * 1e3)) + td(g.pass ? "yes" : "no") +
         td(g.reason.empty() ? "–" : escape(g.reason));
    for (int j = 0; j < 3; ++j) {
      if (actuators.joints[j].model == sim::ActuatorModel::ideal || !sim::has_joint(r.links, j)) continue;
      s += td(number(g.usage[j].peak_motor_torque_nm)) + td(number(g.usage[j].peak_motor_speed_rad_s)) +
           td(number(g.usage[j].peak_deflection_rad));
    }
    s += "</tr>";
  }
  return s + "</tbody></table>";
}

}  // namespace

std::vector<LookupMargin> study_lookup_margins(const std::filesystem::path& study_dir, const sim::ActuatorSet& actuators,
                                               int links, std::string* why_none) {
  try {
    ResultsData data = read_results_dir(study_dir);
    data.actuators = actuator_points(actuators, "", links);
    return lookup_margins(data);
  } catch (const InputError& e) {
    if (why_none != nullptr) *why_none = e.what();
    return {};
  }
}

std::string check_html(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                       const std::optional<io::StudyRequirements>& study, const CheckSources& sources) {
  const std::string operating = check_operating_figure(result, actuators);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>seareq check</title><style>";
  html.append(page_css()).append(kCheckCss).append("</style></head><body>");
  html += "<h1>Does this actuator do the task?</h1><p class=\"meta\">seareq check of <code>" +
          escape(sources.actuator_file) + "</code> against " +
          (sources.config_file.empty() ? std::string("the paper's study")
                                       : "<code>" + escape(sources.config_file) + "</code>") +
          ": " + std::to_string(result.n_gaits) + " gaits that are ok at the study's ideal-leg stage.</p>";
  html += "<p id=\"verdict\" class=\"verdict " + std::string(result.pass ? "pass" : "fail") + "\">" +
          escape(study::check_verdict(result)) + "</p>";
  html += "<p id=\"threshold\">Threshold " + number(result.threshold_m * 1e3) + " mm: " +
          escape(result.threshold_source) + ".</p>";
  html += "<section id=\"actuators-section\"><h2>1 The actuators</h2>" + actuator_table(actuators, result.links) + "</section>";
  html += "<section id=\"reasons-section\"><h2>2 Why gaits fail</h2>" + reason_table(result) + "</section>";
  html += "<section id=\"limits-section\"><h2>3 What limits it: saturation, speed, travel</h2>" +
          operating + limit_table(result, actuators) + "</section>";
  html += "<section id=\"margin-section\"><h2>4 Margin to the study's requirement</h2>" +
          margin_section(actuators, study, result.links) + lookup_list(sources.lookup_margins) + "</section>";
  html += "<section id=\"gaits-section\"><h2>5 Gait by gait</h2>" + rmse_figure(result, !operating.empty()) +
          gait_table(result, actuators) + "</section></body></html>\n";
  return html;
}

std::filesystem::path write_check_page(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                                       const std::optional<io::StudyRequirements>& study, const CheckSources& sources,
                                       const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "check.html";
  io::write_file_atomically(path, check_html(result, actuators, study, sources));
  return path;
}

}  // namespace seareq::report
