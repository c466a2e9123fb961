#include "seareq/leg/two_link.hpp"

#include <algorithm>
#include <cmath>

namespace seareq::leg {

Reach TwoLinkKnee::reach(const ChainModel<2>& model) const {
  const double a = model.length_m[0], b = model.length_m[1];
  return {std::sqrt(a * a + b * b - 2.0 * a * b * std::cos(min_fold_rad)), a + b};
}

std::optional<Vec<2>> TwoLinkKnee::inverse_kinematics(const ChainModel<2>& model, const Eigen::Vector2d& hip) const {
  const Reach limits = reach(model);
  const double r = hip.norm();
  if (!(r >= limits.r_min_m && r < limits.r_max_m)) return std::nullopt;  // a NaN hip fails too
  const double a = model.length_m[0], b = model.length_m[1];
  const double beta = std::atan2(hip.y(), hip.x());
  // Law of cosines at the paw; the clamp absorbs rounding at r = r_min.
  const double cos_alpha = std::clamp((a * a + r * r - b * b) / (2.0 * a * r), -1.0, 1.0);
  const double alpha = (knee == KneeBranch::forward ? -1.0 : 1.0) * std::acos(cos_alpha);
  // The thigh's direction relative to β, from p_hip − L1 u(φ1) in the (along, across) frame of the leg line.
  const double thigh = std::atan2(-a * std::sin(alpha), r - a * std::cos(alpha));
  return Vec<2>(beta + alpha, beta + thigh);
}

}  // namespace seareq::leg
