#include "seareq/report/svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace seareq::report {

std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string label(double v, int digits) {
  if (std::abs(v) < 1e-12) v = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  std::string s = buffer;
  if (!s.empty() && s[0] == '-') {
    std::string out = "−";
    out.append(s, 1);
    return out;
  }
  return s;
}

std::string attr(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

namespace {

double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw * 0.999) return m * magnitude;
  return 10.0 * magnitude;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double step = nice_step(lo, hi, target);
  const double eps = step * 1e-9;
  std::vector<double> ticks;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
    const double t = k * step;
    ticks.push_back(std::abs(t) < eps ? 0.0 : t);
  }
  return ticks;
}

std::array<double, 2> nice_range(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    return {lo - pad, hi + pad};
  }
  const double step = nice_step(lo, hi, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

double Scale::operator()(double v) const {
  if (d1 == d0) return 0.5 * (r0 + r1);
  return r0 + (v - d0) / (d1 - d0) * (r1 - r0);
}

std::string viridis(double t) {
  // 9 stops of matplotlib's viridis, interpolated linearly in sRGB.
  static constexpr std::array<std::array<double, 3>, 9> kStops{{{68, 1, 84},
                                                                 {71, 44, 122},
                                                                 {59, 81, 139},
                                                                 {44, 113, 142},
                                                                 {33, 144, 141},
                                                                 {39, 173, 129},
                                                                 {92, 200, 99},
                                                                 {170, 220, 50},
                                                                 {253, 231, 37}}};
  if (!(t > 0.0)) t = 0.0;
  if (t > 1.0) t = 1.0;
  const double x = t * (kStops.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(x), kStops.size() - 2);
  const double f = x - static_cast<double>(k);
  char buffer[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<int>(std::lround(kStops[k][c] * (1 - f) + kStops[k + 1][c] * f));
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buffer;
}

Frame make_frame(double left, double top, double width, double height, std::array<double, 2> x_range,
                 std::array<double, 2> y_range) {
  return {left, top, width, height, {x_range[0], x_range[1], left, left + width},
          {y_range[0], y_range[1], top + height, top}};
}

std::string text(double x, double y, std::string_view content, std::string_view anchor, std::string_view css_class) {
  std::string s = "<text x=\"";
  s.append(attr(x)).append("\" y=\"").append(attr(y)).append("\" text-anchor=\"").append(anchor).append("\"");
  if (!css_class.empty()) s.append(" class=\"").append(css_class).append("\"");
  s.append(">").append(escape(content)).append("</text>");
  return s;
}

std::string line(std::string_view css_class, double x1, double y1, double x2, double y2) {
  std::string s = "<line class=\"";
  s.append(css_class).append("\" x1=\"").append(attr(x1)).append("\" y1=\"").append(attr(y1));
  s.append("\" x2=\"").append(attr(x2)).append("\" y2=\"").append(attr(y2)).append("\"/>");
  return s;
}

std::string rect(std::string_view css_class, double x, double y, double w, double h, std::string_view extra) {
  std::string s = "<rect class=\"";
  s.append(css_class).append("\" x=\"").append(attr(x)).append("\" y=\"").append(attr(y));
  s.append("\" width=\"").append(attr(w)).append("\" height=\"").append(attr(h)).append("\"");
  if (!extra.empty()) s.append(" ").append(extra);
  s.append("/>");
  return s;
}

std::string axes(const Frame& f, const std::vector<double>& x_ticks, const std::vector<double>& y_ticks,
                 std::string_view x_title, std::string_view y_title, bool grid) {
  std::string s = "<g class=\"axes\">";
  const double bottom = f.top + f.height, right = f.left + f.width;
  for (double t : x_ticks) {
    const double x = f.x(t);
    if (grid) s.append(line("grid", x, f.top, x, bottom));
    s.append(line("tick", x, bottom, x, bottom + 5));
    s.append(text(x, bottom + 18, label(t), "middle", "tick-label x-tick"));
  }
  for (double t : y_ticks) {
    const double y = f.y(t);
    if (grid) s.append(line("grid", f.left, y, right, y));
    s.append(line("tick", f.left - 5, y, f.left, y));
    s.append(text(f.left - 8, y + 4, label(t), "end", "tick-label y-tick"));
  }
  s.append(rect("frame", f.left, f.top, f.width, f.height, ""));
  s.append(text(f.left + f.width / 2, bottom + 38, x_title, "middle", "axis-title x-title"));
  s.append("<text class=\"axis-title y-title\" text-anchor=\"middle\" transform=\"translate(");
  s.append(attr(f.left - 48)).append(",").append(attr(f.top + f.height / 2)).append(") rotate(-90)\">");
  s.append(escape(y_title)).append("</text></g>");
  return s;
}

std::string svg_element(std::string_view id, std::string_view css_class, double width, double height,
                        const std::string& body, std::string_view aria_label) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"";
  s.append(id).append("\" class=\"").append(css_class).append("\" viewBox=\"0 0 ").append(attr(width)).append(" ");
  s.append(attr(height)).append("\" width=\"").append(attr(width)).append("\" height=\"").append(attr(height));
  s.append("\" role=\"img\" aria-label=\"").append(escape(aria_label)).append("\">");
  s.append(body).append("</svg>");
  return s;
}

}  // namespace seareq::report
