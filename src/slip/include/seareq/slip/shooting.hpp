#pragma once
// Shooting K (McMahon & Cheng 1990; docs/method.md §3): the leg stiffness that makes a SLIP stance symmetric
// (θ_lo = −θ0, u_lo = u, v_lo = −v). The stance is symmetric exactly when the CoM's vertical velocity is zero
// when the leg passes vertical, so the residual is R(k) = ẏ at x = 0 (−∞ if the leg collapses first, +∞ if
// the CoM bounces back before the leg is vertical). R is scanned on a logarithmic grid of the dimensionless
// stiffness k l0 / (m g) and the first sign change from − to + is refined with TOMS 748.

#include <string_view>

#include "seareq/slip/stance.hpp"

namespace seareq::slip {

struct ShootingOptions {
  double k_dimless_min = 1.0;     // scan range of k l0 / (m g)
  double k_dimless_max = 2000.0;
  int scan_points = 64;           // logarithmically spaced, both ends included
  double k_rel_tol = 1e-10;       // relative width of the final bracket on k
  double symmetry_tol = 1e-6;     // a root is accepted only if lift-off mirrors touchdown to this (relative)
  StanceOptions stance{};
  bool operator==(const ShootingOptions&) const = default;  // every field: shoot_k's options compared
};

enum class SlipStatus {
  ok,
  no_symmetric_k,  // no stiffness in the scan range gives a symmetric stance
  step_budget,     // none found, and some stance of the search ran out of its step budget (StanceOptions)
};
std::string_view to_string(SlipStatus status);

// Lift-off state in the same conventions as the touchdown (angle from the vertical, positive behind).
struct Liftoff {
  double theta_rad = 0.0;
  double u_m_s = 0.0;
  double v_m_s = 0.0;
};

// Stage 2's result for one sample. The numbers after `roots` are meaningful only when status == ok.
struct SlipRecord {
  SlipStatus status = SlipStatus::no_symmetric_k;
  int roots = 0;                 // sign changes of R the scan saw that refine to a genuine root
  double k_opt_n_per_m = 0.0;
  double stance_time_s = 0.0;
  double r_min_m = 0.0;          // apex of compression (shortest leg) ...
  double t_r_min_s = 0.0;        // ... and when
  double y_mid_m = 0.0;          // CoM height when the leg is vertical
  bool vaulting = false;         // y_mid > l0 cos θ0: the CoM is higher at midstance than at touchdown
  int compressions = 0;          // 1 on the single-compression branch
  Liftoff liftoff{};
  double symmetry_error = 0.0;   // max relative mismatch of (θ, u, v) at lift-off against touchdown
};

// The residual R(k) = ẏ at the instant the leg is vertical (±∞ as described above).
double shooting_residual(const SlipParams& params, double k_n_per_m, const StanceOptions& options);

SlipRecord shoot_k(const SlipParams& params, const ShootingOptions& options = {});

// Relative mismatch of the lift-off state against the mirrored touchdown: angles against θ0, velocities
// against the touchdown speed |(u, v)|.
double symmetry_error(const SlipParams& params, const Liftoff& liftoff);

Liftoff liftoff_of(const SlipState& state_at_liftoff);

}  // namespace seareq::slip
