#include "seareq/leg/posture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "seareq/core/error.hpp"

namespace seareq::leg {

namespace {

// The two sides of the pantograph's triangle: A = L1 + L3 (foot and thigh, parallel), B = L2 (shin).
struct Sides {
  double a;
  double b;
};

Sides pantograph_sides(const ChainModel<3>& model) {
  return {model.length_m[0] + model.length_m[2], model.length_m[1]};
}

}  // namespace

Reach Pantograph::reach(const ChainModel<3>& model) const {
  const auto [a, b] = pantograph_sides(model);
  return {std::sqrt(a * a + b * b - 2.0 * a * b * std::cos(min_fold_rad)), a + b};
}

std::optional<Vec<3>> Pantograph::inverse_kinematics(const ChainModel<3>& model, const Eigen::Vector2d& hip) const {
  const Reach limits = reach(model);
  const double r = hip.norm();
  // Written so that a NaN hip fails too.
  if (!(r >= limits.r_min_m && r < limits.r_max_m)) return std::nullopt;

  const auto [a, b] = pantograph_sides(model);
  const double beta = std::atan2(hip.y(), hip.x());
  // Law of cosines for the angle at the paw; clamp the rounding at r = r_min.
  const double cos_alpha = std::clamp((a * a + r * r - b * b) / (2.0 * a * r), -1.0, 1.0);
  const double side = knee == KneeBranch::forward ? 1.0 : -1.0;
  const double alpha = side * std::acos(cos_alpha);
  // The shin's direction relative to β, from p_hip − A u(φ1) in the (along, across) frame of the leg line.
  const double shin = std::atan2(-a * std::sin(alpha), r - a * std::cos(alpha));
  return Vec<3>(beta + alpha, beta + shin, beta + alpha);
}

namespace {

// The hip of the coupled leg with the foot along +x at knee angle θ (CoupledAnkle's q(θ)).
Eigen::Vector2d coupled_hip(const ChainModel<3>& model, double ratio, double theta) {
  const double a2 = -ratio * theta, a3 = (1.0 - ratio) * theta;
  return {model.length_m[0] + model.length_m[1] * std::cos(a2) + model.length_m[2] * std::cos(a3),
          model.length_m[1] * std::sin(a2) + model.length_m[2] * std::sin(a3)};
}

// θ_end ≥ 0: the fold limit, or the first minimum of r(θ) before it.
double coupled_theta_end(const CoupledAnkle& rule, const ChainModel<3>& model) {
  const double ratio = rule.ankle_knee_ratio;
  const double theta_fold = (std::numbers::pi - rule.min_fold_rad) / std::max(1.0, std::abs(ratio));
  const auto r = [&](double theta) { return coupled_hip(model, ratio, theta).norm(); };
  constexpr int kSamples = 128;
  double previous = r(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const double theta = theta_fold * k / kSamples;
    const double current = r(theta);
    if (current >= previous) {  // r turned between samples k − 2 and k
      const double lo = theta_fold * std::max(0, k - 2) / kSamples;
      return boost::math::tools::brent_find_minima(r, lo, theta, std::numeric_limits<double>::digits / 2).first;
    }
    previous = current;
  }
  return theta_fold;
}

}  // namespace

Reach CoupledAnkle::reach(const ChainModel<3>& model) const {
  const double theta_end = coupled_theta_end(*this, model);
  return {coupled_hip(model, ankle_knee_ratio, theta_end).norm(), model.length_m.sum()};
}

std::optional<Vec<3>> CoupledAnkle::inverse_kinematics(const ChainModel<3>& model, const Eigen::Vector2d& hip) const {
  const double theta_end = coupled_theta_end(*this, model);
  const double r_min = coupled_hip(model, ankle_knee_ratio, theta_end).norm();
  const double r = hip.norm();
  if (!(r >= r_min && r < model.length_m.sum())) return std::nullopt;
  double theta = theta_end;
  if (r > r_min) {
    // r(θ)² − r² falls from > 0 at θ = 0 to ≤ 0 at θ_end.
    const auto f = [&](double t) { return coupled_hip(model, ankle_knee_ratio, t).squaredNorm() - r * r; };
    std::uintmax_t iterations = 200;
    const auto bracket = boost::math::tools::toms748_solve(f, 0.0, theta_end, f(0.0), f(theta_end),
                                                           boost::math::tools::eps_tolerance<double>(), iterations);
    theta = 0.5 * (bracket.first + bracket.second);
  }
  if (knee == KneeBranch::backward) theta = -theta;
  const Eigen::Vector2d q = coupled_hip(model, ankle_knee_ratio, theta);
  const double beta = std::atan2(hip.y(), hip.x());
  const double psi = beta - std::atan2(q.y(), q.x());
  return Vec<3>(psi, psi - ankle_knee_ratio * theta, psi + (1.0 - ankle_knee_ratio) * theta);
}

CoupledAnkle make_coupled_ankle(KneeBranch knee, double min_fold_rad, double ankle_knee_ratio) {
  const Pantograph checked = make_pantograph(knee, min_fold_rad);
  if (!(std::isfinite(ankle_knee_ratio) && std::abs(ankle_knee_ratio) <= 2.0))
    throw InputError("ankle_knee_ratio", format_number(ankle_knee_ratio), "a number in [-2, 2]");
  return {checked.knee, checked.min_fold_rad, ankle_knee_ratio};
}

Pantograph make_pantograph(KneeBranch knee, double min_fold_rad) {
  if (!(std::isfinite(min_fold_rad) && min_fold_rad > 0.0 && min_fold_rad < std::numbers::pi)) {
    throw InputError("min_fold_deg", format_number(rad_to_deg(min_fold_rad)), "a number in (0, 180)");
  }
  return {knee, min_fold_rad};
}

}  // namespace seareq::leg
