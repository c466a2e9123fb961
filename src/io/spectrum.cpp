#include "seareq/io/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "seareq/core/error.hpp"
#include "seareq/study/bootstrap.hpp"

namespace seareq::io {

std::vector<double> amplitude_spectrum(const std::vector<double>& values, double duration_s,
                                       const std::vector<double>& f_hz) {
  const std::size_t n = values.size();
  double mean = 0.0;
  for (double v : values) mean += v / static_cast<double>(n);
  std::vector<double> u(n);
  double window_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n - 1));
    u[k] = (values[k] - mean) * w;
    window_sum += w;
  }
  const double dt_s = duration_s / static_cast<double>(n - 1);
  std::vector<double> a(f_hz.size());
  for (std::size_t j = 0; j < f_hz.size(); ++j) {
    // e^{-iωt} by repeated multiplication: one complex product per instant instead of a sin and a cos.
    const std::complex<double> step = std::polar(1.0, -2.0 * std::numbers::pi * f_hz[j] * dt_s);
    std::complex<double> phase = 1.0, sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      sum += u[k] * phase;
      phase *= step;
    }
    a[j] = 2.0 * std::abs(sum) / window_sum;
  }
  return a;
}

TorqueSpectrum torque_spectrum(const study::StudyResult& result) {
  TorqueSpectrum out;
  std::vector<const study::SampleOutcome*> ok;
  double f_max_hz = kSpectrumHighHz;
  for (const study::SampleOutcome& o : result.outcomes) {
    const std::vector<sim::LegSample>& tr = o.leg.trajectory;
    if (o.leg.status != sim::LegStatus::ok || tr.size() < 4 || !(tr.back().t_s > tr.front().t_s)) continue;
    ok.push_back(&o);
    const double nyquist_hz = static_cast<double>(tr.size() - 1) / (2.0 * (tr.back().t_s - tr.front().t_s));
    f_max_hz = std::min(f_max_hz, 0.8 * nyquist_hz);
  }
  std::sort(ok.begin(), ok.end(), [](const auto* a, const auto* b) { return a->id < b->id; });
  out.samples = static_cast<int>(ok.size());
  if (ok.empty()) return out;
  for (int j = 0; j < kSpectrumFrequencies; ++j) {
    const double f = kSpectrumLowHz * std::pow(kSpectrumHighHz / kSpectrumLowHz, static_cast<double>(j) / (kSpectrumFrequencies - 1));
    if (f <= f_max_hz) out.f_hz.push_back(f);
  }
  // Per joint (knee index 1, ankle index 0 of sim::kJointNames): every sample's spectrum, then the quantiles. A
  // two-link leg has no ankle: its bands stay empty.
  const bool ankle = sim::has_joint(result.config.leg.chain.link_count(), 0);
  for (const auto& [joint, bands] : {std::pair{1, &out.knee}, std::pair{0, &out.ankle}}) {
    if (joint == 0 && !ankle) continue;
    std::vector<std::vector<double>> per_sample;
    for (const study::SampleOutcome* o : ok) {
      std::vector<double> tau_nm;
      for (const sim::LegSample& s : o->leg.trajectory) tau_nm.push_back(s.torque_nm[static_cast<std::size_t>(joint)]);
      per_sample.push_back(amplitude_spectrum(tau_nm, o->leg.trajectory.back().t_s - o->leg.trajectory.front().t_s, out.f_hz));
    }
    for (std::size_t j = 0; j < out.f_hz.size(); ++j) {
      std::vector<double> v;
      for (const std::vector<double>& s : per_sample) v.push_back(s[j]);
      (*bands)[0].push_back(study::quantile(v, 0.5));
      (*bands)[1].push_back(study::quantile(v, 0.95));
    }
  }
  return out;
}

void write_spectrum_csv(std::ostream& out, const TorqueSpectrum& spectrum) {
  out << "frequency_hz,knee_median_nm,knee_p95_nm,ankle_median_nm,ankle_p95_nm\n";
  const bool ankle = !spectrum.ankle[0].empty();  // a two-link leg's ankle: empty cells, as samples.csv has
  for (std::size_t j = 0; j < spectrum.f_hz.size(); ++j)
    out << format_number(spectrum.f_hz[j]) << ',' << format_number(spectrum.knee[0][j]) << ','
        << format_number(spectrum.knee[1][j]) << ',' << (ankle ? format_number(spectrum.ankle[0][j]) : "") << ','
        << (ankle ? format_number(spectrum.ankle[1][j]) : "") << '\n';
}

}  // namespace seareq::io
