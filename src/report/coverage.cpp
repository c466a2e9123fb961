// SLIP box coverage: pairwise scatter of the four touchdown parameters, coloured by the sample's status.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

// Okabe–Ito: distinguishable with colour-vision deficiencies; "ok" is always blue.
constexpr std::array<const char*, 7> kPalette{"#e69f00", "#d55e00", "#cc79a7", "#009e73", "#56b4e9", "#999999", "#f0e442"};

std::string status_of(const CsvTable& s, std::size_t r, std::size_t c_slip, std::size_t c_leg) {
  const std::string& slip = s.field(r, c_slip);
  if (slip != "ok") return std::string("slip ").append(slip);
  return s.field(r, c_leg);
}

}  // namespace

std::string coverage_figure(const ResultsData& data, int figure_number) {
  const CsvTable& s = data.samples;
  std::string out = "<figure class=\"figure\" id=\"fig-coverage\">";
  if (s.rows.empty()) return out.append("<p class=\"empty\">samples.csv has no samples.</p></figure>");
  const std::array<std::pair<const char*, const char*>, 4> params{
      {{"l0_m", "l0 [m]"}, {"u_m_s", "u [m/s]"}, {"v_m_s", "v [m/s]"}, {"theta0_deg", "θ0 [deg]"}}};
  std::array<std::size_t, 4> col{};
  std::array<std::array<double, 2>, 4> range{};
  for (int k = 0; k < 4; ++k) {
    col[k] = s.column(params[k].first);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t r = 0; r < s.rows.size(); ++r) {
      lo = std::min(lo, s.number(r, col[k]));
      hi = std::max(hi, s.number(r, col[k]));
    }
    range[k] = nice_range(lo, hi, 4);
  }
  const std::size_t c_slip = s.column("slip_status"), c_leg = s.column("leg_status");
  std::map<std::string, int> counts;
  std::vector<std::string> status(s.rows.size());
  for (std::size_t r = 0; r < s.rows.size(); ++r) ++counts[status[r] = status_of(s, r, c_slip, c_leg)];
  std::map<std::string, std::string> colour;
  std::size_t next = 0;
  for (const auto& [name, n] : counts) colour[name] = name == "ok" ? "#0072b2" : kPalette[next++ % kPalette.size()];
  // Draw "ok" first so the rarer failures stay visible on top.
  std::vector<std::size_t> order(s.rows.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (status[a] == "ok") > (status[b] == "ok");
  });

  const double panel_w = 370, panel_h = 320;
  std::string body;
  int panel = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b, ++panel) {
      const double ox = (panel % 3) * panel_w, oy = (panel / 3) * panel_h;
      const Frame f = make_frame(ox + 75, oy + 20, panel_w - 100, panel_h - 85, range[a], range[b]);
      body.append("<g class=\"panel\" data-x=\"").append(params[a].first).append("\" data-y=\"").append(params[b].first);
      body.append("\">");
      body.append(axes(f, nice_ticks(range[a][0], range[a][1], 4), nice_ticks(range[b][0], range[b][1], 4),
                       params[a].second, params[b].second));
      for (std::size_t r : order) {
        body.append("<circle class=\"sample\" data-id=\"").append(escape(s.field(r, 0))).append("\" data-status=\"");
        body.append(escape(status[r])).append("\" cx=\"").append(attr(std::round(f.x(s.number(r, col[a])) * 10) / 10));
        body.append("\" cy=\"").append(attr(std::round(f.y(s.number(r, col[b])) * 10) / 10)).append("\" r=\"2.6\" fill=\"");
        body.append(colour[status[r]]).append("\"/>");
      }
      body.append("</g>");
    }
  // Legend with counts.
  const double ly = 2 * panel_h + 20;
  double lx = 75;
  body.append("<g class=\"legend-box\">");
  for (const auto& [name, n] : counts) {
    std::string lbl = name;
    lbl.append(" (").append(std::to_string(n)).append(")");
    body.append("<circle class=\"legend-swatch\" data-status=\"").append(escape(name)).append("\" cx=\"").append(attr(lx));
    body.append("\" cy=\"").append(attr(ly - 4)).append("\" r=\"5\" fill=\"").append(colour[name]).append("\"/>");
    body.append(text(lx + 10, ly, lbl, "start", "legend"));
    lx += 40 + 7.5 * static_cast<double>(lbl.size());
  }
  body.append("</g>");
  out.append(svg_element("coverage", "plot", 3 * panel_w, 2 * panel_h + 40, body, "SLIP box coverage"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Coverage of the SLIP box by the ");
  caption.append(std::to_string(s.rows.size())).append(" samples: touchdown leg length l0, horizontal and vertical "
                 "speed u, v and touchdown angle θ0, pairwise, coloured by the first stage at which a sample failed "
                 "(\"ok\": completed the ideal-actuator stance).</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
