// Figs. 5, 7, 8: pooled RMSE over a round's two swept parameters.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "frontier_marks.hpp"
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

// The points whose verdict failed SEA runs decide (the frontier file's failed_decided column, "value:id id;…"), as a
// caption sentence naming each line, value and sample ids; empty when there are none. docs/method.md §5: a failed
// run counts with its held last position, so such a verdict rests on runs that did not finish.
std::string failed_decided_text(const RoundTable& round) {
  if (!round.frontier) return "";
  const CsvTable& t = *round.frontier;
  if (std::find(t.header.begin(), t.header.end(), "failed_decided") == t.header.end()) return "";
  const std::size_t fixed_param = t.column("fixed_param"), fixed_value = t.column("fixed_value"),
                    param = t.column("param"), decided = t.column("failed_decided");
  std::string points;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& field = t.field(r, decided);
    if (field.empty()) continue;
    std::string on_line;
    std::size_t start = 0;
    while (start <= field.size()) {
      const std::size_t end = std::min(field.find(';', start), field.size());
      const std::string entry = field.substr(start, end - start);
      if (const std::size_t colon = entry.find(':'); colon != std::string::npos) {
        if (!on_line.empty()) on_line.append(", ");
        on_line.append(escape(symbol(t.field(r, param)))).append(" = ").append(escape(entry.substr(0, colon)));
        if (const std::string unit = unit_text(t.field(r, param)); !unit.empty()) on_line.append(" ").append(escape(unit));
        on_line.append(" (samples ").append(escape(entry.substr(colon + 1))).append(")");
      }
      start = end + 1;
    }
    if (on_line.empty()) continue;
    if (!points.empty()) points.append("; ");
    points.append("at ").append(escape(symbol(t.field(r, fixed_param)))).append(" = ");
    points.append(escape(t.field(r, fixed_value)));
    if (const std::string unit = unit_text(t.field(r, fixed_param)); !unit.empty()) points.append(" ").append(escape(unit));
    points.append(": ").append(on_line);
  }
  if (points.empty()) return "";
  return " <span class=\"failed-decided\">Verdicts decided by failed SEA runs (counted with their held last "
         "position): " + points + ".</span>";
}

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

  const double width = 720, height = 524;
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

  // The frontier: one path through every refined crossing, joined cell by cell (frontier_marks.hpp), over a
  // white halo so that it reads on every colour of the map.
  const std::vector<FrontierVertex> vertices = frontier_vertices(round);
  if (!vertices.empty()) {
    std::string d;
    for (const std::vector<std::size_t>& chain : frontier_chains(vertices, xs, ys))
      for (std::size_t k = 0; k < std::max<std::size_t>(chain.size(), 2); ++k) {  // a lone crossing: a dot
        const FrontierVertex& v = vertices[chain[std::min(k, chain.size() - 1)]];
        d.append(d.empty() ? "M" : k == 0 ? " M" : " L").append(attr(f.x(v.x))).append(",").append(attr(f.y(v.y)));
      }
    body.append("<path class=\"frontier-halo\" d=\"").append(d).append("\"/>");
    body.append("<path class=\"frontier\" data-round=\"").append(escape(round.name)).append("\" d=\"").append(d).append("\"/>");
  }
  // The requirement point, then its crossing's 95 % bootstrap interval along its line (capped ends) over it, so
  // that an interval narrower than the mark stays visible.
  // A lookup round maps a trade-off and sets no requirement (docs/method.md §6): no point is drawn on it.
  RequirementMark mark = requirement_mark(round);
  if (round.info.value("lookup", false)) mark.present = false;
  if (mark.present) {
    const double px = f.x(mark.x), py = f.y(mark.y);
    std::string d = "M";
    d.append(attr(px)).append(",").append(attr(py - 6)).append(" L").append(attr(px + 6)).append(",").append(attr(py));
    d.append(" L").append(attr(px)).append(",").append(attr(py + 6)).append(" L").append(attr(px - 6)).append(",");
    d.append(attr(py)).append(" Z");
    body.append("<path class=\"requirement-point\" data-round=\"").append(escape(round.name)).append("\" data-x=\"").append(attr(mark.x)).append("\" data-y=\"");
    body.append(attr(mark.y)).append("\" data-refined=\"").append(mark.refined ? "true" : "false").append("\" d=\"");
    body.append(d).append("\"/>");
    if (mark.has_ci95) {
      const double x0 = mark.along_x ? f.x(mark.ci95_lo) : f.x(mark.x), x1 = mark.along_x ? f.x(mark.ci95_hi) : x0;
      const double y0 = mark.along_x ? f.y(mark.y) : f.y(mark.ci95_lo), y1 = mark.along_x ? y0 : f.y(mark.ci95_hi);
      std::string bar = "<g class=\"ci95\" data-round=\"";
      bar.append(escape(round.name)).append("\" data-lo=\"");
      bar.append(attr(mark.ci95_lo)).append("\" data-hi=\"").append(attr(mark.ci95_hi)).append("\" data-along=\"");
      bar.append(mark.along_x ? round.x_key : round.y_key).append("\">");
      for (const char* cls : {"ci95-halo", "ci95-bar"}) {
        bar.append(line(cls, x0, y0, x1, y1));
        // End caps across the line.
        for (const auto& [cx0, cy0] : {std::pair{x0, y0}, std::pair{x1, y1}})
          bar.append(mark.along_x ? line(cls, cx0, cy0 - 9, cx0, cy0 + 9) : line(cls, cx0 - 9, cy0, cx0 + 9, cy0));
      }
      body.append(bar).append("</g>");
    }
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
  const double ly = height - 66, ly2 = height - 44, ly3 = height - 22;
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
  if (!vertices.empty()) {
    body.append("<g class=\"legend-item\">").append(line("frontier-halo legend-mark", 80, ly3 - 3, 96, ly3 - 3));
    body.append(line("frontier legend-mark", 80, ly3 - 3, 96, ly3 - 3));
    body.append(text(102, ly3 + 2, "frontier (refined crossings)", "start", "legend")).append("</g>");
  }
  if (mark.present) {
    body.append("<g class=\"legend-item\"><path class=\"requirement-point legend-mark\" d=\"M338,").append(attr(ly3 - 10));
    body.append(" L345,").append(attr(ly3 - 3)).append(" L338,").append(attr(ly3 + 4)).append(" L331,").append(attr(ly3 - 3));
    body.append(" Z\"/>");
    body.append(text(352, ly3 + 2, mark.has_ci95 ? "requirement point, 95 % interval" : "requirement point", "start", "legend"));
    body.append("</g>");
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
  caption.append(". Cell values in mm; hatched cells meet the round's criterion.");
  if (!vertices.empty())
    caption.append(" The line joins the frontier's crossings, each refined between two grid points on new SEA runs.");
  if (round.info.value("lookup", false)) caption.append(" A lookup round: it maps a trade-off (the lookup figure) and sets no requirement");
  if (mark.present) caption.append(" The diamond is the requirement point, the least demanding point of the frontier");
  if (mark.present && mark.has_ci95)
    caption.append(", with the 95 % bootstrap interval of its crossing (").append(label(mark.ci95_lo, 4)).append(" to ");
  if (mark.present && mark.has_ci95)
    caption.append(label(mark.ci95_hi, 4)).append(" ").append(escape(unit_text(mark.along_x ? round.x_key : round.y_key))).append(")");
  if (mark.present && !mark.refined) caption.append(", here at the grid's least demanding edge: no bound within the range");
  caption.append(".").append(failed_decided_text(round)).append("</figcaption>");
  (void)data;
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
