#pragma once
// The parametric series-elastic actuator of paper Eq. 10 (docs/method.md §5), one per SEA joint (knee, ankle):
//
//     τs(s) = [ (2ξωn s + ωn²) τd(s) − (Ks s² + ρ Ks s) θl(s) ] / (s² + 2ξωn s + ωn²)
//
// τd is the torque the controller commands (N·m), θl the joint's relative (load) angle (rad), τs the spring
// torque the joint receives (N·m). The model is realised with two states and no derivative of θl:
// w = τs + Ks θl obeys
//     w'' + a1 w' + a0 w = b1 τd' + b0 τd + c1 θl' + c0 θl,
//     a1 = b1 = 2ξωn,  a0 = b0 = ωn²,  c1 = (a1 − ρ) Ks,  c0 = a0 Ks,
// whose observable canonical form is
//     x1' = −a1 x1 + x2 + b1 τd + c1 θl,   x2' = −a0 x1 + b0 τd + c0 θl,   τs = x1 − Ks θl.
// τd enters x1' directly (the b1 term): the commanded torque is an algebraic input at each derivative
// evaluation, so nothing is differentiated. τs responds to a step of τd with a jump of its slope, not of
// its value (relative degree 1), and to a step of θl with a jump of −Ks (relative degree 0).
//
// Hot path: the derivative, the output and the coefficients are constexpr header functions on plain structs,
// with no allocation and no checks; validate the parameters once (SeaParams::validate) before a study.

#include <complex>
#include <string_view>

namespace seareq::actuator {

// The four parameters of Eq. 10. Allowed: ωn > 0, ξ > 0, Ks ≥ 0, ρ ≥ 0, all finite.
struct SeaParams {
  double omega_n_rad_s;  // ωn, natural frequency of the torque loop (rad/s) — not the −3 dB bandwidth
  double xi;             // ξ, damping ratio (1)
  double ks_nm_per_rad;  // Ks, spring stiffness (N·m/rad); Ks = 0 decouples the load (τs = H τd)
  double rho_per_s;      // ρ = bm/Jm (Eq. 9), motor damping over motor inertia (1/s)

  // Throws seareq::InputError naming "<context>.<field>" (e.g. "sea.xi"), the value and what is allowed, for
  // the first parameter that is non-finite or outside the ranges above.
  void validate(std::string_view context = "sea") const;
};

// Coefficients of the realisation above, computed once per parameter set (see the header comment).
struct SeaCoefficients {
  double a1;  // 2ξωn (1/s)
  double a0;  // ωn² (1/s²)
  double b1;  // 2ξωn (1/s), τd' coefficient
  double b0;  // ωn² (1/s²), τd coefficient
  double c1;  // (2ξωn − ρ) Ks (N·m/(rad·s)), θl' coefficient
  double c0;  // ωn² Ks (N·m/(rad·s²)), θl coefficient
  double ks;  // Ks (N·m/rad), the direct feedthrough τs = x1 − Ks θl
};

// No checks: pass validated parameters.
constexpr SeaCoefficients sea_coefficients(const SeaParams& p) {
  const double a1 = 2.0 * p.xi * p.omega_n_rad_s;
  const double a0 = p.omega_n_rad_s * p.omega_n_rad_s;
  return {a1, a0, a1, a0, (a1 - p.rho_per_s) * p.ks_nm_per_rad, a0 * p.ks_nm_per_rad, p.ks_nm_per_rad};
}

// State of one SEA: x1 = w = τs + Ks θl (N·m), x2 (N·m/s). Its time derivative has the same type.
struct SeaState {
  double x1;
  double x2;
};
inline constexpr int kSeaStateSize = 2;  // states per SEA joint

// docs/method.md §5 [choice] sea_initial.
enum class SeaInitial {
  // The equilibrium for the touchdown inputs held constant: x1 = τd0 + Ks θl0, x2 = ρ Ks θl0, so τs(0) = τd0
  // and τs stays equal to τd while τd and θl stay constant. The default.
  steady,
  // At rest with no command: the equilibrium for τd ≡ 0 and θl ≡ θl0, x1 = Ks θl0, x2 = ρ Ks θl0, so
  // τs(0) = 0. With θl0 = 0 this is the zero state, from which a step of τd gives the textbook step response.
  unloaded,
};

constexpr SeaState sea_initial_state(const SeaCoefficients& c, SeaInitial initial, double tau_d0_nm,
                                     double theta_l0_rad) {
  const double spring_nm = c.ks * theta_l0_rad;
  // ρ Ks θl0 = (a1 Ks − c1) θl0, written from the coefficients so no parameter is carried twice.
  const double x2 = (c.a1 * c.ks - c.c1) * theta_l0_rad;
  return {(initial == SeaInitial::steady ? tau_d0_nm : 0.0) + spring_nm, x2};
}

// d/dt of the state for the commanded torque τd (N·m) and the load angle θl (rad) at this instant.
constexpr SeaState sea_derivative(const SeaCoefficients& c, const SeaState& x, double tau_d_nm,
                                  double theta_l_rad) {
  return {-c.a1 * x.x1 + x.x2 + c.b1 * tau_d_nm + c.c1 * theta_l_rad,
          -c.a0 * x.x1 + c.b0 * tau_d_nm + c.c0 * theta_l_rad};
}

// The spring torque τs = x1 − Ks θl (N·m) delivered to the joint.
constexpr double sea_output_torque(const SeaCoefficients& c, const SeaState& x, double theta_l_rad) {
  return x.x1 - c.ks * theta_l_rad;
}

// Frequency responses of Eq. 10 at s = jω (ω in rad/s, ω ≥ 0), for tests and reports:
// τd → τs: (2ξωn s + ωn²)/(s² + 2ξωn s + ωn²)          (dimensionless; 1 at ω = 0)
// θl → τs: −Ks (s² + ρ s)/(s² + 2ξωn s + ωn²)          (N·m/rad; 0 at ω = 0, → −Ks as ω → ∞)
std::complex<double> sea_torque_response(const SeaParams& p, double omega_rad_s);
std::complex<double> sea_load_response(const SeaParams& p, double omega_rad_s);

// Ω(ξ) such that the −3 dB bandwidth of the τd → τs path is Ω·ωn: |H(jΩωn)|² = 1/2 is the quadratic
// u² − 2(1 + 2ξ²) u − 1 = 0 in u = (ω/ωn)², whose positive root gives Ω² = (1 + 2ξ²) + sqrt((1 + 2ξ²)² + 1).
// |H| ≥ 1/√2 below Ω·ωn and < 1/√2 above, for every ξ > 0 (one crossing). Ω = 1.651, 1.986, 2.482 at
// ξ = 0.3, 0.65, 1.0. ωn of Eq. 10 is therefore not the bandwidth a datasheet quotes.
double torque_bandwidth_ratio(double xi);
// The −3 dB torque bandwidth Ω(ξ)·ωn/(2π) in Hz.
double torque_bandwidth_hz(const SeaParams& p);

}  // namespace seareq::actuator
