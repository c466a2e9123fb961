#include "seareq/study/frontier.hpp"

#include <algorithm>
#include <cstdint>

#include <boost/math/tools/toms748_solve.hpp>

namespace seareq::study {

std::string_view to_string(LineStatus s) {
  switch (s) {
    case LineStatus::crossed: return "crossed";
    case LineStatus::crossed_more_than_once: return "crossed_more_than_once";
    case LineStatus::holds_everywhere: return "holds_everywhere";
    case LineStatus::holds_nowhere: return "holds_nowhere";
  }
  return "?";
}

double statistic_of(Statistic s, const std::vector<double>& r) {
  const std::size_t n = r.size();
  if (n == 0) return 0.0;
  switch (s) {
    case Statistic::pooled: {
      double sum_sq = 0.0;
      for (double v : r) sum_sq += v * v;  // fixed order: deterministic whatever the threads
      return std::sqrt(sum_sq / static_cast<double>(n));
    }
    case Statistic::max: {
      double m = r.front();
      for (double v : r) m = (std::isnan(v) || v > m) ? v : m;
      return m;
    }
    case Statistic::p95: {
      std::vector<double> sorted(r);
      std::sort(sorted.begin(), sorted.end(), [](double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; });
      const double pos = 0.95 * static_cast<double>(n - 1);
      const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
      const std::size_t hi = std::min(lo + 1, n - 1);
      return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
    }
  }
  return NAN;
}

Bracket find_bracket(const std::vector<double>& stat, double threshold, Demanding direction) {
  Bracket b;
  const int n = static_cast<int>(stat.size());
  if (n == 0) return b;
  const auto at_rank = [&](int r) { return direction == Demanding::higher ? r : n - 1 - r; };  // r = 0: least
  const auto holds = [&](int r) { return stat[at_rank(r)] <= threshold; };
  bool all = true;
  for (int r = 0; r < n; ++r) all = all && holds(r);
  if (all) {
    b.status = LineStatus::holds_everywhere;
    b.holding = at_rank(0);
    return b;
  }
  for (int r = 0; r + 1 < n; ++r) {
    if (holds(r) == holds(r + 1)) continue;
    ++b.sign_changes;
    if (!holds(r) && holds(r + 1)) {  // a bound transition; later ones are nearer the demanding end
      b.failing = at_rank(r);
      b.holding = at_rank(r + 1);
    }
  }
  if (b.holding < 0) {
    b.status = LineStatus::holds_nowhere;
  } else {
    b.status = b.sign_changes == 1 ? LineStatus::crossed : LineStatus::crossed_more_than_once;
  }
  return b;
}

Crossing refine_crossing(const std::function<double(double)>& statistic_at, double v_hold, double s_hold,
                         double v_fail, double s_fail, double threshold, const FrontierOptions& options) {
  Crossing c;
  // toms748_solve wants a < b; the function is statistic − threshold (≤ 0 where it holds).
  double a = v_hold, b = v_fail, fa = s_hold - threshold, fb = s_fail - threshold;
  if (a > b) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  if (fa == 0.0 || fb == 0.0) {
    c.value = c.lo = c.hi = fa == 0.0 ? a : b;
    c.converged = true;
    return c;
  }
  const double rel = options.rel_tol;
  const auto tolerance = [rel](double lo, double hi) {
    return std::fabs(hi - lo) <= rel * std::max(std::fabs(lo), std::fabs(hi));
  };
  if (tolerance(a, b)) {  // a bracket narrowed by earlier runs already: nothing to run
    c.lo = a;
    c.hi = b;
    c.value = 0.5 * (a + b);
    c.converged = true;
    return c;
  }
  const auto f = [&](double v) {
    ++c.evaluations;
    const double s = statistic_at(v);
    // A NaN statistic fails (it can never vouch for a point): a large positive value keeps the bracket valid.
    return std::isnan(s) ? 1e300 : s - threshold;
  };
  std::uintmax_t iterations = static_cast<std::uintmax_t>(std::max(1, options.max_evaluations));
  const auto [lo, hi] = boost::math::tools::toms748_solve(f, a, b, fa, fb, tolerance, iterations);
  c.lo = lo;
  c.hi = hi;
  c.value = 0.5 * (lo + hi);
  c.converged = tolerance(lo, hi);
  return c;
}

RequirementPoint choose_requirement_point(const std::vector<FrontierLine>& lines, RoundParam x, double x_lo,
                                          double x_hi, RoundParam y, double y_lo, double y_hi,
                                          const PointValues& fixed,
                                          const std::array<Demanding, kMaxRoundParams>& demanding) {
  const auto demand = [&](RoundParam p, double v) {
    const bool is_x = p == x;
    const double lo = is_x ? x_lo : y_lo, hi = is_x ? x_hi : y_hi;
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return demanding[static_cast<int>(p)] == Demanding::higher ? t : 1.0 - t;
  };
  RequirementPoint best;
  double best_x_demand = 0.0;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const FrontierLine& line = lines[l];
    if (line.status == LineStatus::holds_nowhere) continue;
    PointValues v = fixed;
    v[static_cast<int>(line.param)] = line.crossing;
    v[static_cast<int>(line.fixed_param)] = line.fixed_value;
    const double d = demand(x, v[static_cast<int>(x)]) + demand(y, v[static_cast<int>(y)]);
    const double dx = demand(x, v[static_cast<int>(x)]);
    if (best.line < 0 || d < best.demand - 1e-12 || (std::fabs(d - best.demand) <= 1e-12 && dx < best_x_demand - 1e-12)) {
      best.line = static_cast<int>(l);
      best.values = v;
      best.demand = d;
      best_x_demand = dx;
    }
  }
  if (best.line < 0) return best;
  // The most demanding crossing over every line along the same parameter.
  const RoundParam p = lines[static_cast<std::size_t>(best.line)].param;
  std::optional<double> any;
  bool all_bounded = true;
  for (const FrontierLine& line : lines) {
    if (line.param != p) continue;
    if (line.status == LineStatus::holds_nowhere) {
      all_bounded = false;
      break;
    }
    if (!any || demand(p, line.crossing) > demand(p, *any)) any = line.crossing;
  }
  if (all_bounded) best.bound_for_any = any;
  return best;
}

}  // namespace seareq::study
