// Why this ωn: the torque path of Eq. 10 at the required point (Bode magnitude, −3 dB bandwidth marked) above the
// amplitude spectrum of the ideal knee and ankle torques of the ok gaits, on one frequency axis.
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>

#include "seareq/report/figures.hpp"
#include "seareq/report/svg.hpp"

namespace seareq::report {
namespace {

constexpr int kResample = 64;       // uniform instants per stance
constexpr int kFrequencies = 80;    // log-spaced evaluation frequencies
constexpr double kF0Hz = 1.0, kF1Hz = 300.0;

// |τs/τd| of Eq. 10 with the load still (θl = 0), at f_hz.
double torque_gain(double omega_n_hz, double xi, double f_hz) {
  const double x = f_hz / omega_n_hz;
  return std::sqrt((1.0 + 4.0 * xi * xi * x * x) / ((1.0 - x * x) * (1.0 - x * x) + 4.0 * xi * xi * x * x));
}

// Amplitude spectrum of one stance's torque: resampled uniformly (linear interpolation) on [0, T], mean removed,
// Hann-windowed, and evaluated at the given frequencies, scaled so that a sinusoid of amplitude a reads a.
std::vector<double> amplitude_spectrum(const std::vector<double>& t_s, const std::vector<double>& tau_nm,
                                       const std::vector<double>& f_hz) {
  const double T = t_s.back();
  std::vector<double> u(kResample);
  std::size_t k = 0;
  for (int n = 0; n < kResample; ++n) {
    const double t = T * n / (kResample - 1);
    while (k + 2 < t_s.size() && t_s[k + 1] < t) ++k;
    const double w = t_s[k + 1] > t_s[k] ? std::clamp((t - t_s[k]) / (t_s[k + 1] - t_s[k]), 0.0, 1.0) : 0.0;
    u[static_cast<std::size_t>(n)] = tau_nm[k] + w * (tau_nm[k + 1] - tau_nm[k]);
  }
  double mean = 0.0;
  for (double v : u) mean += v / kResample;
  double window_sum = 0.0;
  for (int n = 0; n < kResample; ++n) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / (kResample - 1));
    u[static_cast<std::size_t>(n)] = (u[static_cast<std::size_t>(n)] - mean) * w;
    window_sum += w;
  }
  std::vector<double> a(f_hz.size());
  for (std::size_t j = 0; j < f_hz.size(); ++j) {
    std::complex<double> sum = 0.0;
    for (int n = 0; n < kResample; ++n)
      sum += u[static_cast<std::size_t>(n)] * std::polar(1.0, -2.0 * std::numbers::pi * f_hz[j] * T * n / (kResample - 1));
    a[j] = 2.0 * std::abs(sum) / window_sum;
  }
  return a;
}

// The q-quantile (lower order statistic) of v.
double quantile(std::vector<double> v, double q) {
  const std::size_t i = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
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
  const double xi = reqs.contains("xi") && reqs.at("xi").contains("min") ? reqs.at("xi").at("min").get<double>() : 0.3;
  const bool has_bandwidth = reqs.at("omega_n_hz").contains("bandwidth_hz_min");
  const double bandwidth_hz = has_bandwidth ? reqs.at("omega_n_hz").at("bandwidth_hz_min").get<double>() : 0.0;

  std::vector<double> f_hz(kFrequencies), f_log(kFrequencies);
  for (int j = 0; j < kFrequencies; ++j) {
    f_log[static_cast<std::size_t>(j)] = std::log10(kF0Hz) + (std::log10(kF1Hz) - std::log10(kF0Hz)) * j / (kFrequencies - 1);
    f_hz[static_cast<std::size_t>(j)] = std::pow(10.0, f_log[static_cast<std::size_t>(j)]);
  }
  // Per joint, per sample the spectrum; then the median and the 95th percentile over samples at each frequency.
  const CsvTable& jt = data.joints;
  const std::size_t c_id = jt.column("sample_id"), c_t = jt.column("t_s");
  std::map<std::string, std::vector<std::vector<double>>> spectra;  // joint → samples → frequencies
  std::size_t samples = 0;
  double nyquist_hz = INFINITY;  // the lowest over samples: joints.csv holds every few output instants only
  for (std::size_t begin = 0; begin < jt.rows.size();) {
    std::size_t end = begin;
    while (end < jt.rows.size() && jt.field(end, c_id) == jt.field(begin, c_id)) ++end;
    if (end - begin >= 4) {
      ++samples;
      const double T = jt.number(end - 1, c_t) - jt.number(begin, c_t);
      if (T > 0.0) nyquist_hz = std::min(nyquist_hz, static_cast<double>(end - begin - 1) / (2.0 * T));
      for (const char* joint : {"knee", "ankle"}) {
        const std::size_t c_tau = jt.column(std::string("torque_").append(joint).append("_nm"));
        std::vector<double> t, tau;
        for (std::size_t r = begin; r < end; ++r) {
          t.push_back(jt.number(r, c_t) - jt.number(begin, c_t));
          tau.push_back(jt.number(r, c_tau));
        }
        spectra[joint].push_back(amplitude_spectrum(t, tau, f_hz));
      }
    }
    begin = end;
  }
  // Spectra only below 80 % of the Nyquist frequency of the sparsest sample (beyond it they alias).
  const double f_spectrum_max_hz = 0.8 * nyquist_hz;
  std::size_t valid = 0;
  while (valid < f_hz.size() && f_hz[valid] <= f_spectrum_max_hz) ++valid;
  const std::vector<double> f_log_valid(f_log.begin(), f_log.begin() + static_cast<std::ptrdiff_t>(valid));
  std::map<std::string, std::array<std::vector<double>, 2>> bands;  // joint → {median, p95}
  double a_max = 1e-6;
  for (const auto& [joint, per_sample] : spectra)
    for (std::size_t j = 0; j < valid; ++j) {
      std::vector<double> v;
      for (const auto& s : per_sample) v.push_back(s[j]);
      bands[joint][0].push_back(quantile(v, 0.5));
      bands[joint][1].push_back(quantile(v, 0.95));
      a_max = std::max(a_max, bands[joint][1].back());
    }

  const double width = 800, height = 540;
  const std::array<double, 2> x_range{std::log10(kF0Hz), std::log10(kF1Hz)};
  const Frame top = make_frame(80, 30, 480, 190, x_range, {-24.0, 6.0});
  const double a_lo_log = std::floor(std::log10(a_max)) - 3.0, a_hi_log = std::ceil(std::log10(a_max));
  const Frame bottom = make_frame(80, 280, 480, 200, x_range, {a_lo_log, a_hi_log});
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
  const double lx = 580;
  body.append(legend_entry(lx, 40, "bode", "|τs/τd|, Eq. 10, θl = 0"));
  body.append(legend_entry(lx, 60, "minus3db", "−3 dB"));
  std::string bw = "bandwidth ";
  bw.append(label(bandwidth_hz, 4)).append(" Hz");
  if (has_bandwidth) body.append(legend_entry(lx, 80, "bandwidth", bw));
  body.append(legend_entry(lx, 300, "spectrum knee median", "knee, median"));
  body.append(legend_entry(lx, 320, "spectrum knee p95", "knee, 95th pct."));
  body.append(legend_entry(lx, 340, "spectrum ankle median", "ankle, median"));
  body.append(legend_entry(lx, 360, "spectrum ankle p95", "ankle, 95th pct."));

  out.append(svg_element("frequency", "plot", width, height, body, "SEA torque bandwidth against the task's torque spectrum"));
  std::string caption = "<figcaption><b>Fig. ";
  caption.append(std::to_string(figure_number)).append(".</b> Why this ωn. Top: the torque path of Eq. 10 at the "
                 "required point (ωn = ").append(label(omega_n_hz, 4)).append(" Hz, ξ = ").append(label(xi, 3));
  caption.append("), with the load still; the vertical line is its −3 dB bandwidth. Bottom: amplitude spectra of the "
                 "ideal knee and ankle torques over the stance of the ");
  caption.append(std::to_string(samples)).append(" samples that completed it (each resampled uniformly on [0, T], "
                 "mean removed, Hann-windowed), median and 95th percentile over samples at each frequency, up to ");
  caption.append(label(f_spectrum_max_hz, 3)).append(" Hz (80 % of the Nyquist frequency of joints.csv's instants). Torque "
                 "content right of the line is what the actuator attenuates.</figcaption>");
  return out.append(caption).append("</figure>");
}

}  // namespace seareq::report
