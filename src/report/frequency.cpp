// Why this ωn: the torque path of Eq. 10 at the required point (Bode magnitude, −3 dB bandwidth marked) above the
// amplitude spectrum of the ideal knee and ankle torques of the ok gaits, on one frequency axis.
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <set>
#include <string_view>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

constexpr int kFrequencies = 80;    // log-spaced evaluation frequencies of the Bode curve
constexpr double kF0Hz = 1.0, kF1Hz = 300.0;

// |τs/τd| of Eq. 10 with the load still (θl = 0), at f_hz.
double torque_gain(double omega_n_hz, double xi, double f_hz) {
  const double x = f_hz / omega_n_hz;
  return std::sqrt((1.0 + 4.0 * xi * xi * x * x) / ((1.0 - x * x) * (1.0 - x * x) + 4.0 * xi * xi * x * x));
}

std::string polyline(const char* css_class, const Frame& f, const std::vector<double>& x_log, const std::vector<double>& y,
                     const std::string& extra) {
  std::string s = "<polyline class=\"";
  s.append(css_class).append("\" ").append(extra).append(" points=\"");
  for (std::size_t n = 0; n < x_log.size(); ++n) {
    if (n) s.append(" ");
    s.append(attr(std::round(f.x(x_log[n]) * 10) / 10)).append(",").append(attr(std::round(f.y(y[n]) * 10) / 10));
  }
  return s.append("\"/>");
}

std::string legend_entry(double x, double y, const std::string& css_class, const std::string& text_content) {
  std::string s = "<g class=\"legend-item\">";
  s.append(line(css_class, x, y, x + 24, y)).append(text(x + 30, y + 4, text_content, "start", "legend"));
  return s.append("</g>");
}

}  // namespace

std::string frequency_figure(const ResultsData& data, int figure_number) {
  std::string out = "<figure class=\"figure\" id=\"fig-frequency\">";
  const nlohmann::json& reqs = data.requirements.at("requirements");
  if (!reqs.contains("omega_n_hz") || !reqs.at("omega_n_hz").contains("min") || data.joints.rows.empty())
    return out.append("<p class=\"empty\">No frequency figure: no bound on ωn was found, or no sample completed the "
                      "ideal stance.</p></figure>");
  const double omega_n_hz = reqs.at("omega_n_hz").at("min").get<double>();
  // ξ of the requirement point, the one requirements.json's bandwidth was computed with.
  const nlohmann::json& w = reqs.at("omega_n_hz");
  const double xi = w.contains("at") && w.at("at").contains("xi") ? w.at("at").at("xi").get<double>()
                    : reqs.contains("xi") && reqs.at("xi").contains("min") ? reqs.at("xi").at("min").get<double>()
                                                                           : 0.3;
  const bool has_bandwidth = reqs.at("omega_n_hz").contains("bandwidth_hz_min");
  const double bandwidth_hz = has_bandwidth ? reqs.at("omega_n_hz").at("bandwidth_hz_min").get<double>() : 0.0;

  std::vector<double> f_hz(kFrequencies), f_log(kFrequencies);
  for (int j = 0; j < kFrequencies; ++j) {
    f_log[static_cast<std::size_t>(j)] = std::log10(kF0Hz) + (std::log10(kF1Hz) - std::log10(kF0Hz)) * j / (kFrequencies - 1);
    f_hz[static_cast<std::size_t>(j)] = std::pow(10.0, f_log[static_cast<std::size_t>(j)]);
  }
  // The spectra as the run computed them from the full-rate ideal torques (spectrum.csv, io/spectrum.hpp).
  std::vector<double> f_log_valid;
  std::map<std::string, std::array<std::vector<double>, 2>> bands;  // joint → {median, p95}
  // A two-link leg has no ankle (requirements.json's joint_envelopes leave it out): no ankle spectrum drawn.
  const bool has_ankle = !data.requirements.contains("joint_envelopes") ||
                         data.requirements.at("joint_envelopes").contains("ankle");
  double a_max = 1e-6;
  if (data.spectrum) {
    const CsvTable& sp = *data.spectrum;
    for (std::size_t r = 0; r < sp.rows.size(); ++r) {
      f_log_valid.push_back(std::log10(sp.number(r, sp.column("frequency_hz"))));
      for (const char* joint : {"knee", "ankle"}) {
        if (std::string_view(joint) == "ankle" && !has_ankle) continue;
        for (int q = 0; q < 2; ++q) {
          const double a = sp.number(r, sp.column(std::string(joint).append(q ? "_p95_nm" : "_median_nm")));
          bands[joint][static_cast<std::size_t>(q)].push_back(a);
          a_max = std::max(a_max, a);
        }
      }
    }
  }
  const double f_spectrum_max_hz = f_log_valid.empty() ? 0.0 : std::pow(10.0, f_log_valid.back());
  std::set<std::string> ids;
  for (std::size_t r = 0; r < data.joints.rows.size(); ++r) ids.insert(data.joints.field(r, data.joints.column("sample_id")));
  const std::size_t samples = ids.size();

  const double width = 800, height = 540;
  const std::array<double, 2> x_range{std::log10(kF0Hz), std::log10(kF1Hz)};
  const Frame top = make_frame(100, 30, 470, 190, x_range, {-24.0, 6.0});
  // Six decades: the spectra fall by about five from their peak to the SEA's bandwidth and beyond.
  const double a_hi_log = std::ceil(std::log10(a_max)), a_lo_log = a_hi_log - 6.0;
  const Frame bottom = make_frame(100, 280, 470, 200, x_range, {a_lo_log, a_hi_log});
  std::vector<double> x_ticks;
  for (double f : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0}) x_ticks.push_back(std::log10(f));
  std::string body;
  // Axes on log10 values; the tick labels show the frequency itself.
  const auto log_axes = [&](const Frame& f, const std::vector<double>& y_ticks, const std::string& x_title,
                            const std::string& y_title, bool y_log) {
    std::string s = axes(f, {}, {}, x_title, y_title, false);
    for (double t : x_ticks) {
      s.append(line("grid", f.x(t), f.top, f.x(t), f.top + f.height)).append(line("tick", f.x(t), f.top + f.height, f.x(t), f.top + f.height + 5));
      s.append(text(f.x(t), f.top + f.height + 18, label(std::pow(10.0, t)), "middle", "tick-label x-tick"));
    }
    for (double t : y_ticks) {
      s.append(line("grid", f.left, f.y(t), f.left + f.width, f.y(t))).append(line("tick", f.left - 5, f.y(t), f.left, f.y(t)));
      s.append(text(f.left - 8, f.y(t) + 4, y_log ? label(std::pow(10.0, t), 2) : label(t), "end", "tick-label y-tick"));
    }
    return s;
  };
  std::vector<double> db_ticks{-24, -18, -12, -6, 0, 6}, a_ticks;
  for (double e = a_lo_log; e <= a_hi_log + 1e-9; e += 1.0) a_ticks.push_back(e);
  body.append(log_axes(top, db_ticks, "frequency [Hz]", "|τs/τd| [dB]", false));
  body.append(log_axes(bottom, a_ticks, "frequency [Hz]", "torque amplitude [N·m]", true));

  std::vector<double> gain_db(f_hz.size());
  for (std::size_t j = 0; j < f_hz.size(); ++j)
    gain_db[j] = std::clamp(20.0 * std::log10(torque_gain(omega_n_hz, xi, f_hz[j])), -24.0, 6.0);
  std::string extra = "data-omega-n-hz=\"";
  extra.append(attr(omega_n_hz)).append("\" data-xi=\"").append(attr(xi)).append("\"");
  body.append(polyline("bode", top, f_log, gain_db, extra));
  body.append(line("minus3db", top.left, top.y(-3.0), top.left + top.width, top.y(-3.0)));
  for (const auto& [joint, band] : bands) {
    for (int q = 0; q < 2; ++q) {
      std::vector<double> y(band[static_cast<std::size_t>(q)].size());
      for (std::size_t j = 0; j < y.size(); ++j) y[j] = std::clamp(std::log10(std::max(band[static_cast<std::size_t>(q)][j], 1e-12)), a_lo_log, a_hi_log);
      std::string cls = "spectrum ";
      cls.append(joint).append(q ? " p95" : " median");
      std::string e = "data-joint=\"";
      e.append(joint).append("\" data-statistic=\"").append(q ? "p95" : "median").append("\"");
      if (!y.empty()) body.append(polyline(cls.c_str(), bottom, f_log_valid, y, e));
    }
  }
  if (has_bandwidth && bandwidth_hz >= kF0Hz && bandwidth_hz <= kF1Hz) {
    const double x = top.x(std::log10(bandwidth_hz));
    std::string m = "<line class=\"bandwidth\" data-bandwidth-hz=\"";
    m.append(attr(bandwidth_hz)).append("\" x1=\"").append(attr(x)).append("\" y1=\"").append(attr(top.top));
    m.append("\" x2=\"").append(attr(x)).append("\" y2=\"").append(attr(bottom.top + bottom.height)).append("\"/>");
    body.append(m);
  }
  // Legend to the right of the plots.
  const double lx = 590;
  body.append(legend_entry(lx, 40, "bode", "|τs/τd|, Eq. 10, θl = 0"));
  body.append(legend_entry(lx, 60, "minus3db", "−3 dB"));
  std::string bw = "bandwidth ";
  bw.append(label(bandwidth_hz, 4)).append(" Hz");
  if (has_bandwidth) body.append(legend_entry(lx, 80, "bandwidth", bw));
  body.append(legend_entry(lx, 300, "spectrum knee median", "knee, median"));
  body.append(legend_entry(lx, 320, "spectrum knee p95", "knee, 95th pct."));
  if (has_ankle) {
    body.append(legend_entry(lx, 340, "spectrum ankle median", "ankle, median"));
    body.append(legend_entry(lx, 360, "spectrum ankle p95", "ankle, 95th pct."));
  }

  out.append(svg_element("frequency", "plot", width, height, body, "SEA torque bandwidth against the task's torque spectrum"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Why this ωn. Top: the torque path of Eq. 10 at the "
                 "required point (ωn = ").append(label(omega_n_hz, 4)).append(" Hz, ξ = ").append(label(xi, 3));
  caption.append("), with the load still; the vertical line is its −3 dB bandwidth as requirements.json gives it. ");
  if (!data.spectrum) {
    caption.append("No spectra: this directory has no spectrum.csv (written by runs since the spectrum moved out of "
                   "joints.csv).</figcaption>");
    return out.append(caption).append("</figure>");
  }
  caption.append(has_ankle ? "Bottom: amplitude spectra of the ideal knee and ankle torques over the stance of the "
                            : "Bottom: amplitude spectra of the ideal knee torque over the stance of the ");
  caption.append(std::to_string(samples)).append(" samples that completed it (each at its full-rate output instants, "
                 "mean removed, Hann-windowed; spectrum.csv), median and 95th percentile over samples at each "
                 "frequency, up to ");
  caption.append(label(f_spectrum_max_hz, 3)).append(" Hz (80 % of the lowest Nyquist frequency of the samples' "
                 "instants). Torque content right of the line is what the actuator attenuates.</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
