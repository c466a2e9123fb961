// SLIP box coverage: pairwise scatter of the four touchdown parameters, coloured by the sample's status.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string_view>
#include <vector>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

// Each status has a colour and a marker shape, so the figure stays legible in greyscale and for colour-vision
// deficiencies: Okabe–Ito colours of well separated lightness (one orange only), and a different shape each.
struct Marker {
  const char* fill = "#0072b2";
  const char* shape = "circle";  // circle | triangle | square | diamond | cross | star
};
constexpr std::array<std::pair<const char*, Marker>, 5> kKnown{{{"ok", {"#0072b2", "circle"}},
                                                               {"unreachable", {"#e69f00", "triangle"}},
                                                               {"slip no_symmetric_k", {"#000000", "square"}},
                                                               {"singular", {"#cc79a7", "diamond"}},
                                                               {"integration_failed", {"#009e73", "cross"}}}};
// Statuses not listed above, in order of appearance.
constexpr std::array<Marker, 3> kOther{{{"#56b4e9", "star"}, {"#999999", "diamond"}, {"#d55e00", "star"}}};

// A marker of the given shape centred at (x, y) with "radius" r, as SVG; extra is raw attribute text.
std::string marker(const Marker& m, double x, double y, double r, const std::string& extra) {
  std::string s;
  const std::string tail = std::string(" data-shape=\"") + m.shape + "\" fill=\"" + m.fill + "\"/>";
  const auto pt = [](double px, double py) { return attr(std::round(px * 10) / 10) + "," + attr(std::round(py * 10) / 10); };
  if (std::string_view(m.shape) == "circle") {
    s = "<circle " + extra + " cx=\"" + attr(std::round(x * 10) / 10) + "\" cy=\"" + attr(std::round(y * 10) / 10) +
        "\" r=\"" + attr(r) + "\"" + tail;
    return s;
  }
  std::vector<std::array<double, 2>> v;
  const std::string_view shape = m.shape;
  if (shape == "triangle") v = {{x, y - 1.25 * r}, {x + 1.1 * r, y + 0.75 * r}, {x - 1.1 * r, y + 0.75 * r}};
  else if (shape == "square") v = {{x - 0.85 * r, y - 0.85 * r}, {x + 0.85 * r, y - 0.85 * r}, {x + 0.85 * r, y + 0.85 * r}, {x - 0.85 * r, y + 0.85 * r}};
  else if (shape == "diamond") v = {{x, y - 1.2 * r}, {x + 1.2 * r, y}, {x, y + 1.2 * r}, {x - 1.2 * r, y}};
  else if (shape == "cross") {
    const double a = 1.1 * r, b = 0.4 * r;
    v = {{x - a, y - b}, {x - b, y - b}, {x - b, y - a}, {x + b, y - a}, {x + b, y - b}, {x + a, y - b},
         {x + a, y + b}, {x + b, y + b}, {x + b, y + a}, {x - b, y + a}, {x - b, y + b}, {x - a, y + b}};
  } else {  // star: five points
    for (int k = 0; k < 10; ++k) {
      const double angle = -std::numbers::pi / 2 + k * std::numbers::pi / 5, rr = (k % 2 ? 0.55 : 1.35) * r;
      v.push_back({x + rr * std::cos(angle), y + rr * std::sin(angle)});
    }
  }
  s = "<polygon " + extra + " points=\"";
  for (std::size_t k = 0; k < v.size(); ++k) s.append(k ? " " : "").append(pt(v[k][0], v[k][1]));
  return s.append("\"").append(tail);
}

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
  std::map<std::string, Marker> style;
  std::size_t next = 0;
  for (const auto& count : counts) {
    const std::string& name = count.first;  // a named reference: clang 14 cannot capture a structured binding
    const auto known = std::find_if(kKnown.begin(), kKnown.end(), [&](const auto& k) { return name == k.first; });
    style[name] = known != kKnown.end() ? known->second : kOther[next++ % kOther.size()];
  }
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
        std::string extra = "class=\"sample\" data-id=\"";
        extra.append(escape(s.field(r, 0))).append("\" data-status=\"").append(escape(status[r])).append("\"");
        body.append(marker(style[status[r]], f.x(s.number(r, col[a])), f.y(s.number(r, col[b])), 2.6, extra));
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
    body.append("<g class=\"legend-item\">");
    body.append(marker(style[name], lx, ly - 4, 5, "class=\"legend-swatch\" data-status=\"" + escape(name) + "\""));
    body.append(text(lx + 10, ly, lbl, "start", "legend")).append("</g>");
    lx += 40 + 7.5 * static_cast<double>(lbl.size());
  }
  body.append("</g>");
  out.append(svg_element("coverage", "plot", 3 * panel_w, 2 * panel_h + 40, body, "SLIP box coverage"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Coverage of the SLIP box by the ");
  caption.append(std::to_string(s.rows.size())).append(" samples: touchdown leg length l0, horizontal and vertical "
                 "speed u, v and touchdown angle θ0, pairwise, coloured and shaped by the first stage at which a sample failed "
                 "(\"ok\": completed the ideal-actuator stance).</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
