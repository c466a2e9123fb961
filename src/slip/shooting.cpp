#include "seareq/slip/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace seareq::slip {

std::string_view to_string(SlipStatus status) {
  switch (status) {
    case SlipStatus::ok: return "ok";
    case SlipStatus::no_symmetric_k: return "no_symmetric_k";
    case SlipStatus::step_budget: return "step_budget";
  }
  return "?";
}

double shooting_residual(const SlipParams& params, double k, const StanceOptions& options) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const StanceResult stance = simulate_stance_to_vertical(params, k, options);
  switch (stance.end) {
    case StanceEnd::reached_vertical: return stance.state_vertical[3];
    case StanceEnd::lifted_off:
    case StanceEnd::no_compression: return kInf;  // bounced back before the leg was vertical
    case StanceEnd::collapsed:
    case StanceEnd::timed_out: return -kInf;      // too soft to carry the body over the foot
    case StanceEnd::integration_failed:
    case StanceEnd::step_budget: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Liftoff liftoff_of(const SlipState& x) {
  return {std::atan2(-x[0], x[1]), x[2], x[3]};
}

double symmetry_error(const SlipParams& p, const Liftoff& lo) {
  const double speed = std::hypot(p.u_m_s, p.v_m_s);
  const double angle = std::fabs(lo.theta_rad + p.theta0_rad) / std::max(std::fabs(p.theta0_rad), 1e-300);
  return std::max({angle, std::fabs(lo.u_m_s - p.u_m_s) / speed, std::fabs(lo.v_m_s + p.v_m_s) / speed});
}

namespace {

struct Bracket {
  double k_lo, k_hi, r_lo, r_hi;
};

// Narrows a bracket whose ends may be infinite (collapse / bounce-back regions) by bisection in log k until
// both residuals are finite. Returns false if the sign change is a jump between the two infinite regions.
bool make_finite(const SlipParams& p, const StanceOptions& options, Bracket& b) {
  for (int i = 0; i < 200 && !(std::isfinite(b.r_lo) && std::isfinite(b.r_hi)); ++i) {
    const double k_mid = std::sqrt(b.k_lo * b.k_hi);
    if (k_mid <= b.k_lo || k_mid >= b.k_hi) return false;
    const double r_mid = shooting_residual(p, k_mid, options);
    if (std::isnan(r_mid)) return false;
    if ((r_mid < 0.0) == (b.r_lo < 0.0)) {
      b.k_lo = k_mid;
      b.r_lo = r_mid;
    } else {
      b.k_hi = k_mid;
      b.r_hi = r_mid;
    }
  }
  return std::isfinite(b.r_lo) && std::isfinite(b.r_hi);
}

// TOMS 748 on a finite bracket; returns NaN if R is not continuous there (a residual turns infinite).
double refine_root(const SlipParams& p, const ShootingOptions& options, Bracket b) {
  if (b.r_lo == 0.0) return b.k_lo;
  if (b.r_hi == 0.0) return b.k_hi;
  bool discontinuous = false;
  auto residual = [&](double k) {
    const double r = shooting_residual(p, k, options.stance);
    if (std::isfinite(r)) return r;
    discontinuous = true;
    return r < 0.0 ? -1e300 : 1e300;
  };
  auto close_enough = [&options](double lo, double hi) { return hi - lo <= options.k_rel_tol * lo; };
  std::uintmax_t max_iter = 200;
  auto [lo, hi] = boost::math::tools::toms748_solve(residual, b.k_lo, b.k_hi, b.r_lo, b.r_hi, close_enough, max_iter);
  return discontinuous ? std::numeric_limits<double>::quiet_NaN() : 0.5 * (lo + hi);
}

}  // namespace

SlipRecord shoot_k(const SlipParams& p, const ShootingOptions& options) {
  SlipRecord record;
  const double k_unit = p.mass_kg * p.gravity_m_s2 / p.l0_m;  // k for a dimensionless stiffness of 1
  const int n = std::max(options.scan_points, 2);
  std::vector<double> ks(n), rs(n);
  for (int i = 0; i < n; ++i) {
    const double fraction = static_cast<double>(i) / (n - 1);
    ks[i] = k_unit * options.k_dimless_min * std::pow(options.k_dimless_max / options.k_dimless_min, fraction);
    rs[i] = shooting_residual(p, ks[i], options.stance);
  }
  // A NaN residual is a failed integration; whether one ran out of steps decides the status if no k is found.
  bool out_of_budget = false;
  for (int i = 0; i < n && !out_of_budget; ++i) {
    if (std::isnan(rs[i])) out_of_budget = simulate_stance_to_vertical(p, ks[i], options.stance).end == StanceEnd::step_budget;
  }

  bool chosen = false;
  for (int i = 0; i + 1 < n; ++i) {
    if (std::isnan(rs[i]) || std::isnan(rs[i + 1])) continue;
    if ((rs[i] < 0.0) == (rs[i + 1] < 0.0)) continue;
    Bracket bracket{ks[i], ks[i + 1], rs[i], rs[i + 1]};
    if (!make_finite(p, options.stance, bracket)) continue;
    const double k = refine_root(p, options, bracket);
    if (std::isnan(k)) continue;
    ++record.roots;
    if (chosen || rs[i] > 0.0) continue;  // the first root crossed from − to + is the single-compression one

    const StanceResult stance = simulate_stance(p, k, options.stance);
    if (stance.end == StanceEnd::step_budget) out_of_budget = true;
    if (stance.end != StanceEnd::lifted_off) continue;
    const Liftoff lo = liftoff_of(stance.state_end);
    const double error = symmetry_error(p, lo);
    if (!(error <= options.symmetry_tol)) continue;
    chosen = true;
    record.status = SlipStatus::ok;
    record.k_opt_n_per_m = k;
    record.stance_time_s = stance.t_end_s;
    record.r_min_m = stance.r_min_m;
    record.t_r_min_s = stance.t_r_min_s;
    record.y_mid_m = stance.state_vertical[1];
    record.vaulting = record.y_mid_m > p.l0_m * std::cos(p.theta0_rad);
    record.compressions = stance.compressions;
    record.liftoff = lo;
    record.symmetry_error = error;
  }
  if (!chosen && out_of_budget) record.status = SlipStatus::step_budget;
  return record;
}

}  // namespace seareq::slip
