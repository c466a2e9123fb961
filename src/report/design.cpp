// The report's leg-design figure (issue 14 item 5): per leg of a leg-design round, the fraction of the gaits
// the ideal leg reaches, as a heat map over the round's two robot keys, each cell labelled with its fraction and
// (when the round repeats a SEA round) the bound that round found on that leg. When one axis is
// robot.ankle_knee_ratio the round compares posture rules (the coupled rule's λ), and a table under the figure
// states each rule's reachable fraction at each value of the other axis (issue 14 item 4).
#include <map>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

std::vector<double> unique_sorted(const CsvTable& t, std::size_t col) {
  std::vector<double> v;
  for (std::size_t r = 0; r < t.rows.size(); ++r) v.push_back(t.number(r, col));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

double half_cell(const std::vector<double>& v) { return v.size() > 1 ? 0.5 * (v[1] - v[0]) : 0.5; }

constexpr const char* kRatioKey = "robot.ankle_knee_ratio";

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// One row per posture rule (λ), one column per value of the other axis: the reachable fraction.
std::string posture_table(const RoundTable& round) {
  const CsvTable& g = round.grid;
  const bool on_x = round.x_key == kRatioKey;
  const std::size_t cr = g.column(kRatioKey), co = g.column(on_x ? round.y_key : round.x_key);
  const std::size_t cf = g.column("reachable_fraction");
  std::map<double, std::map<double, double>> fraction;  // λ → other value → fraction
  for (std::size_t r = 0; r < g.rows.size(); ++r) fraction[g.number(r, cr)][g.number(r, co)] = g.number(r, cf);
  const std::vector<double> others = unique_sorted(g, co);
  std::string s = "<table id=\"posture-table-";
  s.append(escape(round.name)).append("\" class=\"data posture-rules\"><caption>Reachable fraction per posture rule in "
                                     "leg-design round ").append(escape(round.name));
  s.append(": the coupled rule θ_ankle = −λ θ_knee (λ = 1 the pantograph's shape, 0 a locked ankle), the fraction of "
           "the sampled gaits the ideal leg reaches at each ").append(escape(on_x ? round.y_key : round.x_key));
  s.append(".</caption><thead><tr><th>Rule</th>");
  for (double o : others) s.append("<th>").append(escape(on_x ? round.y_key : round.x_key)).append(" = ").append(fixed(o, 6)).append("</th>");
  s.append("</tr></thead><tbody>");
  for (const auto& [lambda, row] : fraction) {
    s.append("<tr class=\"posture-rule\" data-ratio=\"").append(attr(lambda)).append("\"><td>λ = ").append(fixed(lambda, 6));
    if (lambda == 1.0) s.append(" (pantograph's shape)");
    if (lambda == 0.0) s.append(" (locked ankle)");
    s.append("</td>");
    for (double o : others) {
      const auto at = row.find(o);
      if (at == row.end()) {
        s.append("<td>–</td>");
        continue;
      }
      s.append("<td data-reachable-fraction=\"").append(attr(at->second)).append("\">").append(fixed(100.0 * at->second, 3)).append(" %</td>");
    }
    s.append("</tr>");
  }
  return s.append("</tbody></table>");
}

}  // namespace

std::string design_figure(const RoundTable& round, int figure_number) {
  const CsvTable& g = round.grid;
  const std::size_t cx = g.column(round.x_key), cy = g.column(round.y_key), cf = g.column("reachable_fraction");
  std::string id = "design-";
  id.append(escape(round.name));
  std::string out = "<figure class=\"figure design\" id=\"fig-";
  out.append(id).append("\">");
  if (g.rows.empty()) return out.append("<p class=\"empty\">Round ").append(escape(round.name)).append(" has no legs.</p></figure>");
  const std::vector<double> xs = unique_sorted(g, cx), ys = unique_sorted(g, cy);
  const Frame f = make_frame(80, 30, 440, 360, {xs.front() - half_cell(xs), xs.back() + half_cell(xs)},
                             {ys.front() - half_cell(ys), ys.back() + half_cell(ys)});
  const double cw = std::abs(f.x(xs.front() + 2 * half_cell(xs)) - f.x(xs.front()));
  const double ch = std::abs(f.y(ys.front() + 2 * half_cell(ys)) - f.y(ys.front()));
  const bool has_bound = round.info.contains("repeat") && round.info.at("repeat").is_string();
  std::string body;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const double x = g.number(r, cx), y = g.number(r, cy), frac = g.number(r, cf);
    std::string extra = "fill=\"";
    extra.append(viridis(frac)).append("\" data-round=\"").append(escape(round.name)).append("\" data-x=\"");
    extra.append(attr(x)).append("\" data-y=\"").append(attr(y)).append("\" data-reachable-fraction=\"");
    extra.append(attr(frac)).append("\"");
    body.append(rect("cell", f.x(x) - cw / 2, f.y(y) - ch / 2, cw, ch, extra));
    std::string lbl = fixed(100.0 * frac, 3) + " %";
    body.append(text(f.x(x), f.y(y) - 2, lbl, "middle", frac > 0.6 ? "cell-label dark" : "cell-label"));
    if (has_bound) {
      const std::string& bound = g.field(r, g.column("repeat_bound"));
      const std::string& param = g.field(r, g.column("repeat_param"));
      const std::string b = bound.empty() ? "no bound" : symbol(param) + " ≥ " + fixed(std::stod(bound), 4);
      body.append(text(f.x(x), f.y(y) + 14, b, "middle", frac > 0.6 ? "cell-label dark" : "cell-label"));
    }
  }
  body.append(axes(f, xs, ys, round.x_key, round.y_key, false));
  // Colour bar, 0 to 100 % reached.
  const double bx = 560, bw = 18;
  for (int k = 0; k < 64; ++k) {
    const double t0 = k / 64.0;
    std::string fill = "fill=\"";
    fill.append(viridis(t0 + 0.5 / 64)).append("\"");
    body.append(rect("colorbar-step", bx, f.top + f.height * (1 - t0 - 1.0 / 64), bw, f.height / 64 + 0.5, fill));
  }
  body.append(rect("frame", bx, f.top, bw, f.height, ""));
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double y = f.top + f.height * (1 - t);
    body.append(line("tick", bx + bw, y, bx + bw + 5, y));
    body.append(text(bx + bw + 8, y + 4, fixed(100 * t, 3) + " %", "start", "tick-label"));
  }
  body.append(text(bx + bw / 2, f.top - 10, "gaits reached", "middle", "axis-title"));
  out.append(svg_element(id, "plot", 720, 440, body, "Reachable fraction of leg-design round " + round.name));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Leg-design round ").append(escape(round.name));
  caption.append(": the fraction of the sampled gaits the ideal leg reaches (stage 3 ok), per leg over ");
  caption.append(escape(round.x_key)).append(" and ").append(escape(round.y_key)).append(".");
  if (has_bound && round.info.contains("repeat") && round.info.at("repeat").is_string())
    caption.append(" Below each fraction, the bound round ").append(escape(round.info.at("repeat").get<std::string>()));
  if (has_bound && round.info.contains("repeat") && round.info.at("repeat").is_string())
    caption.append(" finds when run again on that leg (over the gaits it reaches).");
  caption.append("</figcaption>");
  out.append(caption).append("</figure>");
  if (round.x_key == kRatioKey || round.y_key == kRatioKey) out.append(posture_table(round));
  return out;
}

}  // namespace seareq::report
