// The report as a user sees it (issue 6, item 6; issue 13): a tiny study's results rendered by headless Chromium.
// The rendered DOM must hold every figure with all its data (counted against the result files), the layout must
// keep every legend entry clear of the others, of the plot frames and of its figure's edge (boxes measured by
// the browser), and the screenshot must be a PNG.
#include "support/files.hpp"
#include "support/small_study.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <unistd.h>

#include "seareq/io/config.hpp"
#include "seareq/io/figure_data.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/check_page.hpp"
#include "seareq/report/report.hpp"
#include "seareq/study/check.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::report {
namespace {

namespace fs = std::filesystem;
constexpr const char* kChromium = "/usr/bin/chromium";

using test::count_of;

std::size_t data_rows(const fs::path& csv) { return count_of(test::read_file(csv), "\n") - 1; }

// The paper's study made tiny: N = 20 samples, 3 × 3 grids, with the resolved config as `seareq run` writes it.
// `terminal` receives what `seareq run` prints at the end (io::print_summary).
fs::path tiny_results(const fs::path& dir, std::string& terminal) {
  const study::StudyConfig config = test::small_paper_study(20);
  const study::StudyResult result = study::run_study(config);
  io::write_results(result, dir);
  io::write_figure_data(result, dir);
  io::write_file_atomically(dir / "config.toml", io::to_toml(config));
  write_report(dir);
  std::ostringstream out;
  io::print_summary(out, result, 0.0);
  terminal = out.str();
  return dir;
}

// Every start tag of the DOM that contains `marker`.
std::vector<std::string> tags(const std::string& dom, const std::string& marker) {
  std::vector<std::string> out;
  for (std::size_t p = dom.find(marker); p != std::string::npos; p = dom.find(marker, p + 1)) {
    const std::size_t open = dom.rfind('<', p);
    out.push_back(dom.substr(open, dom.find('>', p) - open));
  }
  return out;
}
// The value of attribute `name` in a start tag ("" when absent).
std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t a = tag.find(" " + name + "=\"");
  if (a == std::string::npos) return "";
  const std::size_t v = a + name.size() + 3;
  return tag.substr(v, tag.find('"', v) - v);
}
double number_attribute(const std::string& tag, const std::string& name) { return std::stod(attribute(tag, name)); }

// Text as the DOM serialises it, back to characters.
std::string unescape(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""},
                                 {"&#39;", "'"}, {"&nbsp;", "\u00a0"}, {"&amp;", "&"}})
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// The vertices "x,y" of an SVG path's d attribute made of M and L commands.
std::vector<std::array<double, 2>> path_vertices(std::string d) {
  for (char& c : d)
    if (c == 'M' || c == 'L' || c == ',') c = ' ';
  std::istringstream in(d);
  std::vector<std::array<double, 2>> out;
  double x = 0, y = 0;
  while (in >> x >> y) out.push_back({x, y});
  return out;
}

// The data → pixel map of one axis of a heatmap, from its cells: pixel centre = a·value + b.
struct AxisMap {
  double a = 0, b = 0;
  double value(double px) const { return (px - b) / a; }
};
AxisMap cell_axis(const std::vector<std::string>& cells, const char* pos, const char* size, const char* data) {
  std::vector<std::array<double, 2>> pairs;  // (value, pixel centre)
  for (const std::string& c : cells)
    pairs.push_back({number_attribute(c, data), number_attribute(c, pos) + number_attribute(c, size) / 2});
  const auto [lo, hi] = std::minmax_element(pairs.begin(), pairs.end(), [](const auto& p, const auto& q) { return p[0] < q[0]; });
  AxisMap m;
  m.a = ((*hi)[1] - (*lo)[1]) / ((*hi)[0] - (*lo)[0]);
  m.b = (*lo)[1] - m.a * (*lo)[0];
  return m;
}

// Measures, in the rendered page, the box of every figure, plot frame, legend entry and curve, and appends them
// to the page as lines "<svg id> <kind> left top right bottom" inside <pre id="probe"> for --dump-dom.
constexpr const char* kProbe = R"js(<script>
(function () {
  const lines = [];
  const box = (e) => { const r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom].join(' '); };
  document.querySelectorAll('svg.plot').forEach((svg) => {
    lines.push(svg.id + ' svg ' + box(svg));
    svg.querySelectorAll('rect.frame').forEach((e) => lines.push(svg.id + ' frame ' + box(e)));
    svg.querySelectorAll('.legend-item').forEach((e) => lines.push(svg.id + ' legend ' + box(e)));
    svg.querySelectorAll('polyline').forEach((e) => lines.push(svg.id + ' curve ' + box(e)));
  });
  const pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = lines.join('\n');
  document.body.appendChild(pre);
})();
</script>)js";

struct Box {
  double left, top, right, bottom;
  bool overlaps(const Box& o, double slack) const {
    return left < o.right - slack && o.left < right - slack && top < o.bottom - slack && o.top < bottom - slack;
  }
  bool inside(const Box& o, double slack) const {
    return left >= o.left - slack && right <= o.right + slack && top >= o.top - slack && bottom <= o.bottom + slack;
  }
};
std::ostream& operator<<(std::ostream& out, const Box& b) {
  return out << "[" << b.left << ", " << b.top << ", " << b.right << ", " << b.bottom << "]";
}

struct Measured {
  Box svg{};
  std::vector<Box> frames, legends, curves;
};

std::map<std::string, Measured> parse_probe(const std::string& dom) {
  std::map<std::string, Measured> out;
  const std::size_t begin = dom.find("<pre id=\"probe\">");
  if (begin == std::string::npos) return out;
  const std::size_t end = dom.find("</pre>", begin);
  std::istringstream in(dom.substr(begin + 16, end - begin - 16));
  std::string id, kind;
  Box b{};
  while (in >> id >> kind >> b.left >> b.top >> b.right >> b.bottom) {
    Measured& m = out[id];
    if (kind == "svg") m.svg = b;
    else if (kind == "frame") m.frames.push_back(b);
    else if (kind == "legend") m.legends.push_back(b);
    else if (kind == "curve") m.curves.push_back(b);
  }
  return out;
}

// Every legend entry of a figure inside it, clear of its plot frames and of every other entry.
void expect_legends_clear(const std::string& id, const Measured& m) {
  for (std::size_t a = 0; a < m.legends.size(); ++a) {
    EXPECT_TRUE(m.legends[a].inside(m.svg, 0.5)) << id << " legend " << m.legends[a] << " cut by the figure " << m.svg;
    for (const Box& frame : m.frames)
      EXPECT_FALSE(m.legends[a].overlaps(frame, 0.5)) << id << " legend " << m.legends[a] << " on a plot " << frame;
    for (std::size_t b = a + 1; b < m.legends.size(); ++b)
      EXPECT_FALSE(m.legends[a].overlaps(m.legends[b], 0.5)) << id << " legends " << m.legends[a] << " and " << m.legends[b];
  }
}

// The values of attribute `name` on the elements whose start tag contains `marker`, in document order.
std::vector<std::string> attribute_values(const std::string& dom, const std::string& marker, const std::string& name) {
  std::vector<std::string> values;
  for (std::size_t p = dom.find(marker); p != std::string::npos; p = dom.find(marker, p + 1)) {
    const std::size_t open = dom.rfind('<', p), close = dom.find('>', p);
    const std::string tag = dom.substr(open, close - open);
    const std::size_t a = tag.find(" " + name + "=\"");
    if (a == std::string::npos) continue;
    const std::size_t v = a + name.size() + 3;
    values.push_back(tag.substr(v, tag.find('"', v) - v));
  }
  return values;
}

// Runs chromium with a fresh profile; returns its exit status.
int chromium(const fs::path& profile, const std::string& args, const fs::path& stdout_file) {
  std::string cmd = kChromium;
  cmd.append(" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
             " --disable-component-update --disable-sync --user-data-dir=");
  cmd.append(profile.string()).append(" ").append(args).append(" > ").append(stdout_file.string()).append(" 2>/dev/null");
  return std::system(cmd.c_str());
}

TEST(Chromium, RendersEveryFigureWithItsData) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is absent (Debian package chromium, scripts/setup.sh)";
  // Per process: other checkouts on the same machine run this test at the same time.
  const fs::path work = fs::temp_directory_path() / ("seareq_chromium_test_" + std::to_string(::getpid()));
  fs::remove_all(work);
  std::string terminal;
  const fs::path dir = tiny_results(work / "results", terminal);
  const std::string url = "file://" + fs::absolute(dir / "report.html").string();

  ASSERT_EQ(chromium(work / "profile-dom", "--dump-dom " + url, work / "dom.html"), 0);
  const std::string dom = test::read_file(work / "dom.html");
  ASSERT_GT(dom.size(), 1000u) << "empty DOM";
  ASSERT_NE(dom.find("id=\"requirement-table\""), std::string::npos);

  // Heatmaps: one cell per grid point of each round file.
  const nlohmann::json req = nlohmann::json::parse(test::read_file(dir / "requirements.json"));
  int rounds_ran = 0;
  for (const nlohmann::json& r : req.at("rounds")) {
    if (!r.at("ran").get<bool>()) continue;
    ++rounds_ran;
    const std::string name = r.at("name").get<std::string>();
    const std::size_t grid = data_rows(dir / r.at("file").get<std::string>());
    EXPECT_EQ(grid, 9u);
    EXPECT_NE(dom.find("id=\"heatmap-" + name + "\""), std::string::npos) << name;
    std::size_t cells = 0;
    for (std::size_t p = dom.find("class=\"cell\""); p != std::string::npos; p = dom.find("class=\"cell\"", p + 1))
      if (dom.compare(dom.find("data-round=", p), 13 + name.size(), "data-round=\"" + name + "\"") == 0) ++cells;
    EXPECT_EQ(cells, grid) << "round " << name;
    // The cells that meet the criterion are hatched, and the threshold is marked on the colour bar.
    const double threshold_m = r.at("criterion").at("threshold_m").get<double>();
    const CsvTable csv = parse_csv(test::read_file(dir / r.at("file").get<std::string>()), name, {"rmse_m"});
    std::size_t meets = 0;
    for (std::size_t row = 0; row < csv.rows.size(); ++row) meets += csv.number(row, csv.column("rmse_m")) <= threshold_m;
    std::size_t hatched = 0;
    for (std::size_t p = dom.find("<rect class=\"meets\""); p != std::string::npos; p = dom.find("<rect class=\"meets\"", p + 1))
      if (dom.substr(p, dom.find('>', p) - p).find("data-round=\"" + name + "\"") != std::string::npos) ++hatched;
    EXPECT_EQ(hatched, meets) << "round " << name;
    const std::vector<std::string> thresholds = attribute_values(dom, "class=\"threshold\"", "data-threshold-m");
    ASSERT_GE(thresholds.size(), static_cast<std::size_t>(rounds_ran)) << name;
    EXPECT_DOUBLE_EQ(std::stod(thresholds[static_cast<std::size_t>(rounds_ran - 1)]), threshold_m) << name;
  }
  EXPECT_GE(rounds_ran, 1);

  // The statement at the top is the terminal's: every line from "requirement:" up to "status:".
  {
    const std::size_t from = terminal.find("requirement: "), to = terminal.find("status: ");
    ASSERT_NE(from, std::string::npos) << terminal;
    ASSERT_NE(to, std::string::npos) << terminal;
    const std::string printed = terminal.substr(from, to - from);
    const std::size_t begin = dom.find("<pre class=\"statement\">");
    ASSERT_NE(begin, std::string::npos);
    const std::size_t text_begin = dom.find('>', begin) + 1;
    EXPECT_EQ(unescape(dom.substr(text_begin, dom.find("</pre>", begin) - text_begin)), printed);
    EXPECT_NE(printed.find(" — at "), std::string::npos) << "the statement names the conditions: " << printed;
    EXPECT_NE(printed.find("lookup round IV"), std::string::npos) << printed;
  }

  // Table 1: a bound at the grid's edge is never printed as a bound.
  for (const auto& [key, q] : req.at("requirements").items()) {
    const std::size_t row = dom.find("<tr class=\"requirement\" data-param=\"" + key + "\"");
    ASSERT_NE(row, std::string::npos) << key;
    const std::string tr = dom.substr(row, dom.find("</tr>", row) - row);
    EXPECT_EQ(tr.find("no bound within [") != std::string::npos, q.at("edge").get<bool>()) << tr;
  }

  // Frontiers: one path per heatmap whose vertices, mapped back through the cells' positions, are exactly the
  // refined crossings of round-<name>-frontier.csv; the requirement point and its ci95 as requirements.json and
  // the frontier file give them.
  int frontiers = 0;
  for (const nlohmann::json& r : req.at("rounds")) {
    if (!r.at("ran").get<bool>()) continue;
    const std::string name = r.at("name").get<std::string>();
    const std::string x_key = r.at("swept")[0].get<std::string>(), y_key = r.at("swept")[1].get<std::string>();
    const CsvTable f = parse_csv(test::read_file(dir / r.at("frontier_file").get<std::string>()), name,
                                 {"param", "fixed_value", "crossing", "ci95_lo", "ci95_hi", "status"});
    std::vector<std::array<double, 2>> crossings;  // (x, y)
    for (std::size_t row = 0; row < f.rows.size(); ++row) {
      const std::string status = f.field(row, f.column("status"));
      if (status != "crossed" && status != "crossed_more_than_once") continue;
      const double c = f.number(row, f.column("crossing")), v = f.number(row, f.column("fixed_value"));
      crossings.push_back(f.field(row, f.column("param")) == x_key ? std::array{c, v} : std::array{v, c});
    }
    const std::vector<std::string> paths = tags(dom, "<path class=\"frontier\" data-round=\"" + name + "\"");
    ASSERT_EQ(paths.size(), crossings.empty() ? 0u : 1u) << "round " << name;
    if (crossings.empty()) continue;
    ++frontiers;
    std::vector<std::string> cells;
    for (const std::string& c : tags(dom, "<rect class=\"cell\""))
      if (attribute(c, "data-round") == name) cells.push_back(c);
    const AxisMap mx = cell_axis(cells, "x", "width", "data-x"), my = cell_axis(cells, "y", "height", "data-y");
    const std::vector<std::array<double, 2>> vertices = path_vertices(attribute(paths[0], "d"));
    const double sx = std::fabs(1.0 / mx.a), sy = std::fabs(1.0 / my.a);  // one pixel in data units
    const auto near = [&](const std::array<double, 2>& data, const std::array<double, 2>& px) {
      return std::fabs(mx.value(px[0]) - data[0]) < 0.01 * sx && std::fabs(my.value(px[1]) - data[1]) < 0.01 * sy;
    };
    for (const auto& v : vertices)
      EXPECT_TRUE(std::any_of(crossings.begin(), crossings.end(), [&](const auto& c) { return near(c, v); }))
          << "round " << name << ": vertex (" << mx.value(v[0]) << ", " << my.value(v[1]) << ") is no crossing";
    for (const auto& c : crossings)
      EXPECT_TRUE(std::any_of(vertices.begin(), vertices.end(), [&](const auto& v) { return near(c, v); }))
          << "round " << name << ": crossing (" << c[0] << ", " << c[1] << ") not on the path";

    const std::vector<std::string> points = tags(dom, "<path class=\"requirement-point\" data-round=\"" + name + "\"");
    if (r.at("lookup").get<bool>() || !r.contains("requirement_point")) {
      EXPECT_EQ(points.size(), 0u) << "round " << name;
      continue;
    }
    ASSERT_EQ(points.size(), 1u) << "round " << name;
    const nlohmann::json& rp = r.at("requirement_point");
    EXPECT_DOUBLE_EQ(number_attribute(points[0], "data-x"), rp.at("values").at(x_key).get<double>()) << name;
    EXPECT_DOUBLE_EQ(number_attribute(points[0], "data-y"), rp.at("values").at(y_key).get<double>()) << name;
    const std::vector<std::string> ci = tags(dom, "<g class=\"ci95\" data-round=\"" + name + "\"");
    for (std::size_t row = 0; row < f.rows.size(); ++row)
      if (f.field(row, f.column("param")) == rp.at("line").at("param").get<std::string>() &&
          f.number(row, f.column("fixed_value")) == rp.at("line").at("fixed_value").get<double>() &&
          !f.field(row, f.column("ci95_lo")).empty()) {
        ASSERT_EQ(ci.size(), 1u) << "round " << name;
        EXPECT_DOUBLE_EQ(number_attribute(ci[0], "data-lo"), f.number(row, f.column("ci95_lo"))) << name;
        EXPECT_DOUBLE_EQ(number_attribute(ci[0], "data-hi"), f.number(row, f.column("ci95_hi"))) << name;
      }
  }
  EXPECT_GE(frontiers, 2);

  // The lookup figure: per lookup round and per refined requirement, one point per refined crossing of the
  // frontier file's lines along that parameter, with its ci95.
  {
    ASSERT_NE(dom.find("id=\"lookup\""), std::string::npos);
    std::vector<std::pair<std::string, std::string>> panels;  // (round, param)
    for (const nlohmann::json& r : req.at("rounds"))
      if (r.at("ran").get<bool>() && r.at("lookup").get<bool>()) panels.push_back({r.at("name"), r.at("swept")[0]});
    for (const auto& [key, q] : req.at("requirements").items())
      if (q.at("refined").get<bool>()) panels.push_back({q.at("round"), key});
    ASSERT_GE(panels.size(), 2u);
    EXPECT_EQ(tags(dom, "<g class=\"panel\" data-round=").size(), panels.size() + 0u);
    for (const auto& [round, param] : panels) {
      const CsvTable f = parse_csv(test::read_file(dir / ("round-" + round + "-frontier.csv")), round,
                                   {"param", "fixed_value", "crossing", "ci95_lo", "ci95_hi", "status"});
      std::vector<std::string> circles;
      for (const std::string& c : tags(dom, "<circle class=\"lookup-point\" data-round=\"" + round + "\""))
        if (attribute(c, "data-param") == param) circles.push_back(c);
      std::size_t refined = 0;
      for (std::size_t row = 0; row < f.rows.size(); ++row) {
        const std::string status = f.field(row, f.column("status"));
        if (f.field(row, f.column("param")) != param || (status != "crossed" && status != "crossed_more_than_once")) continue;
        ++refined;
        const auto it = std::find_if(circles.begin(), circles.end(), [&](const std::string& c) {
          return number_attribute(c, "data-at") == f.number(row, f.column("fixed_value"));
        });
        ASSERT_NE(it, circles.end()) << round << " " << param << " at " << f.field(row, f.column("fixed_value"));
        EXPECT_DOUBLE_EQ(number_attribute(*it, "data-bound"), f.number(row, f.column("crossing")));
        if (!f.field(row, f.column("ci95_lo")).empty()) {
          EXPECT_DOUBLE_EQ(number_attribute(*it, "data-lo"), f.number(row, f.column("ci95_lo")));
          EXPECT_DOUBLE_EQ(number_attribute(*it, "data-hi"), f.number(row, f.column("ci95_hi")));
        }
      }
      EXPECT_EQ(circles.size(), refined) << round << " " << param;
      EXPECT_GE(refined, 1u) << round << " " << param;
    }
  }

  std::size_t chosen = 0, pareto = 0;
  for (const nlohmann::json& r : req.at("rounds")) {
    if (!r.at("ran").get<bool>()) continue;
    chosen += r.contains("chosen") ? 1 : 0;
    pareto += r.at("pareto").size();
  }
  EXPECT_EQ(count_of(dom, "class=\"chosen\""), chosen);
  EXPECT_EQ(count_of(dom, "class=\"pareto\""), pareto);

  // Coverage: six panels, each one point per row of samples.csv.
  const std::size_t samples = data_rows(dir / "samples.csv");
  EXPECT_EQ(samples, 20u);
  EXPECT_NE(dom.find("id=\"coverage\""), std::string::npos);
  EXPECT_EQ(count_of(dom, "class=\"sample\""), 6 * samples);
  // Every status its own colour and its own marker shape (legible in greyscale).
  {
    const std::vector<std::string> fills = attribute_values(dom, "class=\"legend-swatch\"", "fill");
    const std::vector<std::string> shapes = attribute_values(dom, "class=\"legend-swatch\"", "data-shape");
    ASSERT_GE(fills.size(), 2u);
    ASSERT_EQ(shapes.size(), fills.size());
    for (std::size_t a = 0; a < fills.size(); ++a)
      for (std::size_t b = a + 1; b < fills.size(); ++b) {
        EXPECT_NE(fills[a], fills[b]);
        EXPECT_NE(shapes[a], shapes[b]);
      }
  }

  // Trajectories: an ideal and several SEA polylines for the typical and the worst sample.
  EXPECT_NE(dom.find("id=\"trajectories\""), std::string::npos);
  const std::size_t sea = count_of(dom, "class=\"trajectory sea\"");
  EXPECT_EQ(count_of(dom, "class=\"trajectory ideal\""), 2u);
  EXPECT_EQ(sea, 2u * 3u);  // three ωn of the 3 × 3 round I, per sample
  // Tracking error: the same panels, one error line per SEA line.
  EXPECT_NE(dom.find("id=\"tracking-error\""), std::string::npos);
  EXPECT_EQ(count_of(dom, "class=\"error sea\""), sea);
  // Per role: in each figure a panel and its SEA lines, and the ideal line in the first.
  EXPECT_EQ(count_of(dom, "data-role=\"typical\""), 2u * (1u + sea / 2) + 1u);
  EXPECT_EQ(count_of(dom, "data-role=\"worst\""), 2u * (1u + sea / 2) + 1u);
  // Each panel's time axis ends at its sample's stance time, the last instant of trajectories.csv.
  {
    const CsvTable tr = parse_csv(test::read_file(dir / "trajectories.csv"), "trajectories.csv", {"role", "t_s"});
    std::map<std::string, double> t_end_ms;
    for (std::size_t r = 0; r < tr.rows.size(); ++r)
      t_end_ms[tr.field(r, tr.column("role"))] =
          std::max(t_end_ms[tr.field(r, tr.column("role"))], tr.number(r, tr.column("t_s")) * 1e3);
    const std::vector<std::string> roles = attribute_values(dom, "class=\"panel\" data-role=", "data-role");
    const std::vector<std::string> ends = attribute_values(dom, "class=\"panel\" data-role=", "data-t-end-ms");
    ASSERT_EQ(roles.size(), 4u);  // typical and worst, in both figures
    ASSERT_EQ(ends.size(), 4u);
    for (std::size_t k = 0; k < roles.size(); ++k) EXPECT_DOUBLE_EQ(std::stod(ends[k]), t_end_ms.at(roles[k])) << roles[k];
  }

  // Why this ωn: the SEA's torque path at the required point, its bandwidth marker at requirements.json's value,
  // and the median and 95th percentile spectra of the knee and ankle torques.
  ASSERT_NE(dom.find("id=\"frequency\""), std::string::npos);
  EXPECT_EQ(count_of(dom, "<polyline class=\"bode\""), 1u);
  EXPECT_EQ(count_of(dom, "<polyline class=\"spectrum "), 4u);
  {
    const nlohmann::json& w = req.at("requirements").at("omega_n_hz");
    const std::vector<std::string> bw = attribute_values(dom, "<line class=\"bandwidth\"", "data-bandwidth-hz");
    ASSERT_EQ(bw.size(), 1u);
    EXPECT_DOUBLE_EQ(std::stod(bw[0]), w.at("bandwidth_hz_min").get<double>());
    const std::vector<std::string> wn = attribute_values(dom, "<polyline class=\"bode\"", "data-omega-n-hz");
    ASSERT_EQ(wn.size(), 1u);
    EXPECT_DOUBLE_EQ(std::stod(wn[0]), w.at("min").get<double>());
    // Drawn where the Bode curve crosses the −3 dB line (both in pixels), and inside the spectra's band: they
    // come from the full-rate torques (spectrum.csv) and reach past the bandwidth.
    const std::string marker = tags(dom, "<line class=\"bandwidth\"").at(0), db3 = tags(dom, "<line class=\"minus3db\"").at(0);
    const double x_bw = number_attribute(marker, "x1"), y_3db = number_attribute(db3, "y1");
    std::string bode_points = attribute(tags(dom, "<polyline class=\"bode\"").at(0), "points");
    const std::vector<std::array<double, 2>> bode = path_vertices(bode_points);
    const auto at = std::adjacent_find(bode.begin(), bode.end(), [&](const auto& p, const auto& q) { return p[0] <= x_bw && x_bw <= q[0]; });
    ASSERT_NE(at, bode.end());
    const double t = (x_bw - (*at)[0]) / ((*(at + 1))[0] - (*at)[0]);
    EXPECT_NEAR((*at)[1] + t * ((*(at + 1))[1] - (*at)[1]), y_3db, 1.5) << "the marker is not where |τs/τd| = −3 dB";
    const CsvTable sp = parse_csv(test::read_file(dir / "spectrum.csv"), "spectrum.csv", {"frequency_hz"});
    ASSERT_GE(sp.rows.size(), 2u);
    EXPECT_GT(sp.number(sp.rows.size() - 1, 0), 2.0 * w.at("bandwidth_hz_min").get<double>());
    for (const std::string& line : tags(dom, "<polyline class=\"spectrum ")) {
      const std::vector<std::array<double, 2>> pts = path_vertices(attribute(line, "points"));
      ASSERT_EQ(pts.size(), sp.rows.size());
      EXPECT_GT(pts.back()[0], x_bw) << "the spectrum stops short of the bandwidth";
    }
  }

  // Torque–speed: per joint one point per row of joints.csv, and the envelope.
  const std::size_t instants = data_rows(dir / "joints.csv");
  EXPECT_GT(instants, 0u);
  for (const char* joint : {"ankle", "knee", "hip"}) {
    EXPECT_EQ(count_of(dom, std::string("class=\"point\" data-joint=\"") + joint + "\""), instants) << joint;
  }
  EXPECT_EQ(count_of(dom, "class=\"envelope\" x="), 3u);
  EXPECT_EQ(dom.find("<script"), std::string::npos);
  // One offline file: the only URL is the SVG namespace.
  EXPECT_EQ(count_of(dom, "http"), count_of(dom, "xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_EQ(count_of(dom, "<link"), 0u);
  EXPECT_EQ(count_of(dom, "<img"), 0u);

  // What was studied: the robot, the gaits and the criteria of the run's config.
  ASSERT_NE(dom.find("id=\"studied-table\""), std::string::npos);
  EXPECT_NE(dom.find("data-key=\"robot.body_mass_kg\"><td>robot</td><td>body mass"), std::string::npos);
  EXPECT_NE(dom.find("3 kg; g = 9.81 m/s²"), std::string::npos);
  EXPECT_NE(dom.find("10°: reachable leg length 0.2575 m"), std::string::npos);
  EXPECT_NE(dom.find("ihs, N = 20, seed 1, duplication D = 5, cell centres"), std::string::npos);
  EXPECT_EQ(count_of(dom, "data-key=\"rounds\""), 4u);  // one row per round with its criterion

  // Layout as rendered: every legend entry inside its figure, clear of every plot frame (so of every curve, which
  // stay inside their frames) and of every other entry.
  {
    std::string page = test::read_file(dir / "report.html");
    page.insert(page.rfind("</body>"), kProbe);
    { std::ofstream(work / "probe.html") << page; }
    ASSERT_EQ(chromium(work / "profile-probe", "--window-size=1400,4000 --dump-dom file://" +
                                                   fs::absolute(work / "probe.html").string(),
                       work / "probe-dom.html"),
              0);
    const std::map<std::string, Measured> figures = parse_probe(test::read_file(work / "probe-dom.html"));
    ASSERT_GE(figures.size(), 6u) << "the probe measured no figures";
    std::size_t legends = 0;
    for (const auto& [id, m] : figures) {
      legends += m.legends.size();
      expect_legends_clear(id, m);
      for (const Box& curve : m.curves) {
        bool in_a_frame = false;
        for (const Box& frame : m.frames) in_a_frame = in_a_frame || curve.inside(frame, 2.0);
        EXPECT_TRUE(in_a_frame) << id << " curve " << curve << " outside every frame";
      }
    }
    EXPECT_GE(figures.at("trajectories").legends.size(), 2u * 4u);  // ideal + 3 SEA per panel
    EXPECT_GE(figures.at("tracking-error").legends.size(), 2u * 3u);
    EXPECT_GE(legends, 20u);
  }

  // Screenshot: a non-empty PNG.
  const fs::path png = work / "report.png";
  ASSERT_EQ(chromium(work / "profile-shot", "--screenshot=" + png.string() + " --window-size=1400,4000 " + url,
                     work / "shot.log"),
            0);
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = test::read_file(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}

// check.html as a user sees it: every gait drawn and tabled, the reasons counted as check_run counts them, the
// verdict the terminal prints, a hostile file name shown as text, the legend clear of the plot, one offline file.
TEST(Chromium, RendersTheCheckPageWithItsData) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is absent (Debian package chromium, scripts/setup.sh)";
  const fs::path work = fs::temp_directory_path() / ("seareq_chromium_check_test_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const study::StudyConfig config = test::small_paper_study(20);
  sim::ActuatorSet set = sim::paper_actuators({2.0 * std::numbers::pi * 35.0, 0.65, 100.0, 5.0}, {2.0 * std::numbers::pi * 35.0, 0.65, 100.0, 5.0});
  set.joints[1].parametric.limits = {6.0, 15.0, 0.05};  // binds on some gaits
  const study::CheckResult result = study::run_check(config, set);
  ASSERT_GT(result.n_gaits, 0);
  const std::string hostile = "<script>alert('x')</script>&.toml";
  write_check_page(result, set, std::nullopt, {hostile, "", {}}, work);
  ASSERT_EQ(chromium(work / "profile-dom", "--dump-dom file://" + fs::absolute(work / "check.html").string(),
                     work / "dom.html"),
            0);
  const std::string dom = test::read_file(work / "dom.html");
  ASSERT_GT(dom.size(), 1000u) << "empty DOM";
  const std::size_t gaits = static_cast<std::size_t>(result.n_gaits);
  EXPECT_EQ(tags(dom, "<circle class=\"gait ").size(), gaits);
  EXPECT_EQ(tags(dom, "<tr class=\"gait").size(), gaits);
  std::size_t failing = 0;
  for (const std::string& tag : tags(dom, "<tr class=\"gait")) failing += attribute(tag, "data-pass") == "false";
  EXPECT_EQ(failing, gaits - static_cast<std::size_t>(result.n_pass));
  const std::vector<std::string> reasons = tags(dom, "<tr class=\"reason\"");
  EXPECT_EQ(reasons.size(), result.reason_counts.size());
  for (const std::string& tag : reasons)
    EXPECT_EQ(std::stoi(attribute(tag, "data-count")), result.reason_counts.at(unescape(attribute(tag, "data-reason"))));
  EXPECT_DOUBLE_EQ(number_attribute(tags(dom, "class=\"threshold\" data-threshold-m").at(0), "data-threshold-m"),
                   result.threshold_m);
  const std::size_t verdict = dom.find("<p id=\"verdict\"");
  ASSERT_NE(verdict, std::string::npos);
  const std::size_t text_begin = dom.find('>', verdict) + 1;
  EXPECT_EQ(unescape(dom.substr(text_begin, dom.find("</p>", verdict) - text_begin)), study::check_verdict(result));
  EXPECT_EQ(tags(dom, "<tr class=\"limit").size(), 2u * 5u);  // ankle and knee, five quantities each
  // The file name is text, not markup: no script element, the name shown as written.
  EXPECT_EQ(count_of(dom, "<script"), 0u);
  EXPECT_NE(dom.find("&lt;script&gt;alert('x')&lt;/script&gt;&amp;.toml"), std::string::npos);
  EXPECT_EQ(count_of(dom, "http"), count_of(dom, "xmlns=\"http://www.w3.org/2000/svg\""));

  std::string page = test::read_file(work / "check.html");
  page.insert(page.rfind("</body>"), kProbe);
  { std::ofstream(work / "probe.html") << page; }
  ASSERT_EQ(chromium(work / "profile-probe", "--window-size=1400,3000 --dump-dom file://" +
                                                 fs::absolute(work / "probe.html").string(),
                     work / "probe-dom.html"),
            0);
  const std::map<std::string, Measured> figures = parse_probe(test::read_file(work / "probe-dom.html"));
  ASSERT_EQ(figures.count("check-rmse"), 1u);
  const Measured& m = figures.at("check-rmse");
  EXPECT_EQ(m.legends.size(), 3u);
  expect_legends_clear("check-rmse", m);
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}

}  // namespace
}  // namespace seareq::report
