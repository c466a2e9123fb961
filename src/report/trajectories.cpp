// Fig. 6: shoulder (hip) height of the ideal and the SEA leg over the stance, typical and worst sample.
#include <algorithm>
#include <cmath>
#include <map>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

struct Series {
  double omega_n_hz = 0.0, xi = 0.0;
  std::vector<double> t, y_ideal, y_sea;
};

struct Panel {
  std::string role, sample_id;
  std::vector<Series> series;  // in file order (ascending ωn)
};

}  // namespace

std::string trajectory_figure(const ResultsData& data, int figure_number) {
  const CsvTable& tr = data.trajectories;
  std::string out = "<figure class=\"figure\" id=\"fig-trajectories\">";
  if (tr.rows.empty())
    return out.append("<p class=\"empty\">No trajectories: no round sweeping ωn ran, or no sample completed the ideal "
                      "stance.</p></figure>");
  const std::size_t c_id = tr.column("sample_id"), c_role = tr.column("role"), c_w = tr.column("omega_n_hz"),
                    c_xi = tr.column("xi"), c_t = tr.column("t_s"), c_yi = tr.column("y_ideal_m"),
                    c_ys = tr.column("y_sea_m");
  std::vector<Panel> panels;
  double t_max = 0.0, y_lo = INFINITY, y_hi = -INFINITY;
  for (std::size_t r = 0; r < tr.rows.size(); ++r) {
    if (panels.empty() || panels.back().role != tr.field(r, c_role) || panels.back().sample_id != tr.field(r, c_id))
      panels.push_back({tr.field(r, c_role), tr.field(r, c_id), {}});
    Panel& p = panels.back();
    const double w = tr.number(r, c_w);
    if (p.series.empty() || p.series.back().omega_n_hz != w) p.series.push_back({w, tr.number(r, c_xi), {}, {}, {}});
    Series& s = p.series.back();
    s.t.push_back(tr.number(r, c_t));
    s.y_ideal.push_back(tr.number(r, c_yi));
    s.y_sea.push_back(tr.number(r, c_ys));
    t_max = std::max(t_max, s.t.back());
    y_lo = std::min({y_lo, s.y_ideal.back(), s.y_sea.back()});
    y_hi = std::max({y_hi, s.y_ideal.back(), s.y_sea.back()});
  }
  // Heights in mm, time in ms: the stance lasts a few hundred ms and the errors are millimetres.
  const auto y_range = nice_range(y_lo * 1e3, y_hi * 1e3, 5);
  const auto t_range = nice_range(0.0, t_max * 1e3, 5);
  const double panel_w = 560, panel_h = 400;
  std::string body;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const double ox = static_cast<double>(k) * panel_w;
    const Frame f = make_frame(ox + 80, 40, panel_w - 110, 290, t_range, y_range);
    body.append("<g class=\"panel\" data-role=\"").append(escape(p.role)).append("\" data-sample-id=\"");
    body.append(escape(p.sample_id)).append("\">");
    body.append(axes(f, nice_ticks(t_range[0], t_range[1], 5), nice_ticks(y_range[0], y_range[1], 5),
                     "time in stance t [ms]", "shoulder height y [mm]"));
    std::string title = p.role == "typical" ? "Typical sample" : p.role == "worst" ? "Worst sample" : p.role;
    title.append(" (#").append(p.sample_id).append(")");
    body.append(text(f.left + f.width / 2, 24, title, "middle", "panel-title"));
    const auto points = [&](const std::vector<double>& t, const std::vector<double>& y) {
      std::string pts;
      for (std::size_t n = 0; n < t.size(); ++n) {
        if (n) pts.append(" ");
        pts.append(attr(std::round(f.x(t[n] * 1e3) * 10) / 10)).append(",").append(attr(std::round(f.y(y[n] * 1e3) * 10) / 10));
      }
      return pts;
    };
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const Series& series = p.series[s];
      const double c = p.series.size() > 1 ? 0.85 * static_cast<double>(s) / static_cast<double>(p.series.size() - 1) : 0.0;
      body.append("<polyline class=\"trajectory sea\" data-role=\"").append(escape(p.role)).append("\" data-omega-n-hz=\"");
      body.append(attr(series.omega_n_hz)).append("\" data-xi=\"").append(attr(series.xi)).append("\" stroke=\"");
      body.append(viridis(c)).append("\" points=\"").append(points(series.t, series.y_sea)).append("\"/>");
    }
    if (!p.series.empty())
      body.append("<polyline class=\"trajectory ideal\" data-role=\"").append(escape(p.role)).append("\" points=\"")
          .append(points(p.series.front().t, p.series.front().y_ideal)).append("\"/>");
    // Legend under the plot.
    double lx = f.left, ly = panel_h - 18;
    body.append(line("legend-ideal", lx, ly - 4, lx + 24, ly - 4)).append(text(lx + 30, ly, "ideal", "start", "legend"));
    lx += 80;
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const double c = p.series.size() > 1 ? 0.85 * static_cast<double>(s) / static_cast<double>(p.series.size() - 1) : 0.0;
      std::string lbl = "SEA ";
      lbl.append(label(p.series[s].omega_n_hz, 3)).append(" Hz");
      body.append("<line class=\"legend-sea\" stroke=\"").append(viridis(c)).append("\" x1=\"").append(attr(lx));
      body.append("\" y1=\"").append(attr(ly - 4)).append("\" x2=\"").append(attr(lx + 18)).append("\" y2=\"");
      body.append(attr(ly - 4)).append("\"/>").append(text(lx + 22, ly, lbl, "start", "legend"));
      lx += 84;
    }
    body.append("</g>");
  }
  out.append(svg_element("trajectories", "plot", panel_w * static_cast<double>(panels.size()), panel_h, body,
                         "Shoulder height, ideal versus SEA"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Shoulder (hip) height over the stance with ideal "
                 "actuators and with SEAs at several ωn (ξ = ");
  caption.append(label(panels.front().series.front().xi)).append(
      "; Ks and ρ as in the reference round). The typical sample has the median per-sample RMSE at the reference "
      "round's chosen corner (its middle grid point when no corner was admissible), the worst sample the largest; "
      "ξ is that of the chosen corner, or the lowest ξ of the grid when none was chosen.</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
