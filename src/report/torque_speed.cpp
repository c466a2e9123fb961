// Per joint, torque against speed over every ideal-actuator stance, with the envelope box.
#include <algorithm>
#include <cmath>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {

std::string torque_speed_figure(const ResultsData& data, int figure_number) {
  const CsvTable& j = data.joints;
  std::string out = "<figure class=\"figure\" id=\"fig-torque-speed\">";
  if (j.rows.empty()) return out.append("<p class=\"empty\">No sample completed the ideal stance.</p></figure>");
  const nlohmann::json& env = data.requirements.at("joint_envelopes");
  const double panel_w = 370, panel_h = 410;
  std::string body;
  int k = 0;
  for (const char* joint : {"ankle", "knee", "hip"}) {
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
    const auto sr = nice_range(-std::max(s_max, peak_speed) * 1.05, std::max(s_max, peak_speed) * 1.05, 4);
    const auto tr = nice_range(-std::max(t_max, peak_torque) * 1.05, std::max(t_max, peak_torque) * 1.05, 4);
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
  out.append(svg_element("torque-speed", "plot", 3 * panel_w, panel_h, body, "Joint torque against speed"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Torque against relative joint speed of the ideal "
                 "actuators, every sample that completed the stance (").append(std::to_string(j.rows.size()));
  caption.append(" instants per joint). The box is the joint envelope of Table 3; its peaks also count the "
                 "integration steps between the plotted instants.</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
