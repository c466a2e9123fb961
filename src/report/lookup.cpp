// The lookup figure: a bound as a function of the other swept parameter, read off a round's frontier file (the
// refined crossing of every grid line along the bound's parameter) with its 95 % bootstrap band. One panel per
// lookup round (e.g. ωn_min against Ks, round IV) and per refined requirement (e.g. Ks_max against ρ, round III).
#include <algorithm>
#include <cmath>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

struct LookupPoint {
  double at = 0.0;                 // the other parameter's grid value
  std::string status;              // the line's status (frontier file)
  double bound = NAN, lo = NAN, hi = NAN;  // refined crossing and ci95 (NaN when absent)
};

struct LookupPanel {
  const RoundTable* round = nullptr;
  std::string param, other;        // the bound's key, the key it is a function of
  bool lookup = false;             // a lookup round (else the round that set the requirement)
  std::vector<LookupPoint> points; // ascending `at`
};

double optional_number(const CsvTable& t, std::size_t row, const char* column) {
  return t.field(row, t.column(column)).empty() ? NAN : t.number(row, t.column(column));
}

std::optional<LookupPanel> panel_of(const ResultsData& data, const std::string& round_name, const std::string& param,
                                    bool lookup) {
  for (const RoundTable& r : data.rounds) {
    if (r.name != round_name || !r.frontier || (param != r.x_key && param != r.y_key)) continue;
    LookupPanel p{&r, param, param == r.x_key ? r.y_key : r.x_key, lookup, {}};
    const CsvTable& f = *r.frontier;
    for (std::size_t row = 0; row < f.rows.size(); ++row) {
      if (f.field(row, f.column("param")) != param) continue;
      const std::string status = f.field(row, f.column("status"));
      const bool refined = status == "crossed" || status == "crossed_more_than_once";
      p.points.push_back({f.number(row, f.column("fixed_value")), status,
                          refined ? optional_number(f, row, "crossing") : NAN, optional_number(f, row, "ci95_lo"),
                          optional_number(f, row, "ci95_hi")});
      if (status == "holds_everywhere") p.points.back().bound = optional_number(f, row, "crossing");  // the edge
    }
    std::sort(p.points.begin(), p.points.end(), [](const LookupPoint& a, const LookupPoint& b) { return a.at < b.at; });
    return p;
  }
  return std::nullopt;
}

// Lookup rounds first, then each refined requirement's round (once per round and parameter).
std::vector<LookupPanel> panels(const ResultsData& data) {
  std::vector<LookupPanel> out;
  for (const RoundTable& r : data.rounds)
    if (r.info.value("lookup", false))
      if (auto p = panel_of(data, r.name, r.x_key, true)) out.push_back(std::move(*p));
  for (const auto& [key, req] : data.requirements.at("requirements").items())
    if (req.value("refined", false) && req.contains("round"))
      if (auto p = panel_of(data, req.at("round").get<std::string>(), key, false)) out.push_back(std::move(*p));
  return out;
}

int key_index(const std::string& key) {
  if (key == "omega_n_hz") return 0;
  if (key == "xi") return 1;
  if (key == "ks") return 2;
  if (key == "rho") return 3;
  return -1;
}

// The bound at `at`, linear between the two neighbouring lines when both have a refined crossing; NaN outside
// the panel, and next to a line without one (interpolating across a line where no value in range suffices would
// state a bound that does not hold there).
double bound_at(const LookupPanel& p, double at) {
  const auto refined = [](const LookupPoint& q) {
    return (q.status == "crossed" || q.status == "crossed_more_than_once") && std::isfinite(q.bound);
  };
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const LookupPoint& q = p.points[i];
    if (q.at == at) return refined(q) ? q.bound : NAN;
    if (q.at < at) continue;
    if (i == 0) return NAN;
    const LookupPoint& below = p.points[i - 1];
    if (!refined(below) || !refined(q)) return NAN;
    return below.bound + (q.bound - below.bound) * (at - below.at) / (q.at - below.at);
  }
  return NAN;
}

// An actuator's point in a panel: x its value of the panel's other parameter, y its value of the bound's.
struct PanelActuator {
  const ActuatorPoint* point;
  double at, value;
};
std::vector<PanelActuator> panel_actuators(const ResultsData& data, const LookupPanel& p, double x_lo, double x_hi) {
  std::vector<PanelActuator> out;
  const int ip = key_index(p.param), io = key_index(p.other);
  if (ip < 0 || io < 0) return out;
  for (const ActuatorPoint& a : data.actuators) {
    const double at = a.values[static_cast<std::size_t>(io)], value = a.values[static_cast<std::size_t>(ip)];
    if (std::isfinite(at) && std::isfinite(value) && at >= x_lo && at <= x_hi) out.push_back({&a, at, value});
  }
  return out;
}

// "ωn_min" or "Ks_max": the bound the panel plots.
std::string bound_word(const ResultsData& data, const LookupPanel& p) {
  const nlohmann::json& r = data.requirements.at("requirements");
  return symbol(p.param) + (r.contains(p.param) && r.at(p.param).contains("max") ? "_max" : "_min");
}

LookupMargin margin_of(const ResultsData& data, const LookupPanel& p, const PanelActuator& m) {
  const std::string word = bound_word(data, p);
  const double bound = bound_at(p, m.at);
  const double margin = !std::isfinite(bound) ? NAN : word.ends_with("_max") ? bound / m.value : m.value / bound;
  return {p.round->name, p.param, p.other, word, m.point->label, m.at, m.value, bound, margin};
}

// "knee: ωn 35 against ωn_min 46.29 at its Ks = 100, margin 0.756 (falls short)", escaped for HTML.
// `quote` is escape() for the page, the identity for the terminal.
std::string margin_text(const LookupMargin& m, std::string (*quote)(std::string_view)) {
  std::string s = quote(m.label) + ": " + quote(symbol(m.param)) + " " + label(m.value, 4) + " against " +
                  quote(m.bound_word) + " " +
                  (std::isfinite(m.bound) ? label(m.bound, 4) : std::string("(no refined crossing there)")) +
                  " at its " + quote(symbol(m.other)) + " = " + label(m.at, 4);
  if (!std::isfinite(m.bound)) return s;
  s += std::isfinite(m.margin) ? ", margin " + label(m.margin, 3) : std::string(", no finite margin");
  return s + (meets_bound(m) ? " (meets it)" : " (falls short)");
}

// A data-* attribute for a finite value, nothing otherwise (the page holds no "nan" or "inf").
std::string finite_attr(const char* name, double v) {
  return std::isfinite(v) ? std::string("\" ") + name + "=\"" + attr(v) : std::string();
}

std::string legend_line(double x, double y, const std::string& mark, const std::string& content) {
  std::string s = "<g class=\"legend-item\">";
  return s.append(mark).append(text(x + 24, y + 4, content, "start", "legend")).append("</g>");
}

}  // namespace

std::vector<LookupMargin> lookup_margins(const ResultsData& data) {
  std::vector<LookupMargin> out;
  for (const LookupPanel& p : panels(data)) {
    const double x_lo = p.points.empty() ? 0.0 : p.points.front().at, x_hi = p.points.empty() ? 1.0 : p.points.back().at;
    for (const PanelActuator& m : panel_actuators(data, p, x_lo, x_hi)) out.push_back(margin_of(data, p, m));
  }
  return out;
}

bool meets_bound(const LookupMargin& m) {
  if (!std::isfinite(m.bound)) return false;
  return m.bound_word.ends_with("_max") ? m.value <= m.bound : m.value >= m.bound;
}

std::string lookup_margin_text(const LookupMargin& margin) { return margin_text(margin, escape); }
nlohmann::json lookup_margins_json(const std::vector<LookupMargin>& margins) {
  nlohmann::json out = nlohmann::json::array();
  for (const LookupMargin& m : margins) {
    // Numbers are numbers: without a refined crossing on both sides there is no bound (`bracketed` false), and an
    // actuator at 0 under a maximum meets it with no finite margin; the absent value is left out.
    nlohmann::json j = {{"round", m.round}, {"param", m.param}, {"other", m.other}, {"bound_word", m.bound_word},
                        {"label", m.label}, {"at", m.at}, {"value", m.value}, {"bracketed", std::isfinite(m.bound)},
                        {"meets", meets_bound(m)}};
    if (std::isfinite(m.bound)) j["bound"] = m.bound;
    if (std::isfinite(m.margin)) j["margin"] = m.margin;
    out.push_back(std::move(j));
  }
  return out;
}

std::string lookup_margin_plain_text(const LookupMargin& margin) {
  return margin_text(margin, [](std::string_view t) { return std::string(t); });
}

std::string lookup_figure(const ResultsData& data, int figure_number) {
  std::string out = "<figure class=\"figure\" id=\"fig-lookup\">";
  const std::vector<LookupPanel> ps = panels(data);
  if (ps.empty())
    return out.append("<p class=\"empty\">No lookup figure: no round has a frontier file with a lookup or a refined "
                      "requirement.</p></figure>");
  const double panel_w = 330, frame_w = 240, frame_h = 220, top = 40;
  const double width = std::max(620.0, panel_w * static_cast<double>(ps.size()) + 20), height = top + frame_h + 130;
  std::string body;
  bool any_actuator = false;
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Lookup: ");
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const LookupPanel& p = ps[k];
    const std::string bound_word = report::bound_word(data, p);
    const double x_lo = p.points.empty() ? 0.0 : p.points.front().at, x_hi = p.points.empty() ? 1.0 : p.points.back().at;
    const std::vector<PanelActuator> marks = panel_actuators(data, p, x_lo, x_hi);
    double lo = INFINITY, hi = -INFINITY;
    for (const LookupPoint& q : p.points)
      for (double v : {q.bound, q.lo, q.hi})
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    for (const PanelActuator& m : marks) lo = std::min(lo, m.value), hi = std::max(hi, m.value);
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-9 * std::max(1.0, std::fabs(hi))) lo -= 0.5, hi += 0.5;
    const std::array<double, 2> y_range = nice_range(lo, hi, 5);
    const Frame f = make_frame(80 + panel_w * static_cast<double>(k), top, frame_w, frame_h,
                               {x_lo, x_hi > x_lo ? x_hi : x_lo + 1.0}, y_range);
    std::vector<double> x_ticks;
    for (const LookupPoint& q : p.points) x_ticks.push_back(q.at);
    std::string g = "<g class=\"panel\" data-round=\"";
    g.append(escape(p.round->name)).append("\" data-param=\"").append(escape(p.param)).append("\" data-as-function-of=\"");
    g.append(escape(p.other)).append("\">");
    g.append(axes(f, x_ticks, nice_ticks(y_range[0], y_range[1], 5), axis_title(p.other), bound_word + " [" +
                  (unit_text(p.param).empty() ? std::string("–") : unit_text(p.param)) + "]"));
    std::string title = "round ";
    title.append(p.round->name).append(p.lookup ? " (lookup)" : " (requirement)");
    g.append(text(f.left + f.width / 2, f.top - 12, title, "middle", "panel-title"));
    // The band and the line over each run of consecutive refined crossings.
    for (std::size_t a = 0; a < p.points.size();) {
      const auto refined = [&](std::size_t i) { return p.points[i].status == "crossed" || p.points[i].status == "crossed_more_than_once"; };
      if (!refined(a)) { ++a; continue; }
      std::size_t b = a;
      while (b < p.points.size() && refined(b)) ++b;
      std::string band, line_pts;
      bool has_band = true;
      for (std::size_t i = a; i < b; ++i) has_band = has_band && std::isfinite(p.points[i].lo);
      for (std::size_t i = a; i < b; ++i) {
        band.append(band.empty() ? "" : " ").append(attr(f.x(p.points[i].at))).append(",").append(attr(f.y(has_band ? p.points[i].lo : 0)));
        line_pts.append(line_pts.empty() ? "" : " ").append(attr(f.x(p.points[i].at))).append(",").append(attr(f.y(p.points[i].bound)));
      }
      for (std::size_t i = b; i-- > a;) band.append(" ").append(attr(f.x(p.points[i].at))).append(",").append(attr(f.y(has_band ? p.points[i].hi : 0)));
      if (has_band) g.append("<polygon class=\"lookup-band\" points=\"").append(band).append("\"/>");
      if (b - a >= 2) g.append("<polyline class=\"lookup\" points=\"").append(line_pts).append("\"/>");
      a = b;
    }
    for (const LookupPoint& q : p.points) {
      if (!std::isfinite(q.bound)) continue;
      const bool edge = q.status == "holds_everywhere";
      std::string c = "<circle class=\"";
      c.append(edge ? "lookup-edge" : "lookup-point").append("\" data-round=\"").append(escape(p.round->name));
      c.append("\" data-param=\"").append(escape(p.param)).append("\" cx=\"").append(attr(f.x(q.at))).append("\" cy=\"");
      c.append(attr(f.y(q.bound))).append("\" r=\"4\" data-at=\"").append(attr(q.at)).append("\" data-bound=\"").append(attr(q.bound));
      if (std::isfinite(q.lo)) c.append("\" data-lo=\"").append(attr(q.lo)).append("\" data-hi=\"").append(attr(q.hi));
      g.append(c).append("\"/>");
    }
    std::string margins;
    for (const PanelActuator& mark : marks) {
      const LookupMargin m = margin_of(data, p, mark);
      std::string c = "<circle class=\"actuator-point\" data-label=\"";
      c.append(escape(m.label)).append("\" data-at=\"").append(attr(m.at)).append("\" data-value=\"");
      c.append(attr(m.value)).append(finite_attr("data-bound", m.bound)).append(finite_attr("data-margin", m.margin));
      c.append("\" cx=\"").append(attr(f.x(m.at))).append("\" cy=\"").append(attr(f.y(m.value))).append("\" r=\"5\"/>");
      g.append(c);
      margins.append(margins.empty() ? "" : "; ").append(margin_text(m, escape));
    }
    body.append(g).append("</g>");
    if (k) caption.append("; ");
    caption.append(escape(bound_word)).append(" against ").append(escape(symbol(p.other))).append(" (round ");
    caption.append(escape(p.round->name)).append(p.lookup ? ", a lookup" : "").append(")");
    int nowhere = 0;
    for (const LookupPoint& q : p.points) nowhere += q.status == "holds_nowhere";
    if (nowhere > 0) caption.append(", no ").append(escape(symbol(p.param))).append(" in range suffices at ").append(std::to_string(nowhere)).append(" of its grid values");
    if (!margins.empty()) caption.append(" — the actuator, ").append(margins);
    any_actuator = any_actuator || !marks.empty();
  }
  // Legend under the panels.
  const double ly = top + frame_h + 78;
  body.append(legend_line(80, ly, "<line class=\"lookup\" x1=\"80\" y1=\"" + attr(ly) + "\" x2=\"98\" y2=\"" + attr(ly) +
                                      "\"/><circle class=\"lookup-point\" cx=\"89\" cy=\"" + attr(ly) + "\" r=\"4\"/>",
                          "refined crossing of a grid line"));
  body.append(legend_line(330, ly, "<rect class=\"lookup-band\" x=\"330\" y=\"" + attr(ly - 7) + "\" width=\"18\" height=\"14\"/>",
                          "95 % bootstrap interval"));
  body.append(legend_line(80, ly + 24, "<circle class=\"lookup-edge\" cx=\"89\" cy=\"" + attr(ly + 24) + "\" r=\"4\"/>",
                          "edge of the grid: no bound within the range"));
  if (any_actuator) {
    body.append(legend_line(80, ly + 48, "<circle class=\"actuator-point\" cx=\"89\" cy=\"" + attr(ly + 48) + "\" r=\"5\"/>",
                            "the actuator: its own values of both parameters"));
  }
  caption.append(". Each point is the refined crossing of one grid line of the round's frontier file, with its 95 % "
                 "percentile-bootstrap interval as the band; the other two parameters are the round's fixed values.");
  if (any_actuator) {
    caption.append(" The orange point is the actuator's (a physical SEA's Eq. 6–9 equivalent); its margin is its value "
                   "over the bound interpolated at its own value of the other parameter (≥ 1 meets it), which holds "
                   "at the round's fixed values of the remaining two, not necessarily the actuator's.");
  }
  caption.append("</figcaption>");
  out.append(svg_element("lookup", "plot", width, height + (any_actuator ? 24.0 : 0.0), body, "Bounds as functions of the other swept parameter"));
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
