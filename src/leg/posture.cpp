#include "seareq/leg/posture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

Pantograph make_pantograph(KneeBranch knee, double min_fold_rad) {
  if (!(std::isfinite(min_fold_rad) && min_fold_rad > 0.0 && min_fold_rad < std::numbers::pi)) {
    throw InputError("min_fold_deg", format_number(rad_to_deg(min_fold_rad)), "a number in (0, 180)");
  }
  return {knee, min_fold_rad};
}

}  // namespace seareq::leg
