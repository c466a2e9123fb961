// Fig. 6 and its companion: shoulder (hip) height of the ideal and the SEA leg over the stance, and the tracking
// error y_SEA − y_ideal, for the typical and the worst sample at the reference round's ωn values.
#include <algorithm>
#include <cmath>
#include <string_view>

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
  double stance_time_s = 0.0;  // the last instant: the ideal gait's stance time
};

std::vector<Panel> read_panels(const CsvTable& tr) {
  const std::size_t c_id = tr.column("sample_id"), c_role = tr.column("role"), c_w = tr.column("omega_n_hz"),
                    c_xi = tr.column("xi"), c_t = tr.column("t_s"), c_yi = tr.column("y_ideal_m"),
                    c_ys = tr.column("y_sea_m");
  std::vector<Panel> panels;
  for (std::size_t r = 0; r < tr.rows.size(); ++r) {
    if (panels.empty() || panels.back().role != tr.field(r, c_role) || panels.back().sample_id != tr.field(r, c_id))
      panels.push_back({tr.field(r, c_role), tr.field(r, c_id), {}, 0.0});
    Panel& p = panels.back();
    const double w = tr.number(r, c_w);
    if (p.series.empty() || p.series.back().omega_n_hz != w) p.series.push_back({w, tr.number(r, c_xi), {}, {}, {}});
    Series& s = p.series.back();
    s.t.push_back(tr.number(r, c_t));
    s.y_ideal.push_back(tr.number(r, c_yi));
    s.y_sea.push_back(tr.number(r, c_ys));
    p.stance_time_s = std::max(p.stance_time_s, s.t.back());
  }
  return panels;
}

// The colour of the s-th of n SEA series (viridis, stopping short of its pale yellow end).
std::string series_colour(std::size_t s, std::size_t n) {
  return viridis(n > 1 ? 0.85 * static_cast<double>(s) / static_cast<double>(n - 1) : 0.0);
}

std::string panel_title(const Panel& p) {
  std::string title = p.role == "typical" ? "Typical sample" : p.role == "worst" ? "Worst sample" : p.role;
  return title.append(" (#").append(p.sample_id).append("), T = ").append(label(p.stance_time_s * 1e3, 4)).append(" ms");
}

// A polyline's points in pixels, to 0.1 px.
std::string points(const Frame& f, const std::vector<double>& t_s, const std::vector<double>& y_mm) {
  std::string pts;
  for (std::size_t n = 0; n < t_s.size(); ++n) {
    if (n) pts.append(" ");
    pts.append(attr(std::round(f.x(t_s[n] * 1e3) * 10) / 10)).append(",").append(attr(std::round(f.y(y_mm[n]) * 10) / 10));
  }
  return pts;
}

// Geometry shared by both figures: per panel a plot frame, and a legend column to its right, outside the frame
// so that it can never cover a curve; entries are one per line so that none can run into the next or be cut.
constexpr double kPanelWidth = 560, kPanelHeight = 380, kFrameLeft = 78, kFrameWidth = 322, kFrameTop = 40,
                 kFrameHeight = 280, kLegendLeft = 418, kLegendRow = 20;

// The legend: an "ideal" entry when `ideal` (dashed black), then one entry per SEA series.
std::string legend(double ox, const Panel& p, bool ideal) {
  std::string s;
  double y = kFrameTop + 8;
  const double x = ox + kLegendLeft;
  if (ideal) {
    s.append("<g class=\"legend-item\">").append(line("legend-ideal", x, y, x + 24, y));
    s.append(text(x + 30, y + 4, "ideal", "start", "legend")).append("</g>");
    y += kLegendRow;
  }
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    std::string lbl = "SEA ";
    lbl.append(label(p.series[k].omega_n_hz, 3)).append(" Hz");
    s.append("<g class=\"legend-item\"><line class=\"legend-sea\" stroke=\"").append(series_colour(k, p.series.size()));
    s.append("\" x1=\"").append(attr(x)).append("\" y1=\"").append(attr(y)).append("\" x2=\"").append(attr(x + 24));
    s.append("\" y2=\"").append(attr(y)).append("\"/>").append(text(x + 30, y + 4, lbl, "start", "legend")).append("</g>");
    y += kLegendRow;
  }
  return s;
}

// Time axis of a panel: from touchdown to the stance time, in ms.
std::array<double, 2> time_range_ms(const Panel& p) { return {0.0, p.stance_time_s * 1e3}; }

// Opens panel k's group: its frame (returned in f), axes and title; the time axis ends at the stance time.
std::string open_panel(std::size_t k, const Panel& p, std::array<double, 2> y_range, std::string_view y_title, Frame& f) {
  const auto t_range = time_range_ms(p);
  f = make_frame(static_cast<double>(k) * kPanelWidth + kFrameLeft, kFrameTop, kFrameWidth, kFrameHeight, t_range, y_range);
  std::string s = "<g class=\"panel\" data-role=\"";
  s.append(escape(p.role)).append("\" data-sample-id=\"").append(escape(p.sample_id)).append("\" data-t-end-ms=\"");
  s.append(attr(t_range[1])).append("\">");
  s.append(axes(f, nice_ticks(t_range[0], t_range[1], 5), nice_ticks(y_range[0], y_range[1], 5), "time in stance t [ms]",
                y_title));
  return s.append(text(f.left + f.width / 2, 24, panel_title(p), "middle", "panel-title"));
}

std::string caption_tail(const std::vector<Panel>& panels) {
  std::string c = " (ξ = ";
  c.append(label(panels.front().series.front().xi)).append(
      "; Ks and ρ as in the reference round). The typical sample has the median per-sample RMSE at the reference "
      "round's chosen corner (its middle grid point when no corner was admissible), the worst sample the largest; "
      "ξ is that of the chosen corner, or the lowest ξ of the grid when none was chosen. Each time axis ends at the "
      "sample's stance time T.");
  return c;
}

constexpr const char* kNoTrajectories =
    "<p class=\"empty\">No trajectories: no round sweeping ωn ran, or no sample completed the ideal stance.</p></figure>";

}  // namespace

std::string trajectory_figure(const ResultsData& data, int figure_number) {
  std::string out = "<figure class=\"figure\" id=\"fig-trajectories\">";
  if (data.trajectories.rows.empty()) return out.append(kNoTrajectories);
  const std::vector<Panel> panels = read_panels(data.trajectories);
  double y_lo = INFINITY, y_hi = -INFINITY;
  for (const Panel& p : panels)
    for (const Series& s : p.series)
      for (std::size_t n = 0; n < s.t.size(); ++n) {
        y_lo = std::min({y_lo, s.y_ideal[n], s.y_sea[n]});
        y_hi = std::max({y_hi, s.y_ideal[n], s.y_sea[n]});
      }
  // Heights in mm, time in ms: the stance lasts a few hundred ms. One height axis for both panels.
  const auto y_range = nice_range(y_lo * 1e3, y_hi * 1e3, 5);
  std::string body;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    Frame f{};
    body.append(open_panel(k, p, y_range, "shoulder height y [mm]", f));
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const Series& series = p.series[s];
      std::vector<double> y_mm(series.y_sea.size());
      for (std::size_t n = 0; n < y_mm.size(); ++n) y_mm[n] = series.y_sea[n] * 1e3;
      body.append("<polyline class=\"trajectory sea\" data-role=\"").append(escape(p.role)).append("\" data-omega-n-hz=\"");
      body.append(attr(series.omega_n_hz)).append("\" data-xi=\"").append(attr(series.xi)).append("\" stroke=\"");
      body.append(series_colour(s, p.series.size())).append("\" points=\"").append(points(f, series.t, y_mm)).append("\"/>");
    }
    if (!p.series.empty()) {
      std::vector<double> y_mm(p.series.front().y_ideal.size());
      for (std::size_t n = 0; n < y_mm.size(); ++n) y_mm[n] = p.series.front().y_ideal[n] * 1e3;
      body.append("<polyline class=\"trajectory ideal\" data-role=\"").append(escape(p.role)).append("\" points=\"")
          .append(points(f, p.series.front().t, y_mm)).append("\"/>");
    }
    body.append(legend(static_cast<double>(k) * kPanelWidth, p, true)).append("</g>");
  }
  out.append(svg_element("trajectories", "plot", kPanelWidth * static_cast<double>(panels.size()), kPanelHeight, body,
                         "Shoulder height, ideal versus SEA"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Shoulder (hip) height over the stance with ideal "
                 "actuators and with SEAs at several ωn");
  caption.append(caption_tail(panels)).append(" The next figure shows the difference, which is too small to see here "
                                              "for the faster SEAs.</figcaption>");
  return out.append(caption).append("</figure>");
}

std::string tracking_error_figure(const ResultsData& data, int figure_number) {
  std::string out = "<figure class=\"figure\" id=\"fig-tracking-error\">";
  if (data.trajectories.rows.empty()) return out.append(kNoTrajectories);
  const std::vector<Panel> panels = read_panels(data.trajectories);
  std::string body;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    // Each panel its own error axis: the worst sample's error is many times the typical one's.
    std::vector<std::vector<double>> error_mm(p.series.size());
    double e_lo = 0.0, e_hi = 0.0;
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const Series& series = p.series[s];
      error_mm[s].resize(series.t.size());
      for (std::size_t n = 0; n < series.t.size(); ++n) {
        error_mm[s][n] = (series.y_sea[n] - series.y_ideal[n]) * 1e3;
        e_lo = std::min(e_lo, error_mm[s][n]);
        e_hi = std::max(e_hi, error_mm[s][n]);
      }
    }
    const auto e_range = nice_range(e_lo, e_hi, 5);
    Frame f{};
    body.append(open_panel(k, p, e_range, "tracking error y_SEA − y_ideal [mm]", f));
    body.append(line("zero", f.left, f.y(0.0), f.left + f.width, f.y(0.0)));
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      body.append("<polyline class=\"error sea\" data-role=\"").append(escape(p.role)).append("\" data-omega-n-hz=\"");
      body.append(attr(p.series[s].omega_n_hz)).append("\" data-xi=\"").append(attr(p.series[s].xi)).append("\" stroke=\"");
      body.append(series_colour(s, p.series.size())).append("\" points=\"").append(points(f, p.series[s].t, error_mm[s]));
      body.append("\"/>");
    }
    body.append(legend(static_cast<double>(k) * kPanelWidth, p, false)).append("</g>");
  }
  out.append(svg_element("tracking-error", "plot", kPanelWidth * static_cast<double>(panels.size()), kPanelHeight, body,
                         "Tracking error of the shoulder height, SEA minus ideal"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Tracking error of the shoulder height, y_SEA − y_ideal, "
                 "for the samples and SEAs of the previous figure");
  caption.append(caption_tail(panels)).append(" The per-sample RMSE of Eq. 11 is the RMS of these curves.</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
