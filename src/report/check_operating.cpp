// check.html's operating-point figure (check_page.hpp): per SEA joint, each gait's peak motor speed and torque
// against the torque the actuator's limits allow at each speed, so that a designer sees which limit a gait meets.
#include <algorithm>
#include <cmath>

#include "seareq/report/check_page.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

// The torque the limits allow while driving at speed ω ≥ 0 (limits.hpp): τp (1 − ω/ω0), within [0, τp].
double allowed_torque_nm(const actuator::ActuatorLimits& l, double speed_rad_s) {
  if (l.no_load_speed_rad_s <= 0.0) return l.peak_torque_nm;
  return std::clamp(l.peak_torque_nm * (1.0 - speed_rad_s / l.no_load_speed_rad_s), 0.0, l.peak_torque_nm);
}

}  // namespace

std::string check_operating_figure(const study::CheckResult& r, const sim::ActuatorSet& actuators) {
  std::vector<int> joints;
  for (int j = 0; j < 3; ++j)
    if (actuators.joints[j].model != sim::ActuatorModel::ideal && sim::has_joint(r.links, j)) joints.push_back(j);
  if (joints.empty() || r.gaits.empty()) return "";
  const double panel_w = 420, panel_h = 330;
  std::string body;
  bool any_line = false;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const int j = joints[k];
    const actuator::ActuatorLimits& l = actuators.joints[j].limits();
    double s_max = l.no_load_speed_rad_s, t_max = l.peak_torque_nm;
    for (const study::GaitCheck& g : r.gaits) {
      s_max = std::max(s_max, g.usage[j].peak_motor_speed_rad_s);
      t_max = std::max(t_max, g.usage[j].peak_motor_torque_nm);
    }
    const auto sr = nice_range(0.0, std::max(s_max, 1e-9) * 1.05, 4);
    const auto tr = nice_range(0.0, std::max(t_max, 1e-9) * 1.05, 4);
    const Frame f = make_frame(static_cast<double>(k) * panel_w + 70, 36, panel_w - 100, panel_h - 110, sr, tr);
    const std::string joint(sim::kJointNames[j]);
    std::string title = joint;
    title[0] = static_cast<char>(title[0] - 'a' + 'A');
    body += "<g class=\"panel\" data-joint=\"" + joint + "\">";
    body += axes(f, nice_ticks(sr[0], sr[1], 4), nice_ticks(tr[0], tr[1], 4), "peak motor speed [rad/s]",
                 "peak motor torque [N·m]");
    body += text(f.left + f.width / 2, 24, title, "middle", "panel-title");
    for (const study::GaitCheck& g : r.gaits) {
      const sim::JointUsage& u = g.usage[j];
      body += "<circle class=\"operating " + std::string(g.pass ? "pass" : "fail") + "\" data-joint=\"" + joint +
              "\" data-id=\"" + std::to_string(g.id) + "\" data-speed-rad-s=\"" + attr(u.peak_motor_speed_rad_s) +
              "\" data-torque-nm=\"" + attr(u.peak_motor_torque_nm) + "\" cx=\"" +
              attr(std::round(f.x(u.peak_motor_speed_rad_s) * 10) / 10) + "\" cy=\"" +
              attr(std::round(f.y(u.peak_motor_torque_nm) * 10) / 10) + "\" r=\"3\"><title>gait " +
              std::to_string(g.id);
      if (!g.reason.empty()) body.append(" (").append(escape(g.reason)).append(")");
      body += "</title></circle>";
    }
    if (l.limits_torque()) {
      any_line = true;
      std::string points;
      constexpr int kPoints = 64;
      for (int p = 0; p <= kPoints; ++p) {
        const double w = sr[0] + (sr[1] - sr[0]) * p / kPoints;
        points.append(points.empty() ? "" : " ").append(attr(std::round(f.x(w) * 10) / 10)).append(",");
        points.append(attr(std::round(f.y(allowed_torque_nm(l, w)) * 10) / 10));
      }
      body += "<polyline class=\"torque-speed-line given\" data-joint=\"" + joint + "\" data-peak-torque-nm=\"" +
              attr(l.peak_torque_nm) + "\" data-no-load-speed-rad-s=\"" + attr(l.no_load_speed_rad_s) +
              "\" points=\"" + points + "\"/>";
    }
    body += "</g>";
  }
  const double ly = panel_h - 20;
  body += "<g class=\"legend-item\"><circle class=\"legend-gait pass\" cx=\"76\" cy=\"" + attr(ly - 4) + "\" r=\"4\"/>" +
          text(86, ly, "gait passes", "start", "legend") + "</g>";
  body += "<g class=\"legend-item\"><circle class=\"legend-gait fail\" cx=\"196\" cy=\"" + attr(ly - 4) + "\" r=\"4\"/>" +
          text(206, ly, "gait fails", "start", "legend") + "</g>";
  if (any_line)
    body += "<g class=\"legend-item\">" + line("torque-speed-line given", 306, ly - 4, 336, ly - 4) +
            text(344, ly, "the torque its limits allow at each speed", "start", "legend") + "</g>";
  const double width = std::max(620.0, panel_w * static_cast<double>(joints.size()));
  std::string out = "<figure class=\"figure\" id=\"fig-check-operating\">";
  out += svg_element("check-operating", "plot", width, panel_h, body, "Each gait's peak motor speed and torque");
  out += "<figcaption><b>Fig. 1.</b> Each checked gait's peak motor speed against its peak motor torque per SEA "
         "joint (a physical SEA's torque-loop output after the limits, a parametric SEA's spring torque), joint side. "
         "The two peaks need not fall at the same instant, so a point is the corner of what the gait asked for. ";
  out += any_line ? "The line is the torque the actuator's limits allow while driving at each speed: its peak torque, "
                    "falling along its torque–speed line to zero at its no-load speed."
                  : "The actuator has no torque limit.";
  return out + "</figcaption></figure>";
}

}  // namespace seareq::report
