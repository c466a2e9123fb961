// Per joint, torque against speed over every ideal-actuator stance, with the envelope box.
#include <algorithm>
#include <cmath>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

// One SEA joint's entry of requirements.json's actuator_envelopes (absent: present = false).
struct SeaEnvelope {
  bool present = false;
  double spring_torque_nm = 0.0, motor_speed_rad_s = 0.0;
  double peak_torque_nm = 0.0, no_load_speed_rad_s = 0.0;  // the limits; 0: none
};

SeaEnvelope sea_envelope(const nlohmann::json& requirements, const char* joint) {
  SeaEnvelope e;
  const auto it = requirements.find("actuator_envelopes");
  if (it == requirements.end() || !it->is_object() || !it->contains(joint)) return e;
  const nlohmann::json& j = it->at(joint);
  e.present = true;
  e.spring_torque_nm = j.value("peak_spring_torque_nm", 0.0);
  e.motor_speed_rad_s = j.value("peak_motor_speed_rad_s", 0.0);
  if (j.contains("limits")) {
    e.peak_torque_nm = j.at("limits").value("peak_torque_nm", 0.0);
    e.no_load_speed_rad_s = j.at("limits").value("no_load_speed_rad_s", 0.0);
  }
  return e;
}

bool any_sea_envelope(const nlohmann::json& requirements) {
  for (const char* joint : {"ankle", "knee", "hip"})
    if (sea_envelope(requirements, joint).present) return true;
  return false;
}

// The torque the actuator can give at each speed (limits.hpp): τp (1 − ω/ω0) above, −τp (1 + ω/ω0) below, each
// within ±τp, over the plotted speeds.
std::string torque_speed_line(const Frame& f, const std::array<double, 2>& speeds, const SeaEnvelope& e,
                              const char* joint, const std::string& css_class = "torque-speed-line") {
  std::string out;
  for (int side : {1, -1}) {
    const auto bound = [&](double w) {
      const double emf = e.no_load_speed_rad_s > 0.0 ? e.peak_torque_nm * w / e.no_load_speed_rad_s : 0.0;
      return std::clamp(side * e.peak_torque_nm - emf, -e.peak_torque_nm, e.peak_torque_nm);
    };
    constexpr int kPoints = 64;
    std::string points;
    for (int k = 0; k <= kPoints; ++k) {
      const double w = speeds[0] + (speeds[1] - speeds[0]) * k / kPoints;
      points.append(points.empty() ? "" : " ").append(attr(std::round(f.x(w) * 10) / 10)).append(",");
      points.append(attr(std::round(f.y(bound(w)) * 10) / 10));
    }
    out.append("<polyline class=\"").append(css_class).append("\" data-joint=\"").append(joint).append("\" points=\"");
    out.append(points).append("\"/>");
  }
  return out;
}

}  // namespace

std::string torque_speed_figure(const ResultsData& data, int figure_number) {
  const CsvTable& j = data.joints;
  std::string out = "<figure class=\"figure\" id=\"fig-torque-speed\">";
  if (j.rows.empty()) return out.append("<p class=\"empty\">No sample completed the ideal stance.</p></figure>");
  const nlohmann::json& env = data.requirements.at("joint_envelopes");
  const double panel_w = 370, panel_h = 410;
  std::string body;
  int k = 0;
  for (const char* joint : {"ankle", "knee", "hip"}) {
    if (!env.contains(joint)) continue;  // a joint the leg does not have (a two-link leg's ankle): no panel
    const std::size_t cs = j.column(std::string("speed_").append(joint).append("_rad_s"));
    const std::size_t ct = j.column(std::string("torque_").append(joint).append("_nm"));
    double s_max = 0.0, t_max = 0.0;
    for (std::size_t r = 0; r < j.rows.size(); ++r) {
      s_max = std::max(s_max, std::abs(j.number(r, cs)));
      t_max = std::max(t_max, std::abs(j.number(r, ct)));
    }
    double peak_speed = 0.0, peak_torque = 0.0;
    if (env.contains(joint)) {
      peak_speed = env.at(joint).value("peak_speed_rad_s", 0.0);
      peak_torque = env.at(joint).value("peak_torque_nm", 0.0);
    }
    // The SEA's own envelope at the requirement point (spring torque × motor speed) and its torque–speed line.
    const SeaEnvelope sea = sea_envelope(data.requirements, joint);
    // A given actuator's line (--actuator): the axes reach its peak torque and no-load speed, so that a motor far
    // stronger or weaker than the stances shows where it stands.
    SeaEnvelope given;
    for (const ActuatorLine& line : data.actuator_lines)
      if (line.joint == joint) given = {true, 0.0, 0.0, line.peak_torque_nm, line.no_load_speed_rad_s};
    const double s_extent = std::max({s_max, peak_speed, sea.motor_speed_rad_s, given.no_load_speed_rad_s});
    const double t_extent = std::max({t_max, peak_torque, sea.spring_torque_nm, given.peak_torque_nm});
    const auto sr = nice_range(-s_extent * 1.05, s_extent * 1.05, 4);
    const auto tr = nice_range(-t_extent * 1.05, t_extent * 1.05, 4);
    const double ox = k * panel_w;
    const Frame f = make_frame(ox + 80, 40, panel_w - 105, panel_h - 140, sr, tr);
    body.append("<g class=\"panel\" data-joint=\"").append(joint).append("\">");
    body.append(axes(f, nice_ticks(sr[0], sr[1], 4), nice_ticks(tr[0], tr[1], 4), "joint speed ω [rad/s]",
                     "joint torque τ [N·m]"));
    std::string title = joint;
    title[0] = static_cast<char>(title[0] - 'a' + 'A');
    body.append(text(f.left + f.width / 2, 26, title, "middle", "panel-title"));
    for (std::size_t r = 0; r < j.rows.size(); ++r) {
      body.append("<circle class=\"point\" data-joint=\"").append(joint).append("\" cx=\"");
      body.append(attr(std::round(f.x(j.number(r, cs)) * 10) / 10)).append("\" cy=\"");
      body.append(attr(std::round(f.y(j.number(r, ct)) * 10) / 10)).append("\" r=\"1.6\"/>");
    }
    std::string extra = "data-joint=\"";
    extra.append(joint).append("\" data-peak-torque-nm=\"").append(attr(peak_torque)).append("\" data-peak-speed-rad-s=\"");
    extra.append(attr(peak_speed)).append("\"");
    body.append(rect("envelope", f.x(-peak_speed), f.y(peak_torque), f.x(peak_speed) - f.x(-peak_speed),
                     f.y(-peak_torque) - f.y(peak_torque), extra));
    if (sea.present) {
      std::string sea_extra = "data-joint=\"";
      sea_extra.append(joint).append("\" data-peak-spring-torque-nm=\"").append(attr(sea.spring_torque_nm));
      sea_extra.append("\" data-peak-motor-speed-rad-s=\"").append(attr(sea.motor_speed_rad_s)).append("\"");
      body.append(rect("sea-envelope", f.x(-sea.motor_speed_rad_s), f.y(sea.spring_torque_nm),
                       f.x(sea.motor_speed_rad_s) - f.x(-sea.motor_speed_rad_s),
                       f.y(-sea.spring_torque_nm) - f.y(sea.spring_torque_nm), sea_extra));
      if (sea.peak_torque_nm > 0.0) body.append(torque_speed_line(f, sr, sea, joint));
    }
    if (given.present) body.append(torque_speed_line(f, sr, given, joint, "torque-speed-line given"));
    std::string note = "peak |τ| ";
    note.append(label(peak_torque, 3)).append(" N·m, peak |ω| ").append(label(peak_speed, 3)).append(" rad/s");
    body.append(text(f.left, panel_h - 38, note, "start", "legend"));
    body.append("</g>");
    ++k;
  }
  const double ly = panel_h - 14;
  body.append("<g class=\"legend-item\"><circle class=\"legend-point\" cx=\"86\" cy=\"").append(attr(ly - 4));
  body.append("\" r=\"3\"/>").append(text(96, ly, "ideal-actuator stance, one point per output instant", "start", "legend"));
  body.append("</g><g class=\"legend-item\">").append(rect("envelope legend-mark", 520, ly - 11, 20, 12, ""));
  body.append(text(546, ly, "envelope: ±peak torque × ±peak speed over all samples", "start", "legend")).append("</g>");
  const bool sea_legend = any_sea_envelope(data.requirements);
  if (sea_legend) {  // a second legend line, below the first
    body.append("<g class=\"legend-item\">").append(rect("sea-envelope legend-mark", 80, ly + 7, 20, 12, ""));
    body.append(text(106, ly + 18, "SEA envelope at the requirement point: ±peak spring torque × ±peak motor speed; "
                                   "dotted: the torque its limits allow", "start", "legend"));
    body.append("</g>");
  }
  if (!data.actuator_lines.empty()) {  // one more legend line, below the others
    const double gy = ly + (sea_legend ? 40 : 18);
    body.append("<g class=\"legend-item\"><line class=\"torque-speed-line given\" x1=\"80\" y1=\"").append(attr(gy - 4));
    body.append("\" x2=\"100\" y2=\"").append(attr(gy - 4)).append("\"/>");
    body.append(text(106, gy, "the torque " + data.actuator_lines.front().source +
                                  " can give at each speed (its peak torque and torque–speed line)",
                     "start", "legend"));
    body.append("</g>");
  }
  const double legend_h = (sea_legend ? 22 : 0) + (data.actuator_lines.empty() ? 0 : 22);
  out.append(svg_element("torque-speed", "plot", 3 * panel_w, panel_h + legend_h, body,
                         "Joint torque against speed"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Torque against relative joint speed of the ideal "
                 "actuators, every sample that completed the stance (").append(std::to_string(j.rows.size()));
  caption.append(" instants per joint). The box is the joint envelope of Table 3; its peaks also count the "
                 "integration steps between the plotted instants.");
  if (any_sea_envelope(data.requirements)) {
    caption.append(" The solid box is each SEA's envelope at the point that meets every requirement, over the same "
                   "gaits: ±peak spring torque × ±peak motor speed (requirements.json, actuator_envelopes); where the "
                   "actuator has a peak torque, the lines are the torque it can give at each motor speed.");
  }
  if (!data.actuator_lines.empty()) {
    caption.append(" The long-dashed green lines are the torque the given actuator (");
    caption.append(escape(data.actuator_lines.front().source));
    caption.append(") can give at each speed: its peak torque, falling along its torque–speed line to zero at its "
                   "no-load speed; a stance point outside them is a torque or speed its motor does not have "
                   "(`seareq check` says, gait by gait, what that costs).");
  }
  caption.append("</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
