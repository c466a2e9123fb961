#include "seareq/study/bootstrap.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace seareq::study {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a counter-based stream, one 64-bit word per (key, counter).
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

Resamples draw_resamples(int b, int m, std::uint64_t seed) {
  Resamples r{b, m, std::vector<int>(static_cast<std::size_t>(b) * m, 0)};
  for (int k = 0; k < b; ++k) {
    const std::uint64_t key = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(k) + 1));
    int* counts = r.counts.data() + static_cast<std::size_t>(k) * m;
    for (int d = 0; d < m; ++d) {
      // Lemire's multiply-shift maps 32 uniform bits onto [0, m) (relative bias at most m / 2^32).
      const std::uint64_t bits = splitmix64(key + static_cast<std::uint64_t>(d)) >> 32;
      ++counts[static_cast<int>((bits * static_cast<std::uint64_t>(m)) >> 32)];
    }
  }
  return r;
}

std::uint64_t bootstrap_seed(const StudyConfig& config) {
  const long long seed = config.frontier.bootstrap_seed != 0 ? config.frontier.bootstrap_seed : config.sampling.seed;
  return splitmix64(static_cast<std::uint64_t>(seed) ^ 0x5eaeb007ull);
}

double resampled_statistic(Statistic s, const std::vector<double>& r, const int* counts) {
  const std::size_t n = r.size();
  if (n == 0) return 0.0;
  switch (s) {
    case Statistic::pooled: {
      double sum_sq = 0.0;
      for (std::size_t k = 0; k < n; ++k) sum_sq += counts[k] * (r[k] * r[k]);
      return std::sqrt(sum_sq / static_cast<double>(n));
    }
    case Statistic::max: {
      double m = -INFINITY;
      for (std::size_t k = 0; k < n; ++k)
        if (counts[k] > 0) m = (std::isnan(r[k]) || r[k] > m) ? r[k] : m;
      return m;
    }
    case Statistic::p95: {
      std::vector<double> drawn;
      drawn.reserve(n);
      for (std::size_t k = 0; k < n; ++k) drawn.insert(drawn.end(), static_cast<std::size_t>(counts[k]), r[k]);
      return statistic_of(Statistic::p95, drawn);
    }
  }
  return NAN;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

void bootstrap_line(FrontierLine& line, Statistic statistic, Demanding direction,
                    const std::vector<double>& thresholds_m, const Resamples& resamples) {
  line.ci95_lo = line.ci95_hi = NAN;
  line.bootstrap_undetermined = 0;
  if (resamples.b == 0 || line.points.empty()) return;
  std::vector<double> values;
  for (const LineEvaluation& p : line.points) values.push_back(p.value);
  const double demanding_end = direction == Demanding::higher ? values.back() : values.front();
  std::vector<double> crossings(static_cast<std::size_t>(resamples.b));
  tbb::parallel_for(0, resamples.b, [&](int b) {
    const int* counts = resamples.of(b);
    const double c = interpolated_crossing(
        values, [&](int k) { return resampled_statistic(statistic, line.points[k].per_sample_rmse_m, counts); },
        thresholds_m[static_cast<std::size_t>(b)], direction);
    crossings[static_cast<std::size_t>(b)] = c;
  });
  for (double& c : crossings) {
    if (!std::isnan(c)) continue;
    ++line.bootstrap_undetermined;
    c = demanding_end;
  }
  line.ci95_lo = quantile(crossings, 0.025);
  line.ci95_hi = quantile(crossings, 0.975);
}

}  // namespace seareq::study
