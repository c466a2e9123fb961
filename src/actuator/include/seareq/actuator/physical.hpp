#pragma once
// The physical SEA of Robinson (paper Eq. 4) and its link to the parametric SEA of Eq. 10 (sea.hpp):
//
//     Ts(s) = [ (Ka Kd s + Ka Kp) Td(s) − (Jm s² + bm s) Θl(s) ] / ( (Jm/Ks) s² + ((bm + Ks Kd Ka)/Ks) s + Kp Ka + 1 )
//
// Multiplied by Ks/Jm (Eq. 5), its numerator is exactly that of Eq. 10 with ωn² = Ks Kp Ka/Jm and
// 2ξωn = Ks Kd Ka/Jm; its denominator is s² + (2ξωn + ρ) s + ωn² (1 + 1/(Kp Ka)). Eq. 10 drops the two
// small terms under the paper's approximations Kp Ka + 1 ≈ Kp Ka and bm ≪ Ks Kd Ka, which give
//     ωn² = Ks Kp Ka / Jm   (Eq. 6),   ξ = Ks Kd Ka / (2 ωn Jm)   (Eq. 8),   ρ = bm / Jm   (Eq. 9).
// (Paper Eq. 5 writes "Ks b/Jm" for the θl term: it is Ks bm/Jm.)

#include <string>
#include <string_view>
#include <vector>

#include "seareq/actuator/sea.hpp"

namespace seareq::actuator {

struct PhysicalSea {
  double jm_kg_m2;        // Jm, motor inertia reflected to the joint (kg·m²), > 0
  double bm_nms_per_rad;  // bm, motor viscous damping (N·m·s/rad), ≥ 0
  double ks_nm_per_rad;   // Ks, spring stiffness (N·m/rad), > 0
  double kp;              // Kp, proportional gain of the torque loop, > 0 (the product Kp·Ka is dimensionless)
  double kd;              // Kd, derivative gain of the torque loop, > 0 (the product Kd·Ka is in s)
  double ka;              // Ka, amplifier (and motor torque) gain, > 0

  // Throws seareq::InputError naming "<context>.<field>" for a non-finite value or one outside the ranges above.
  void validate(std::string_view context = "physical_sea") const;
};

// Eqs. 6, 8, 9 (with the paper's approximations). Validates its argument (throws seareq::InputError).
SeaParams to_parametric(const PhysicalSea& physical);

// The inverse of to_parametric: Eq. 10 fixes only Ks, ρ = bm/Jm and the products Kp Ka, Kd Ka, so the motor
// inertia Jm and the amplifier gain Ka are the two free choices. Returns bm = ρ Jm, Kp = ωn² Jm/(Ks Ka),
// Kd = 2ξωn Jm/(Ks Ka). Note what that implies for the approximations: Kp Ka = ωn² Jm/Ks, so Eq. 6 holds
// only for a motor inertia Jm ≫ Ks/ωn², and Ks Kd Ka/bm = 2ξωn/ρ, so Eq. 8 holds only for ρ ≪ 2ξωn, whatever
// Jm and Ka (e.g. ωn = 2π·10 rad/s, ξ = 0.3, ρ = 10 s⁻¹ gives 3.8). Throws seareq::InputError for invalid
// parameters, Ks = 0 (no finite gains give it), Jm ≤ 0 or Ka ≤ 0.
PhysicalSea to_physical(const SeaParams& params, double jm_kg_m2, double ka);

// The default for approximation_warnings: "≫" is taken as a ratio of at least 10.
inline constexpr double kDefaultApproximationRatio = 10.0;

// One line per approximation of Eqs. 6–8 that does not hold, empty when both do:
// Kp Ka ≫ 1 fails when Kp Ka < min_ratio; bm ≪ Ks Kd Ka fails when Ks Kd Ka < min_ratio · bm. Each line gives
// the ratio, the threshold and the error it makes in ωn (Eq. 6) or in the damping 2ξωn (Eq. 8).
std::vector<std::string> approximation_warnings(const PhysicalSea& physical,
                                                double min_ratio = kDefaultApproximationRatio);

}  // namespace seareq::actuator
