#pragma once
// The planar serial chain of docs/method.md §4: N rigid links pinned at the paw (the origin), numbered from the
// ground up (for the paper's leg: foot = link 1, shin = 2, thigh = 3), with a point-mass body at the top of
// the last link (the shoulder/hip). Coordinates are ABSOLUTE link angles φ_i from the +x axis (rad), with
// u(φ) = (cos φ, sin φ) and its left normal u⊥(φ) = (−sin φ, cos φ); y points up, gravity is −g ŷ.
//
//   p_1 = L_1 u(φ_1) (ankle),  p_k = p_{k−1} + L_k u(φ_k),  p_hip = p_N = Σ_i L_i u(φ_i).
//
// Link k's centre of mass sits at p_{k−1} + c_k u(φ_k) + e_k u⊥(φ_k): c_k along the link from its lower joint,
// e_k across it (to the left of the lower→upper direction), both fixed in the link's frame. Writing every COM
// as Σ_i (a_ki u(φ_i) + b_ki u⊥(φ_i)) with a_ki = L_i (i < k), c_k (i = k), 0 (i > k) and b_ki = e_k (i = k),
// 0 otherwise (the body: a_body,i = L_i, b = 0), Lagrange's equations (tests/leg/chain_test.cpp checks them
// against the chain's energy and tests/mujoco/ against MuJoCo) give M(φ) φ̈ + h(φ, φ̇) + G(φ) = Q with the
// couplings (kg·m²)
//
//   A_ij = Σ_k m_k (a_ki a_kj + b_ki b_kj)  (symmetric),   B_ij = Σ_k m_k (a_ki b_kj − b_ki a_kj)  (antisymmetric)
//
// (sums over the links and the body) and, with Δ_ij = φ_i − φ_j,
//
//   M_ij = A_ij cos Δ_ij + B_ij sin Δ_ij + δ_ij I_i,   h_i = Σ_j (A_ij sin Δ_ij − B_ij cos Δ_ij) φ̇_j²,
//   G_i  = g (Σ_k m_k a_ki) cos φ_i − g (Σ_k m_k b_ki) sin φ_i,
//
// I_i the link's rotational inertia about its own COM and the plane's normal (the rotation rate of link i is
// φ̇_i because the angles are absolute). For COMs on the segment line (e = 0) B and the sine terms vanish and
// this is the chain of the paper. Q are the generalised forces conjugate to φ (see
// generalized_forces_from_joint_torques).
//
// Shape (STYLE.md): ChainModel is immutable and shareable between threads; compute_chain_terms is the hot
// inner-loop kernel (fixed-size Eigen types, no heap allocation, one sin/cos per angle, no virtual calls).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <type_traits>

namespace seareq::leg {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

// Where each link's mass sits (docs/method.md §4 [choice] `mass_model`).
enum class MassModel {
  // Link mass as a point at the link's upper end: COM offset L, inertia about the COM 0. This is the
  // convention of the paper's Table 2 (I_zz = m L² about the lower joint). The default.
  distal_point,
  // Uniform slender rod: COM offset L/2, inertia about the COM m L²/12.
  uniform_rod,
};

// One rigid link of the chain.
struct Link {
  double length_m;           // L > 0, lower joint to upper joint
  double mass_kg;            // m > 0
  double com_offset_m;       // c ∈ [−L, 2L], the COM from the lower joint along the link (toward the upper one)
  double inertia_com_kg_m2;  // I ≥ 0, about the COM and the plane's normal
  double com_lateral_m = 0;  // e ∈ [−L, L], the COM across the link: + is to the left of lower→upper
};

// A link of the given length and mass under a mass model. Throws seareq::InputError for a length or mass
// that is not finite and positive.
Link make_link(double length_m, double mass_kg, MassModel mass_model);

// The immutable chain model: the links, the body, gravity and the coefficients precomputed from them.
// Build it with make_chain (which validates), never by hand.
template <int N>
struct ChainModel {
  static_assert(N >= 1, "a chain needs at least one link");

  std::array<Link, N> links;  // from the ground up
  double body_mass_kg;        // point mass at the top of link N
  double gravity_m_s2;        // g ≥ 0, acting along −y

  // Precomputed by make_chain (see the header comment for the formulas).
  Vec<N> length_m;                           // L_i, m
  Vec<N> inertia_kg_m2;                      // I_i about each link's COM, kg·m²
  Eigen::Matrix<double, N, N> coupling;      // A_ij, kg·m² (symmetric)
  Eigen::Matrix<double, N, N> coupling_sin;  // B_ij, kg·m² (antisymmetric; zero for COMs on the segments)
  Vec<N> gravity_coefficient;                // g Σ_k m_k a_ki, N·m
  Vec<N> gravity_coefficient_sin;            // −g Σ_k m_k b_ki, N·m: G_i = (this one) sin φ_i + (above) cos φ_i
  double total_mass_kg;                      // Σ m_k + m_body
};

namespace detail {
// Throw seareq::InputError naming the offending key ("links[i].<field>", "body_mass_kg", "gravity_m_s2").
void validate_link(const Link& link, int index);
void validate_body(double body_mass_kg, double gravity_m_s2);
}  // namespace detail

// Builds and validates a chain. Throws seareq::InputError if a length, a mass or the body mass is not finite
// and positive, a COM lies farther than one link length from its segment (c outside [−L, 2L] or |e| > L: a
// plausibility bound that catches unit slips), an inertia is negative or not finite, or gravity is negative or
// not finite.
template <int N>
ChainModel<N> make_chain(const std::array<Link, N>& links, double body_mass_kg, double gravity_m_s2) {
  for (int k = 0; k < N; ++k) detail::validate_link(links[k], k);
  detail::validate_body(body_mass_kg, gravity_m_s2);

  ChainModel<N> model{};
  model.links = links;
  model.body_mass_kg = body_mass_kg;
  model.gravity_m_s2 = gravity_m_s2;
  model.coupling.setZero();
  model.coupling_sin.setZero();
  model.gravity_coefficient.setZero();
  model.gravity_coefficient_sin.setZero();
  model.total_mass_kg = body_mass_kg;
  for (int i = 0; i < N; ++i) {
    model.length_m[i] = links[i].length_m;
    model.inertia_kg_m2[i] = links[i].inertia_com_kg_m2;
  }
  // a_ki (along) and b_ki (across) for the links and the body (k = N), see the header comment.
  const auto along = [&](int k, int i) {
    if (k == N) return links[i].length_m;  // the body
    return i < k ? links[i].length_m : (i == k ? links[k].com_offset_m : 0.0);
  };
  const auto across = [&](int k, int i) { return k < N && i == k ? links[k].com_lateral_m : 0.0; };
  for (int k = 0; k <= N; ++k) {
    const double m = k == N ? body_mass_kg : links[k].mass_kg;
    if (k < N) model.total_mass_kg += m;
    for (int i = 0; i < N; ++i) {
      model.gravity_coefficient[i] += m * along(k, i);
      model.gravity_coefficient_sin[i] -= m * across(k, i);
      for (int j = 0; j < N; ++j) {
        model.coupling(i, j) += m * along(k, i) * along(k, j) + m * across(k, i) * across(k, j);
        model.coupling_sin(i, j) += m * along(k, i) * across(k, j) - m * across(k, i) * along(k, j);
      }
    }
  }
  model.gravity_coefficient *= gravity_m_s2;
  model.gravity_coefficient_sin *= gravity_m_s2;
  return model;
}

// The paper's leg (Table 2): foot, shin, thigh, each 0.25 m and 0.5 kg, body 3.0 kg.
ChainModel<3> paper_leg(MassModel mass_model = MassModel::distal_point, double gravity_m_s2 = 9.81);

// Everything the controller and the simulator need at one state, computed in one pass.
template <int N>
struct ChainTerms {
  Eigen::Matrix<double, N, N> mass;          // M(φ), kg·m², symmetric positive definite
  Vec<N> velocity;                           // h(φ, φ̇), N·m: Coriolis/centripetal terms
  Vec<N> gravity;                            // G(φ), N·m
  Eigen::Vector2d hip_position;              // p_hip, m (paw at the origin)
  Eigen::Vector2d hip_velocity;              // ṗ_hip = J φ̇, m/s
  Eigen::Matrix<double, 2, N> hip_jacobian;  // J = ∂p_hip/∂φ, m/rad; column i = L_i (−sin φ_i, cos φ_i)
  Eigen::Vector2d hip_jdot_phidot;           // J̇ φ̇ = −Σ_i L_i φ̇_i² u(φ_i), m/s²
};

// Computes M, h, G and the hip kinematics at (φ, φ̇) into out. No allocation; N sin/cos pairs. N is deduced
// from the model alone (type_identity_t), so φ and φ̇ may be Eigen expressions.
template <int N>
void compute_chain_terms(const ChainModel<N>& model, const std::type_identity_t<Vec<N>>& phi,
                         const std::type_identity_t<Vec<N>>& phidot, ChainTerms<N>& out) {
  Vec<N> c;
  Vec<N> s;
  for (int i = 0; i < N; ++i) {
    c[i] = std::cos(phi[i]);
    s[i] = std::sin(phi[i]);
  }
  const Vec<N> rate2 = phidot.cwiseProduct(phidot);
  out.velocity.setZero();
  out.hip_position.setZero();
  out.hip_jdot_phidot.setZero();
  for (int i = 0; i < N; ++i) {
    const double length = model.length_m[i];
    out.hip_position += length * Eigen::Vector2d(c[i], s[i]);
    out.hip_jacobian.col(i) = length * Eigen::Vector2d(-s[i], c[i]);
    out.hip_jdot_phidot -= length * rate2[i] * Eigen::Vector2d(c[i], s[i]);
    out.gravity[i] = model.gravity_coefficient[i] * c[i] + model.gravity_coefficient_sin[i] * s[i];
    out.mass(i, i) = model.coupling(i, i) + model.inertia_kg_m2[i];
    // cos and sin of φ_i − φ_j from the angle-difference identities: no further trig.
    for (int j = 0; j < i; ++j) {
      const double cos_ij = c[i] * c[j] + s[i] * s[j];
      const double sin_ij = s[i] * c[j] - c[i] * s[j];
      const double coupling = model.coupling(i, j);
      const double coupling_sin = model.coupling_sin(i, j);
      out.mass(i, j) = coupling * cos_ij + coupling_sin * sin_ij;
      out.mass(j, i) = out.mass(i, j);
      // h_i gains (A_ij sin Δ_ij − B_ij cos Δ_ij) φ̇_j², h_j the same with Δ_ji = −Δ_ij and B_ji = −B_ij.
      const double centripetal = coupling * sin_ij - coupling_sin * cos_ij;
      out.velocity[i] += centripetal * rate2[j];
      out.velocity[j] -= centripetal * rate2[i];
    }
  }
  out.hip_velocity = out.hip_jacobian * phidot;
}

// p_hip = Σ_i L_i u(φ_i), m.
template <int N>
Eigen::Vector2d hip_position(const ChainModel<N>& model, const std::type_identity_t<Vec<N>>& phi) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < N; ++i) p += model.length_m[i] * Eigen::Vector2d(std::cos(phi[i]), std::sin(phi[i]));
  return p;
}

// The hip's height Σ_i L_i sin φ_i, m: p_hip's y alone, with half the trigonometry.
template <int N>
double hip_height(const ChainModel<N>& model, const std::type_identity_t<Vec<N>>& phi) {
  double y = 0.0;
  for (int i = 0; i < N; ++i) y += model.length_m[i] * std::sin(phi[i]);
  return y;
}

// The joint positions from the ground up, m: [0] the paw (origin), [k] the top of link k (for the paper's
// leg: [1] ankle, [2] knee, [3] hip).
template <int N>
std::array<Eigen::Vector2d, N + 1> joint_positions(const ChainModel<N>& model,
                                                   const std::type_identity_t<Vec<N>>& phi) {
  std::array<Eigen::Vector2d, N + 1> points;
  points[0] = Eigen::Vector2d::Zero();
  for (int i = 0; i < N; ++i) {
    points[i + 1] = points[i] + model.length_m[i] * Eigen::Vector2d(std::cos(phi[i]), std::sin(phi[i]));
  }
  return points;
}

// Actuation (docs/method.md §4): the paw is a passive pivot; joint j (0-based) sits at the top of link j+1, between
// link j+1 and link j+2, and the last joint is between link N and the body, whose orientation is held
// constant. A joint torque τ_j > 0 turns the upper member counter-clockwise relative to the lower one. For the
// paper's leg the joint torques are ordered (τ_ankle, τ_knee, τ_hip).
//
// Generalised forces conjugate to the absolute angles: Q_i = τ_{i−1} − τ_i with τ_{−1} = 0, i.e.
// Q = (−τa, τa − τk, τk − τh) for the paper's leg.
template <int N>
Vec<N> generalized_forces_from_joint_torques(const Vec<N>& joint_torque_nm) {
  Vec<N> q;
  for (int i = 0; i < N; ++i) q[i] = (i > 0 ? joint_torque_nm[i - 1] : 0.0) - joint_torque_nm[i];
  return q;
}

// The inverse of generalized_forces_from_joint_torques: τ_i = −Σ_{k ≤ i} Q_k, N·m. Because the chain is fully
// actuated (N joint torques for N angles), every Q has exactly one set of joint torques.
template <int N>
Vec<N> joint_torques_from_generalized_forces(const Vec<N>& generalized_force) {
  Vec<N> tau;
  double sum = 0.0;
  for (int i = 0; i < N; ++i) {
    sum += generalized_force[i];
    tau[i] = -sum;
  }
  return tau;
}

// Relative joint rates, rad/s, in the order of the joint torques: ω_j = φ̇_{j+1} − φ̇_j (upper member minus
// lower), with the body's rate 0 for the last joint (so ω_hip = −φ̇_N). Joint power is τ_j ω_j, W, and
// Σ_j τ_j ω_j = Qᵀ φ̇.
template <int N>
Vec<N> relative_joint_rates(const Vec<N>& phidot) {
  Vec<N> omega;
  for (int j = 0; j < N; ++j) omega[j] = (j + 1 < N ? phidot[j + 1] : 0.0) - phidot[j];
  return omega;
}

}  // namespace seareq::leg
