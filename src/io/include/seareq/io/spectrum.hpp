#pragma once
// spectrum.csv, the data of the report's "Why this ωn" figure (docs/method.md §5, torque bandwidth): the amplitude
// spectra of the ideal knee and ankle torques of every stage-3 ok sample, computed from the full-rate output
// instants held in memory (joints.csv keeps only every few of them, which would cut the spectrum well below the
// SEA's bandwidth), summarised per frequency by the median and the 95th percentile over samples.
//
//   spectrum.csv   frequency_hz,knee_median_nm,knee_p95_nm,ankle_median_nm,ankle_p95_nm
//                  one row per frequency of kSpectrumFrequencies log-spaced values in [1, 300] Hz, up to 80 % of the
//                  lowest Nyquist frequency over the samples (beyond it a spectrum aliases); no rows when no sample
//                  is ok. Amplitudes in N·m. A two-link leg has no ankle: its two cells are empty.

#include <array>
#include <ostream>
#include <vector>

#include "seareq/study/pipeline.hpp"

namespace seareq::io {

inline constexpr int kSpectrumFrequencies = 80;
inline constexpr double kSpectrumLowHz = 1.0, kSpectrumHighHz = 300.0;

// Amplitude spectrum of values taken at instants uniformly spaced on [0, duration_s], both ends included: mean
// removed, Hann-windowed, a discrete Fourier sum evaluated at each of f_hz and divided by half the window's sum,
// so that a sinusoid of amplitude a with a whole number of cycles in the window reads a at its frequency (within
// the window's leakage). Requires at least 2 values and duration_s > 0.
std::vector<double> amplitude_spectrum(const std::vector<double>& values, double duration_s,
                                       const std::vector<double>& f_hz);

struct TorqueSpectrum {
  std::vector<double> f_hz;                  // ascending, the rows of spectrum.csv
  std::array<std::vector<double>, 2> knee;   // {median, p95} per frequency [N·m]
  std::array<std::vector<double>, 2> ankle;  // {median, p95}; empty for a two-link leg (no ankle)
  int samples = 0;                           // ok samples summarised
};
// Over the stage-3 ok samples of result, in id order (deterministic; quantiles by linear interpolation).
TorqueSpectrum torque_spectrum(const study::StudyResult& result);

void write_spectrum_csv(std::ostream& out, const TorqueSpectrum& spectrum);

}  // namespace seareq::io
