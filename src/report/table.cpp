#include <string>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

std::string cell(const std::string& content, const char* tag = "td") {
  std::string s = "<";
  s.append(tag).append(">").append(content).append("</").append(tag).append(">");
  return s;
}

std::string number_or_dash(const nlohmann::json& j, const char* key, int digits = 4) {
  return j.contains(key) && j.at(key).is_number() ? label(j.at(key).get<double>(), digits) : "–";
}

}  // namespace

std::string unit_text(const std::string& key) {
  if (key == "omega_n_hz") return "Hz";
  if (key == "ks") return "N·m/rad";
  if (key == "rho") return "1/s";
  return "";
}

std::string symbol(const std::string& key) {
  if (key == "omega_n_hz") return "ωn";
  if (key == "xi") return "ξ";
  if (key == "ks") return "Ks";
  if (key == "rho") return "ρ";
  return key;
}

std::string axis_title(const std::string& key) {
  const std::string u = unit_text(key);
  std::string s = symbol(key);
  return s.append(" [").append(u.empty() ? "–" : u).append("]");
}

std::string requirement_tables(const ResultsData& data) {
  const nlohmann::json& j = data.requirements;
  std::string s = "<section id=\"requirements\"><h2>1 Requirements</h2>";
  // The terminal's text as written by the run (io::summary_statement), never re-formatted here; a directory
  // written before it was kept has only the one-line statement.
  std::string statement = j.contains("summary_statement") ? j.at("summary_statement").get<std::string>()
                          : j.contains("statement")       ? "requirement: " + j.at("statement").get<std::string>() + "\n"
                                                          : std::string();
  if (!statement.empty()) s.append("<pre class=\"statement\">").append(escape(statement)).append("</pre>");

  // A two-link leg (no ankle in joint_envelopes) has one SEA, its knee.
  const bool ankle = !j.contains("joint_envelopes") || j.at("joint_envelopes").contains("ankle");
  s.append("<table id=\"requirement-table\" class=\"data\"><caption>Table 1. Requirements on the series elastic "
           "actuator");
  s.append(ankle ? "s (knee and ankle)" : " (the knee)");
  s.append(", from the requirement point of the last round sweeping each parameter, with the "
           "95 % bootstrap interval of a refined bound; a bound at the grid's least demanding end is none.</caption>"
           "<thead><tr><th>Parameter</th><th>Bound</th><th>Unit</th><th>Harder when</th><th>Round</th>"
           "<th>Torque bandwidth</th></tr></thead><tbody>");
  for (const char* key : {"omega_n_hz", "xi", "ks", "rho"}) {
    const nlohmann::json& reqs = j.at("requirements");
    std::string row = "<tr class=\"requirement\" data-param=\"";
    row.append(key).append("\">").append(cell(symbol(key)));
    if (!reqs.contains(key)) {
      row.append(cell("not determined")).append(cell(escape(unit_text(key)))).append(cell("–")).append(cell("–"));
      row.append(cell("–")).append("</tr>");
      s.append(row);
      continue;
    }
    const nlohmann::json& r = reqs.at(key);
    const bool is_min = r.contains("min");
    std::string bound = is_min ? "≥ " : "≤ ";
    bound.append(label(r.at(is_min ? "min" : "max").get<double>(), 5));
    if (r.contains("ci95") && r.at("ci95").is_array())
      bound.append(" [").append(label(r.at("ci95")[0].get<double>(), 4)).append(", ").append(label(r.at("ci95")[1].get<double>(), 4)).append("]");
    // An edge of the grid is no requirement: say so with the range, as the statement does.
    if (r.value("edge", false)) {
      bound = "no bound within the range";
      for (const nlohmann::json& round : j.at("rounds"))
        if (round.value("name", "") == r.value("round", "") && round.contains("ranges") && round.at("ranges").contains(key)) {
          const nlohmann::json& range = round.at("ranges").at(key);
          bound = "no bound within [" + label(range[0].get<double>()) + ", " + label(range[1].get<double>()) + "]";
        }
    }
    const std::string dir = r.value("direction", "");
    row.append(cell(bound)).append(cell(escape(unit_text(key))));
    row.append(cell(dir == "higher_is_harder" ? "higher" : dir == "lower_is_harder" ? "lower" : "–"));
    row.append(cell(escape(r.value("round", "–"))));
    std::string bw = "–";
    if (r.contains("bandwidth_hz_min")) bw = std::string("≥ ").append(label(r.at("bandwidth_hz_min").get<double>(), 4)).append(" Hz");
    row.append(cell(bw)).append("</tr>");
    s.append(row);
  }
  s.append("</tbody></table>");

  // Rounds: what each swept and chose.
  s.append("<table id=\"round-table\" class=\"data\"><caption>Table 2. Rounds of the SEA sweep.</caption><thead><tr>"
           "<th>Round</th><th>Swept</th><th>Fixed</th><th>Criterion</th><th>Threshold [mm]</th><th>Chosen corner</th>"
           "<th>Pareto corners</th></tr></thead><tbody>");
  for (const nlohmann::json& r : j.at("rounds")) {
    std::string row = "<tr class=\"round\" data-round=\"";
    row.append(escape(r.value("name", "?"))).append("\">").append(cell(escape(r.value("name", "?"))));
    if (!r.value("ran", false)) {
      row.append("<td colspan=\"6\">skipped: ").append(escape(r.value("skipped_because", ""))).append("</td></tr>");
      s.append(row);
      continue;
    }
    std::string swept;
    for (const auto& [key, range] : r.at("ranges").items()) {
      if (!swept.empty()) swept.append("<br>");
      swept.append(escape(symbol(key))).append(" ∈ [").append(label(range[0].get<double>())).append(", ");
      swept.append(label(range[1].get<double>())).append("], ").append(std::to_string(range[2].get<int>())).append(" pts");
    }
    std::string fixed;
    if (r.contains("fixed"))
      for (const auto& [key, v] : r.at("fixed").items()) {
        if (!fixed.empty()) fixed.append(", ");
        fixed.append(escape(symbol(key))).append(" = ").append(label(v.get<double>()));
      }
    if (r.value("design", false)) {  // a leg-design round: no criterion of its own
      row.append(cell(swept)).append("<td colspan=\"5\">leg design: stages 2–3 per leg");
      if (r.contains("repeat") && r.at("repeat").is_string())
        row.append(", round ").append(escape(r.at("repeat").get<std::string>())).append(" repeated on each");
      s.append(row.append("</td></tr>"));
      continue;
    }
    const nlohmann::json& c = r.at("criterion");
    std::string criterion = escape(c.value("kind", ""));
    if (c.contains("value")) criterion.append(" ").append(label(c.at("value").get<double>()));
    if (c.contains("round")) criterion.append(" (round ").append(escape(c.at("round").get<std::string>())).append(")");
    const auto corner = [&](const nlohmann::json& k) {
      std::string t;
      for (const char* key : {"omega_n_hz", "xi", "ks", "rho"})
        if (k.contains(key)) {
          if (!t.empty()) t.append(", ");
          t.append(symbol(key)).append(" = ").append(label(k.at(key).get<double>()));
        }
      return t;
    };
    // Absent when no corner is admissible (null in results written before requirements.json dropped its nulls).
    std::string chosen = !r.contains("chosen") || r.at("chosen").is_null() ? std::string("none admissible")
                                                                           : corner(r.at("chosen"));
    std::string pareto;
    for (const nlohmann::json& p : r.at("pareto")) {
      if (!pareto.empty()) pareto.append("<br>");
      pareto.append(escape(corner(p)));
    }
    row.append(cell(swept)).append(cell(fixed)).append(cell(criterion));
    row.append(cell(label(c.value("threshold_m", 0.0) * 1e3, 4))).append(cell(escape(chosen)));
    row.append(cell(pareto.empty() ? "–" : pareto)).append("</tr>");
    s.append(row);
  }
  s.append("</tbody></table>");

  // Joint envelopes of the ideal runs.
  s.append("<table id=\"envelope-table\" class=\"data\"><caption>Table 3. Joint envelopes over all ideal-actuator "
           "stances (largest per-sample value).</caption><thead><tr><th>Joint</th><th>Peak torque [N·m]</th>"
           "<th>Set by sample</th><th>RMS torque [N·m]</th><th>Peak speed [rad/s]</th><th>Peak power [W]</th>"
           "</tr></thead><tbody>");
  for (const char* joint : {"ankle", "knee", "hip"}) {
    if (!j.at("joint_envelopes").contains(joint)) continue;
    const nlohmann::json& e = j.at("joint_envelopes").at(joint);
    std::string row = "<tr class=\"envelope\" data-joint=\"";
    row.append(escape(joint)).append("\">").append(cell(escape(joint)));
    row.append(cell(number_or_dash(e, "peak_torque_nm"))).append(cell(number_or_dash(e, "peak_torque_sample", 6)));
    row.append(cell(number_or_dash(e, "rms_torque_nm"))).append(cell(number_or_dash(e, "peak_speed_rad_s")));
    row.append(cell(number_or_dash(e, "peak_power_w"))).append("</tr>");
    s.append(row);
  }
  s.append("</tbody></table>");

  // Counts per status.
  const nlohmann::json& counts = j.at("counts");
  s.append("<table id=\"count-table\" class=\"data\"><caption>Table 4. Samples per status.</caption><thead><tr>"
           "<th>Stage</th><th>Status</th><th>Samples</th></tr></thead><tbody>");
  s.append("<tr class=\"count\" data-stage=\"design\" data-status=\"all\"><td>design</td><td>all</td><td>");
  s.append(std::to_string(counts.value("samples", 0))).append("</td></tr>");
  for (const char* stage : {"slip", "leg"}) {
    if (!counts.contains(stage)) continue;
    for (const auto& [status, n] : counts.at(stage).items()) {
      std::string row = "<tr class=\"count\" data-stage=\"";
      row.append(stage).append("\" data-status=\"").append(escape(status)).append("\">").append(cell(stage));
      row.append(cell(escape(status))).append(cell(std::to_string(n.get<int>()))).append("</tr>");
      s.append(row);
    }
  }
  s.append("<tr class=\"count\" data-stage=\"slip\" data-status=\"vaulting\"><td>slip</td><td>of which vaulting</td><td>");
  s.append(std::to_string(counts.value("vaulting", 0))).append("</td></tr></tbody></table></section>");
  return s;
}

}  // namespace seareq::report
