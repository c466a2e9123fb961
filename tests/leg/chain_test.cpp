#include "seareq/leg/chain.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "seareq/core/error.hpp"

namespace seareq::leg {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kCbrtEps = std::cbrt(kEps);  // the central-difference step of Crocoddyl's tests, ε^(1/3)

// How the links of a random chain carry their mass: general puts the COM anywhere along the segment,
// off_line anywhere in the plausibility box around it (off the segment line, beyond its ends).
enum class LinkKind { distal_point, uniform_rod, general, off_line };

std::string describe(std::uint64_t seed, LinkKind kind, int n) {
  const char* names[] = {"distal_point", "uniform_rod", "general", "off_line"};
  return "seed=" + std::to_string(seed) + " kind=" + names[static_cast<int>(kind)] + " links=" + std::to_string(n);
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

template <int N>
Vec<N> uniform_vec(std::mt19937_64& rng, double lo, double hi) {
  Vec<N> v;
  for (int i = 0; i < N; ++i) v[i] = uniform(rng, lo, hi);
  return v;
}

template <int N>
std::array<Link, N> random_links(std::mt19937_64& rng, LinkKind kind) {
  std::array<Link, N> links;
  for (auto& link : links) {
    const double length = uniform(rng, 0.1, 0.5);
    const double mass = uniform(rng, 0.1, 2.0);
    switch (kind) {
      case LinkKind::distal_point:
        link = make_link(length, mass, MassModel::distal_point);
        break;
      case LinkKind::uniform_rod:
        link = make_link(length, mass, MassModel::uniform_rod);
        break;
      case LinkKind::general:
        link = {length, mass, uniform(rng, 0.0, length), uniform(rng, 0.0, mass * length * length / 3.0), 0.0};
        break;
      case LinkKind::off_line:
        link = {length, mass, uniform(rng, -length, 2.0 * length), uniform(rng, 0.0, mass * length * length / 3.0),
                uniform(rng, -length, length)};
        break;
    }
  }
  return links;
}

// The oracle: kinetic and potential energy of the chain, computed directly from the links' positions and
// velocities (accumulated joint by joint; the COM is the lower joint plus the link-frame offset (c, e) rotated
// by φ_k), without the coupling matrices of the model.
template <int N>
struct Energy {
  std::array<Link, N> links;
  double body_mass_kg;
  double gravity_m_s2;

  double kinetic(const Vec<N>& phi, const Vec<N>& phidot) const {
    Eigen::Vector2d joint_velocity = Eigen::Vector2d::Zero();
    double t = 0.0;
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector2d du(-std::sin(phi[k]), std::cos(phi[k]));
      const Eigen::Vector2d offset_velocity = phidot[k] * Eigen::Rotation2Dd(phi[k]).toRotationMatrix() *
                                              Eigen::Vector2d(-links[k].com_lateral_m, links[k].com_offset_m);
      const Eigen::Vector2d com_velocity = joint_velocity + offset_velocity;
      t += 0.5 * links[k].mass_kg * com_velocity.squaredNorm() +
           0.5 * links[k].inertia_com_kg_m2 * phidot[k] * phidot[k];
      joint_velocity += links[k].length_m * phidot[k] * du;
    }
    return t + 0.5 * body_mass_kg * joint_velocity.squaredNorm();
  }

  double potential(const Vec<N>& phi) const {
    double joint_height = 0.0;
    double v = 0.0;
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector2d offset =
          Eigen::Rotation2Dd(phi[k]).toRotationMatrix() * Eigen::Vector2d(links[k].com_offset_m, links[k].com_lateral_m);
      v += links[k].mass_kg * gravity_m_s2 * (joint_height + offset.y());
      joint_height += links[k].length_m * std::sin(phi[k]);
    }
    return v + body_mass_kg * gravity_m_s2 * joint_height;
  }

  // T is exactly quadratic in φ̇, so central differences in φ̇ are exact for any step: use a large one.
  static constexpr double kRateStep = 0.5;

  Eigen::Matrix<double, N, N> mass_fd(const Vec<N>& phi, const Vec<N>& phidot) const {
    Eigen::Matrix<double, N, N> m;
    const double h = kRateStep;
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) {
        const Vec<N> ei = h * Vec<N>::Unit(i);
        const Vec<N> ej = h * Vec<N>::Unit(j);
        m(i, j) = (kinetic(phi, phidot + ei + ej) - kinetic(phi, phidot + ei - ej) - kinetic(phi, phidot - ei + ej) +
                   kinetic(phi, phidot - ei - ej)) /
                  (4.0 * h * h);
      }
    }
    return m;
  }

  Vec<N> momentum_fd(const Vec<N>& phi, const Vec<N>& phidot) const {  // ∂T/∂φ̇
    Vec<N> p;
    for (int i = 0; i < N; ++i) {
      const Vec<N> e = kRateStep * Vec<N>::Unit(i);
      p[i] = (kinetic(phi, phidot + e) - kinetic(phi, phidot - e)) / (2.0 * kRateStep);
    }
    return p;
  }

  Vec<N> kinetic_gradient_fd(const Vec<N>& phi, const Vec<N>& phidot) const {  // ∂T/∂φ
    Vec<N> g;
    for (int i = 0; i < N; ++i) {
      const Vec<N> e = kCbrtEps * Vec<N>::Unit(i);
      g[i] = (kinetic(phi + e, phidot) - kinetic(phi - e, phidot)) / (2.0 * kCbrtEps);
    }
    return g;
  }

  Vec<N> gravity_fd(const Vec<N>& phi) const {  // ∂V/∂φ
    Vec<N> g;
    for (int i = 0; i < N; ++i) {
      const Vec<N> e = kCbrtEps * Vec<N>::Unit(i);
      g[i] = (potential(phi + e) - potential(phi - e)) / (2.0 * kCbrtEps);
    }
    return g;
  }

  // h = d/dt(∂T/∂φ̇) − ∂T/∂φ − M φ̈ along φ(t) = φ + φ̇ t + φ̈ t²/2, the time derivative by central differences.
  Vec<N> velocity_fd(const Vec<N>& phi, const Vec<N>& phidot, const Vec<N>& phiddot) const {
    const double dt = kCbrtEps;
    const auto momentum_at = [&](double t) {
      return momentum_fd(phi + phidot * t + 0.5 * phiddot * t * t, phidot + phiddot * t);
    };
    const Vec<N> dpdt = (momentum_at(dt) - momentum_at(-dt)) / (2.0 * dt);
    return dpdt - kinetic_gradient_fd(phi, phidot) - mass_fd(phi, phidot) * phiddot;
  }
};

// |a − b| relative to the size of b (at least 1).
template <class A, class B>
double scaled_error(const A& a, const B& b) {
  return (a - b).template lpNorm<Eigen::Infinity>() / std::max(1.0, b.template lpNorm<Eigen::Infinity>());
}

template <int N>
void check_dynamics_against_energy(LinkKind kind, int cases) {
  for (int c = 0; c < cases; ++c) {
    const std::uint64_t seed = 0x5ea2e9u + 1000u * N + 100u * static_cast<unsigned>(kind) + static_cast<unsigned>(c);
    SCOPED_TRACE(describe(seed, kind, N));
    std::mt19937_64 rng(seed);
    const auto links = random_links<N>(rng, kind);
    const double body = uniform(rng, 0.5, 5.0);
    const ChainModel<N> model = make_chain<N>(links, body, 9.81);
    const Energy<N> energy{links, body, 9.81};

    const Vec<N> phi = uniform_vec<N>(rng, -std::numbers::pi, std::numbers::pi);
    const Vec<N> phidot = uniform_vec<N>(rng, -5.0, 5.0);
    const Vec<N> phiddot = uniform_vec<N>(rng, -20.0, 20.0);
    ChainTerms<N> terms;
    compute_chain_terms(model, phi, phidot, terms);

    EXPECT_LT(scaled_error(terms.mass, energy.mass_fd(phi, phidot)), 1e-12);
    EXPECT_LT(scaled_error(terms.gravity, energy.gravity_fd(phi)), 1e-8);
    EXPECT_LT(scaled_error(terms.velocity, energy.velocity_fd(phi, phidot, phiddot)), 1e-6);
    EXPECT_NEAR((terms.mass - terms.mass.transpose()).norm(), 0.0, 1e-15);
    const Eigen::LLT<Eigen::Matrix<double, N, N>> cholesky(terms.mass);
    EXPECT_EQ(cholesky.info(), Eigen::Success);  // positive definite
    // The kinetic energy from M agrees with the oracle's.
    EXPECT_NEAR(0.5 * phidot.dot(terms.mass * phidot), energy.kinetic(phi, phidot),
                1e-12 * std::max(1.0, energy.kinetic(phi, phidot)));
  }
}

template <int N>
void check_hip_kinematics(int cases) {
  for (int c = 0; c < cases; ++c) {
    const std::uint64_t seed = 0xf1c0u + 1000u * N + static_cast<unsigned>(c);
    SCOPED_TRACE(describe(seed, LinkKind::general, N));
    std::mt19937_64 rng(seed);
    const ChainModel<N> model = make_chain<N>(random_links<N>(rng, LinkKind::general), 2.0, 9.81);
    const Vec<N> phi = uniform_vec<N>(rng, -std::numbers::pi, std::numbers::pi);
    const Vec<N> phidot = uniform_vec<N>(rng, -5.0, 5.0);
    ChainTerms<N> terms;
    compute_chain_terms(model, phi, phidot, terms);

    EXPECT_LT(scaled_error(terms.hip_position, hip_position(model, phi)), 1e-15);
    const auto joints = joint_positions(model, phi);
    EXPECT_EQ(joints[0], Eigen::Vector2d::Zero());
    EXPECT_LT(scaled_error(joints[N], terms.hip_position), 1e-15);
    for (int k = 0; k < N; ++k) EXPECT_NEAR((joints[k + 1] - joints[k]).norm(), model.length_m[k], 1e-15);

    Eigen::Matrix<double, 2, N> jacobian_fd;
    for (int i = 0; i < N; ++i) {
      const Vec<N> e = kCbrtEps * Vec<N>::Unit(i);
      jacobian_fd.col(i) = (hip_position(model, phi + e) - hip_position(model, phi - e)) / (2.0 * kCbrtEps);
    }
    EXPECT_LT(scaled_error(terms.hip_jacobian, jacobian_fd), 1e-9);
    EXPECT_LT(scaled_error(terms.hip_velocity, terms.hip_jacobian * phidot), 1e-15);
    // J̇φ̇ = d²/dt² p_hip(φ + φ̇ t) at t = 0; a second difference wants the step ε^(1/4).
    const double dt = std::sqrt(std::sqrt(kEps));
    const Eigen::Vector2d accel_fd = (hip_position(model, Vec<N>(phi + phidot * dt)) - 2.0 * hip_position(model, phi) +
                                      hip_position(model, Vec<N>(phi - phidot * dt))) /
                                     (dt * dt);
    EXPECT_LT(scaled_error(terms.hip_jdot_phidot, accel_fd), 1e-6);
  }
}

TEST(ChainTest, PaperLegMassMatrixMatchesTable2) {
  const ChainModel<3> leg = paper_leg();
  std::mt19937_64 rng(42);
  for (int c = 0; c < 20; ++c) {
    const Vec<3> phi = uniform_vec<3>(rng, -std::numbers::pi, std::numbers::pi);
    ChainTerms<3> terms;
    compute_chain_terms(leg, phi, Vec<3>::Zero(), terms);
    Eigen::Matrix3d expected;
    expected << 0.28125, 0.25 * std::cos(phi[0] - phi[1]), 0.21875 * std::cos(phi[0] - phi[2]),  //
        0.25 * std::cos(phi[0] - phi[1]), 0.25, 0.21875 * std::cos(phi[1] - phi[2]),             //
        0.21875 * std::cos(phi[0] - phi[2]), 0.21875 * std::cos(phi[1] - phi[2]), 0.21875;
    EXPECT_LT((terms.mass - expected).lpNorm<Eigen::Infinity>(), 1e-15) << "phi = " << phi.transpose();
    EXPECT_EQ(terms.velocity, Vec<3>::Zero());
    // G_i = g L cos φ_i Σ_{k ≥ i} m_k with the body in m_3: (4.5, 4.0, 3.5) · 0.25 · 9.81 · cos φ_i.
    const Vec<3> g_expected =
        9.81 * 0.25 * Vec<3>(4.5 * std::cos(phi[0]), 4.0 * std::cos(phi[1]), 3.5 * std::cos(phi[2]));
    EXPECT_LT((terms.gravity - g_expected).lpNorm<Eigen::Infinity>(), 1e-14);
  }
  EXPECT_DOUBLE_EQ(leg.total_mass_kg, 4.5);
}

TEST(ChainTest, MakeLinkMassModels) {
  const Link point = make_link(0.3, 0.6, MassModel::distal_point);
  EXPECT_EQ(point.com_offset_m, 0.3);
  EXPECT_EQ(point.inertia_com_kg_m2, 0.0);
  const Link rod = make_link(0.3, 0.6, MassModel::uniform_rod);
  EXPECT_EQ(rod.com_offset_m, 0.15);
  EXPECT_DOUBLE_EQ(rod.inertia_com_kg_m2, 0.6 * 0.09 / 12.0);
}

TEST(ChainTest, DynamicsMatchLagrangianOfEnergy) {
  for (LinkKind kind : {LinkKind::distal_point, LinkKind::uniform_rod, LinkKind::general, LinkKind::off_line}) {
    check_dynamics_against_energy<2>(kind, 10);
    check_dynamics_against_energy<3>(kind, 10);
    check_dynamics_against_energy<4>(kind, 10);
    check_dynamics_against_energy<5>(kind, 10);
  }
}

TEST(ChainTest, HipJacobianAndJdotMatchFiniteDifferences) {
  check_hip_kinematics<2>(10);
  check_hip_kinematics<3>(10);
  check_hip_kinematics<4>(10);
  check_hip_kinematics<5>(10);
}

TEST(ChainTest, PawMomentOfForceAlongLegIsZero) {
  const std::uint64_t seed = 7;
  SCOPED_TRACE("seed=" + std::to_string(seed));
  std::mt19937_64 rng(seed);
  const ChainModel<3> leg = paper_leg();
  for (int c = 0; c < 50; ++c) {
    const Vec<3> phi = uniform_vec<3>(rng, -std::numbers::pi, std::numbers::pi);
    ChainTerms<3> terms;
    compute_chain_terms(leg, phi, Vec<3>::Zero(), terms);
    const Eigen::Vector2d force = uniform(rng, -500.0, 500.0) * terms.hip_position;
    const Vec<3> q = terms.hip_jacobian.transpose() * force;
    // Σ_i (Jᵀ F)_i is the moment of F about the paw, r × F = 0 for F ∥ p_hip.
    EXPECT_NEAR(q.sum(), 0.0, 1e-12 * std::max(1.0, q.norm()));
    // A force across the leg, F⊥ = (−F_y, F_x), has the moment p_hip × F⊥ = p_hip · F.
    const Eigen::Vector2d across(-force.y(), force.x());
    const Vec<3> q_across = terms.hip_jacobian.transpose() * across;
    EXPECT_NEAR(q_across.sum(), terms.hip_position.dot(force), 1e-12 * std::max(1.0, q_across.norm()));
  }
}

TEST(ChainTest, JointTorquesAndGeneralizedForces) {
  // docs/method.md §4: Q = (−τa, τa − τk, τk − τh) for (τa, τk, τh).
  const Vec<3> tau(1.5, -2.0, 4.0);
  const Vec<3> q = generalized_forces_from_joint_torques<3>(tau);
  EXPECT_EQ(q, Vec<3>(-1.5, 1.5 + 2.0, -2.0 - 4.0));
  EXPECT_LT((joint_torques_from_generalized_forces<3>(q) - tau).norm(), 1e-15);
  EXPECT_EQ(relative_joint_rates<3>(Vec<3>(1.0, 3.0, 7.0)), Vec<3>(2.0, 4.0, -7.0));

  // Virtual work: Σ_j τ_j ω_j = Qᵀ φ̇ for any torques and rates (so Q is conjugate to φ).
  const std::uint64_t seed = 11;
  SCOPED_TRACE("seed=" + std::to_string(seed));
  std::mt19937_64 rng(seed);
  for (int c = 0; c < 20; ++c) {
    const Vec<4> t = uniform_vec<4>(rng, -10.0, 10.0);
    const Vec<4> rate = uniform_vec<4>(rng, -10.0, 10.0);
    EXPECT_NEAR(t.dot(relative_joint_rates<4>(rate)), generalized_forces_from_joint_torques<4>(t).dot(rate), 1e-12);
    EXPECT_LT((joint_torques_from_generalized_forces<4>(generalized_forces_from_joint_torques<4>(t)) - t).norm(),
              1e-13);
  }
}

TEST(ChainTest, BadModelInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(make_link(0.0, 0.5, MassModel::distal_point), InputError);
  EXPECT_THROW(make_link(-0.25, 0.5, MassModel::uniform_rod), InputError);
  EXPECT_THROW(make_link(0.25, 0.0, MassModel::distal_point), InputError);
  EXPECT_THROW(make_link(0.25, nan, MassModel::distal_point), InputError);
  const Link good = make_link(0.25, 0.5, MassModel::distal_point);
  EXPECT_NO_THROW(make_chain<2>({good, good}, 3.0, 9.81));
  EXPECT_NO_THROW(make_chain<2>({good, good}, 3.0, 0.0));
  EXPECT_THROW(make_chain<2>({good, Link{0.0, 0.5, 0.0, 0.0, 0.0}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, Link{0.25, -0.5, 0.25, 0.0, 0.0}}, 3.0, 9.81), InputError);
  // The COM may sit off the segment and beyond its ends, within one link length of it.
  EXPECT_NO_THROW(make_chain<2>({good, Link{0.25, 0.5, 0.5, 0.0, -0.25}}, 3.0, 9.81));
  EXPECT_NO_THROW(make_chain<2>({good, Link{0.25, 0.5, -0.25, 0.0, 0.25}}, 3.0, 9.81));
  EXPECT_THROW(make_chain<2>({good, Link{0.25, 0.5, 0.51, 0.0, 0.0}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, Link{0.25, 0.5, -0.26, 0.0, 0.0}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, Link{0.25, 0.5, 0.1, 0.0, 0.26}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, Link{0.25, 0.5, 0.1, 0.0, nan}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, Link{0.25, 0.5, 0.1, -1e-3, 0.0}}, 3.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, good}, 0.0, 9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, good}, 3.0, -9.81), InputError);
  EXPECT_THROW(make_chain<2>({good, good}, 3.0, nan), InputError);
  try {
    make_chain<2>({good, Link{0.25, 0.5, 0.6, 0.0, 0.0}}, 3.0, 9.81);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "links[1].com_offset_m");
  }
  try {
    make_chain<2>({Link{0.25, 0.5, 0.1, 0.0, -0.3}, good}, 3.0, 9.81);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "links[0].com_lateral_m");
  }
}

}  // namespace
}  // namespace seareq::leg
