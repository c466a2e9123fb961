#pragma once
// Stage 5's frontier (docs/method.md §6): along every grid line of a round (one swept parameter varying, the
// other held at one of its grid values), the value where the criterion's statistic equals the threshold.
//
// A point "holds" when its statistic is ≤ the threshold (a NaN statistic never holds). Along a line, ordered
// from its least demanding end to its most demanding one, a *bound transition* is a pair of adjacent grid
// points where the less demanding one fails and the more demanding one holds: past it (towards the demanding
// end) the parameter is good enough. The line's status:
//   holds_everywhere        every grid point holds: no bound within [lo, hi]; the "crossing" is the least
//                           demanding end (an edge, never a requirement)
//   holds_nowhere           no bound transition: no grid point holds, or the points that hold all lie on the
//                           less demanding side of a failure (no bound of the form "at least this demanding")
//   crossed                 exactly one sign change, a bound transition
//   crossed_more_than_once  more than one sign change; the bound transition nearest the demanding end is taken
// A crossing is refined between its two grid points by TOMS 748 (Alefeld, Potra & Shi 1995) on new SEA runs,
// until the bracket is narrower than rel_tol relative to the crossing.
//
// The requirement point of a round is the least demanding point of its frontier (normalised demand sum, as for
// grid corners); see choose_requirement_point.

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "seareq/study/config.hpp"

namespace seareq::study {

enum class LineStatus { crossed, crossed_more_than_once, holds_everywhere, holds_nowhere };
std::string_view to_string(LineStatus s);

// The statistic of a set of per-sample RMSEs [m]; 0 for an empty set. NaN entries make it NaN (pooled, max)
// or sort last (p95).
double statistic_of(Statistic s, const std::vector<double>& per_sample_rmse_m);

// Where the transition nearest the demanding end lies on a line of grid points (values ascending).
struct Bracket {
  LineStatus status = LineStatus::holds_nowhere;
  int holding = -1;   // crossed*: the grid index on the demanding side; holds_everywhere: the least demanding end
  int failing = -1;   // crossed*: the grid index on the less demanding side; else -1
  int sign_changes = 0;
};
Bracket find_bracket(const std::vector<double>& statistic_m, double threshold_m, Demanding direction);

// A refined crossing: the midpoint of TOMS 748's last bracket [lo, hi].
struct Crossing {
  double value = NAN;
  double lo = NAN, hi = NAN;
  int evaluations = 0;     // calls of statistic_at
  bool converged = false;  // the bracket met rel_tol within max_evaluations
};
// statistic_at(v) gives the statistic at parameter value v (SEA runs); (v_hold, s_hold) holds and (v_fail,
// s_fail) fails. Exact zeros of statistic − threshold, and a bracket already within rel_tol, end the search
// at once (no evaluation).
Crossing refine_crossing(const std::function<double(double)>& statistic_at, double v_hold, double s_hold,
                         double v_fail, double s_fail, double threshold_m, const FrontierOptions& options);

// The crossing nearest the demanding end of a line through evaluated points (values ascending), by linear
// interpolation of the statistic between the two points of the bound transition; the least demanding end's
// value when every point holds; NaN when there is no bound transition. statistic_at(k) is called lazily, from
// the demanding end inwards, only as far as needed (the bootstrap calls this once per resample and line).
template <class StatisticAt>
double interpolated_crossing(const std::vector<double>& values, StatisticAt&& statistic_at, double threshold_m,
                             Demanding direction) {
  const int n = static_cast<int>(values.size());
  if (n == 0) return NAN;
  // Index of demand rank r (0: least demanding end).
  const auto at_rank = [&](int r) { return direction == Demanding::higher ? n - 1 - r : r; };
  // Walk from the most demanding end; remember the last point that held.
  double s_prev = 0.0;
  bool prev_holds = false;
  for (int r = 0; r < n; ++r) {
    const int k = at_rank(r);  // r = 0 here is the MOST demanding end
    const double s = statistic_at(k);
    const bool holds = s <= threshold_m;
    if (!holds && prev_holds) {
      const int k_hold = at_rank(r - 1);
      const double t = (threshold_m - s_prev) / (s - s_prev);
      return values[k_hold] + t * (values[k] - values[k_hold]);
    }
    prev_holds = holds;
    s_prev = s;
  }
  return prev_holds ? values[at_rank(n - 1)] : NAN;
}

// A SEA point evaluated on a frontier line: a grid point or a refinement run.
struct LineEvaluation {
  double value = 0.0;                     // the line parameter's value (config units)
  double statistic_m = 0.0;
  std::vector<double> per_sample_rmse_m;  // stage-3 ok samples in ascending id (failed runs held last position)
  std::vector<int> failed_ids;            // samples whose SEA run failed at this point
  bool decided_by_failed = false;         // leaving the failed runs out would flip the verdict
  bool on_grid = false;
};

struct FrontierLine {
  RoundParam param = SeaParam::omega_n;      // varies along the line
  RoundParam fixed_param = SeaParam::xi;     // the other swept parameter, held at ...
  double fixed_value = 0.0;                  // ... this grid value
  int fixed_index = 0;                       // its index on its axis
  LineStatus status = LineStatus::holds_nowhere;
  int sign_changes = 0;
  double crossing = NAN;                     // refined (crossed*), the least demanding end (holds_everywhere)
  double grid_holding = NAN, grid_failing = NAN;  // the bracket's grid values (crossed*); edge: both the end
  double ci95_lo = NAN, ci95_hi = NAN;       // percentile bootstrap of a refined crossing (NaN otherwise)
  int bootstrap_undetermined = 0;            // resamples without a bound transition on this line
  bool converged = true;                     // TOMS 748 met rel_tol
  int refine_evaluations = 0;
  std::vector<LineEvaluation> points;        // ascending value: the grid points and every refinement run
  bool refined() const { return status == LineStatus::crossed || status == LineStatus::crossed_more_than_once; }
};

// The least demanding point of a round's frontier.
struct RequirementPoint {
  int line = -1;                   // index into the round's frontier; -1: no line has a bound
  PointValues values{};            // ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s], then the swept keys
  double demand = 0.0;             // normalised demand sum in [0, 2]
  // The bound on the line's parameter that holds for every value of the other swept parameter on the grid:
  // the most demanding crossing over all lines along that parameter (empty when one of them has no bound).
  std::optional<double> bound_for_any;
};

// Chooses among the lines that have a bound (crossed*, holds_everywhere) the point (crossing, fixed value)
// with the smallest normalised demand sum over the axes [x_lo, x_hi] × [y_lo, y_hi]; ties go to the smaller
// demand along x, then to the earlier line. `fixed` holds the values of the parameters not swept (by
// RoundParam index).
RequirementPoint choose_requirement_point(const std::vector<FrontierLine>& lines, RoundParam x, double x_lo,
                                          double x_hi, RoundParam y, double y_lo, double y_hi,
                                          const PointValues& fixed,
                                          const std::array<Demanding, kMaxRoundParams>& demanding);

}  // namespace seareq::study
