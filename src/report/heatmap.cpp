// Figs. 5, 7, 8: pooled RMSE over a round's two swept parameters.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

std::vector<double> sorted_unique(const CsvTable& t, std::size_t col) {
  std::set<double> values;
  for (std::size_t r = 0; r < t.rows.size(); ++r) values.insert(t.number(r, col));
  return {values.begin(), values.end()};
}

double half_step(const std::vector<double>& v) { return v.size() > 1 ? 0.5 * (v[1] - v[0]) : 0.5; }

// Colour-bar ticks of a log scale: 1, 2, 5 × 10^k inside [lo, hi].
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> ticks;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, e);
      if (t >= lo * 0.999 && t <= hi * 1.001) ticks.push_back(t);
    }
  return ticks;
}

}  // namespace

std::string heatmap_figure(const ResultsData& data, const RoundTable& round, int figure_number) {
  const CsvTable& g = round.grid;
  const std::size_t cx = g.column(round.x_key), cy = g.column(round.y_key), cr = g.column("rmse_m");
  std::string id = "heatmap-";
  id.append(escape(round.name));
  std::string out = "<figure class=\"figure heatmap\" id=\"fig-";
  out.append(id).append("\">");
  if (g.rows.empty()) return out.append("<p class=\"empty\">Round ").append(escape(round.name)).append(" has no grid points.</p></figure>");

  const std::vector<double> xs = sorted_unique(g, cx), ys = sorted_unique(g, cy);
  double lo = INFINITY, hi = 0.0;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    lo = std::min(lo, g.number(r, cr) * 1e3);
    hi = std::max(hi, g.number(r, cr) * 1e3);
  }
  const bool log_scale = lo > 0.0 && hi / lo > 20.0;
  const auto position = [&](double mm) {
    if (hi <= lo) return 0.5;
    return log_scale ? (std::log(mm) - std::log(lo)) / (std::log(hi) - std::log(lo)) : (mm - lo) / (hi - lo);
  };

  // The round's criterion as an RMSE bound (absent in result files that predate it: nothing is then marked).
  const nlohmann::json& info = round.info;
  const bool has_threshold = info.contains("criterion") && info.at("criterion").contains("threshold_m") &&
                             info.at("criterion").at("threshold_m").is_number();
  const double threshold_m = has_threshold ? info.at("criterion").at("threshold_m").get<double>() : 0.0;

  const double width = 720, height = 500;
  const Frame f = make_frame(80, 30, 440, 360, {xs.front() - half_step(xs), xs.back() + half_step(xs)},
                             {ys.front() - half_step(ys), ys.back() + half_step(ys)});
  // A diagonal hatch of black lines with a white core, visible on every colour of the map and in greyscale.
  std::string hatch_id = "meets-";
  hatch_id.append(std::to_string(figure_number));
  std::string body = "<defs><pattern id=\"";
  body.append(hatch_id).append("\" patternUnits=\"userSpaceOnUse\" width=\"8\" height=\"8\" "
                               "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" "
                               "stroke=\"#000\" stroke-width=\"3\"/><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" "
                               "stroke=\"#fff\" stroke-width=\"1.4\"/></pattern></defs>");
  // Cells, then the hatch over those meeting the criterion, then the RMSE in mm in each cell when there is room.
  const double cw = std::abs(f.x(xs.front() + 2 * half_step(xs)) - f.x(xs.front()));
  const double ch = std::abs(f.y(ys.front() + 2 * half_step(ys)) - f.y(ys.front()));
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const double x = g.number(r, cx), y = g.number(r, cy), rmse = g.number(r, cr);
    const double t = position(rmse * 1e3);
    std::string extra = "fill=\"";
    extra.append(viridis(t)).append("\" data-round=\"").append(escape(round.name)).append("\" data-x=\"");
    extra.append(attr(x)).append("\" data-y=\"").append(attr(y)).append("\" data-rmse-m=\"").append(attr(rmse)).append("\"");
    body.append(rect("cell", f.x(x) - cw / 2, f.y(y) - ch / 2, cw, ch, extra));
  }
  for (std::size_t r = 0; has_threshold && r < g.rows.size(); ++r) {
    const double x = g.number(r, cx), y = g.number(r, cy), rmse = g.number(r, cr);
    if (!(rmse <= threshold_m)) continue;
    std::string extra = "fill=\"url(#";
    extra.append(hatch_id).append(")\" data-round=\"").append(escape(round.name)).append("\" data-x=\"").append(attr(x));
    extra.append("\" data-y=\"").append(attr(y)).append("\"");
    body.append(rect("meets", f.x(x) - cw / 2, f.y(y) - ch / 2, cw, ch, extra));
  }
  for (std::size_t r = 0; cw > 44 && ch > 20 && r < g.rows.size(); ++r) {
    const double x = g.number(r, cx), y = g.number(r, cy), rmse = g.number(r, cr);
    body.append(text(f.x(x), f.y(y) + 4, label(rmse * 1e3, 3), "middle",
                     position(rmse * 1e3) > 0.6 ? "cell-label dark" : "cell-label"));
  }
  body.append(axes(f, xs, ys, axis_title(round.x_key), axis_title(round.y_key), false));

  // Pareto corners (rings) and the chosen corner (an outline).
  if (info.contains("pareto"))
    for (const nlohmann::json& p : info.at("pareto")) {
      const double x = p.at(round.x_key).get<double>(), y = p.at(round.y_key).get<double>();
      body.append("<circle class=\"pareto\" cx=\"").append(attr(f.x(x) - cw / 2 + 12)).append("\" cy=\"");
      body.append(attr(f.y(y) - ch / 2 + 12)).append("\" r=\"6\" data-x=\"").append(attr(x)).append("\" data-y=\"");
      body.append(attr(y)).append("\"/>");
    }
  if (info.contains("chosen") && !info.at("chosen").is_null()) {
    const double x = info.at("chosen").at(round.x_key).get<double>(), y = info.at("chosen").at(round.y_key).get<double>();
    const double px = f.x(x), py = f.y(y);
    body.append("<rect class=\"chosen\" x=\"").append(attr(px - cw / 2 + 2)).append("\" y=\"").append(attr(py - ch / 2 + 2));
    body.append("\" width=\"").append(attr(cw - 4)).append("\" height=\"").append(attr(ch - 4)).append("\" data-x=\"");
    body.append(attr(x)).append("\" data-y=\"").append(attr(y)).append("\"/>");
  }

  // Colour bar in mm.
  const double bx = 560, bw = 18;
  const int steps = 64;
  for (int k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) / steps;
    std::string fill = "fill=\"";
    fill.append(viridis(t0 + 0.5 / steps)).append("\"");
    body.append(rect("colorbar-step", bx, f.top + f.height * (1 - t0 - 1.0 / steps), bw, f.height / steps + 0.5, fill));
  }
  body.append(rect("frame", bx, f.top, bw, f.height, ""));
  const std::vector<double> ticks = log_scale ? log_ticks(lo, hi) : nice_ticks(lo, hi, 5);
  for (double t : ticks) {
    const double y = f.top + f.height * (1 - position(t));
    body.append(line("tick", bx + bw, y, bx + bw + 5, y));
    body.append(text(bx + bw + 8, y + 4, label(t, 3), "start", "tick-label"));
  }
  body.append(text(bx + bw / 2, f.top - 10, log_scale ? "RMSE [mm] (log)" : "RMSE [mm]", "middle", "axis-title"));
  // The threshold on the colour bar (at the bar's end, with an arrow, when it lies outside the map's range), labelled
  // to the right of the tick labels.
  if (has_threshold && threshold_m > 0.0) {
    const double mm = threshold_m * 1e3;
    const double p = std::clamp(position(mm), 0.0, 1.0);
    const double y = f.top + f.height * (1 - p);
    std::string extra = "data-threshold-m=\"";
    extra.append(attr(threshold_m)).append("\"");
    body.append("<line class=\"threshold\" ").append(extra).append(" x1=\"").append(attr(bx - 5)).append("\" y1=\"");
    body.append(attr(y)).append("\" x2=\"").append(attr(bx + bw + 5)).append("\" y2=\"").append(attr(y)).append("\"/>");
    std::string lbl = mm < lo ? "↓ ε = " : mm > hi ? "↑ ε = " : "ε = ";
    lbl.append(label(mm, 3)).append(" mm");
    body.append(text(bx + bw + 44, y + 4, lbl, "start", "threshold-label"));
  }

  // Legend of the marks, under the plot (outside the frame), in two rows; the second entry of a row starts clear of
  // the first's text (12 px text is at most ~7.5 px per character).
  const double ly = height - 42, ly2 = height - 20;
  body.append("<g class=\"legend-item\"><rect class=\"chosen legend-mark\" x=\"80\" y=\"").append(attr(ly - 10));
  body.append("\" width=\"16\" height=\"14\"/>");
  body.append(text(102, ly + 2, "chosen corner (least demanding admissible)", "start", "legend")).append("</g>");
  body.append("<g class=\"legend-item\"><circle class=\"pareto legend-mark\" cx=\"438\" cy=\"").append(attr(ly - 3));
  body.append("\" r=\"6\"/>").append(text(450, ly + 2, "Pareto corners", "start", "legend")).append("</g>");
  if (has_threshold) {
    body.append("<g class=\"legend-item\"><rect class=\"legend-mark\" x=\"80\" y=\"").append(attr(ly2 - 10));
    body.append("\" width=\"16\" height=\"14\" fill=\"url(#").append(hatch_id).append(")\" stroke=\"#333\"/>");
    std::string lbl = "hatched: meets the criterion, pooled RMSE ≤ ε = ";
    lbl.append(label(threshold_m * 1e3, 4)).append(" mm");
    body.append(text(102, ly2 + 2, lbl, "start", "legend")).append("</g>");
  }

  std::string aria = "Pooled RMSE of round ";
  aria.append(round.name);
  out.append(svg_element(id, "plot", width, height, body, aria));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Round ").append(escape(round.name));
  caption.append(": pooled RMSE of the shoulder height, SEA versus ideal actuators, over ");
  caption.append(escape(symbol(round.x_key))).append(" and ").append(escape(symbol(round.y_key)));
  if (round.info.contains("fixed")) {
    caption.append(" (");
    bool first = true;
    for (const auto& [key, v] : round.info.at("fixed").items()) {
      if (!first) caption.append(", ");
      first = false;
      caption.append(escape(symbol(key))).append(" = ").append(label(v.get<double>()));
    }
    caption.append(")");
  }
  if (round.info.contains("criterion") && round.info.at("criterion").contains("threshold_m"))
    caption.append("; threshold ").append(label(round.info.at("criterion").at("threshold_m").get<double>() * 1e3, 4)).append(" mm");
  caption.append(". Cell values in mm; hatched cells meet the round's criterion.</figcaption>");
  (void)data;
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
