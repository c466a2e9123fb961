// The chain's dynamics (src/leg/chain.hpp) against MuJoCo's: the same planar chain written as MJCF, the paw
// pinned to the world by a hinge, compared at random states after the change from MuJoCo's relative joint
// angles q to seareq's absolute angles φ = T q (T lower-triangular ones: φ_k = Σ_{j≤k} q_j). With φ̇ = T q̇
// and T constant, MuJoCo's mass matrix is Tᵀ M T and its bias force Tᵀ (h + G).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "mujoco/mujoco_support.hpp"
#include "seareq/leg/chain.hpp"
#include "seareq/ode/dense.hpp"

#include <Eigen/Cholesky>

namespace seareq::leg {
namespace {

using test::exact;
using test::Mujoco;

// MuJoCo refuses moving bodies with inertia below mjMINVAL (1e-15); a point-mass link gets this much in
// MuJoCo, which moves M by ~1e-14 relative, far below the tolerance.
constexpr double kMujocoMinInertia = 1e-14;

// The tolerance of the comparison, relative to the largest entry.
constexpr double kRelTol = 1e-10;

template <class A, class B>
double relative_error(const A& a, const B& b) {
  return (a - b).template lpNorm<Eigen::Infinity>() / b.template lpNorm<Eigen::Infinity>();
}

// The chain as MJCF: body k's frame sits at its lower joint and points along the link when q = 0, so the
// link's COM is at (c, e, 0) in it; the hinges turn about +z in the x–y plane, gravity along −y as in seareq.
// The out-of-plane principal inertias are irrelevant to planar motion and only need to make a valid tensor.
template <int N>
std::string chain_mjcf(const ChainModel<N>& chain, double timestep_s) {
  std::string xml = "<mujoco>\n <compiler angle=\"radian\"/>\n <option gravity=\"0 " + exact(-chain.gravity_m_s2) +
                    " 0\" integrator=\"RK4\" timestep=\"" + exact(timestep_s) + "\"/>\n <worldbody>\n";
  std::string close;
  for (int k = 0; k < N; ++k) {
    const Link& link = chain.links[k];
    const double izz = std::max(link.inertia_com_kg_m2, kMujocoMinInertia);
    const std::string pos = k == 0 ? "0 0 0" : exact(chain.links[k - 1].length_m) + " 0 0";
    xml += "<body name=\"link" + std::to_string(k) + "\" pos=\"" + pos + "\">\n<joint type=\"hinge\" axis=\"0 0 1\"/>\n" +
           "<inertial pos=\"" + exact(link.com_offset_m) + " " + exact(link.com_lateral_m) + " 0\" mass=\"" +
           exact(link.mass_kg) + "\" diaginertia=\"" + exact(izz) + " " + exact(izz) + " " + exact(izz) + "\"/>\n";
    close += "</body>\n";
  }
  // The body: a point mass welded at the top of link N (it has no rotational inertia, so welding it is the
  // same as the chain's translating point mass).
  xml += "<body name=\"body\" pos=\"" + exact(chain.links[N - 1].length_m) + " 0 0\"><inertial pos=\"0 0 0\" mass=\"" +
         exact(chain.body_mass_kg) + "\" diaginertia=\"0 0 0\"/></body>\n";
  return xml + close + " </worldbody>\n</mujoco>\n";
}

// φ = T q.
template <int N>
Eigen::Matrix<double, N, N> relative_to_absolute() {
  return Eigen::Matrix<double, N, N>::Ones().template triangularView<Eigen::Lower>();
}

// The chain with the planar inertias MuJoCo gets, so both sides hold exactly the same leg.
template <int N>
ChainModel<N> as_in_mujoco(const ChainModel<N>& chain) {
  std::array<Link, N> links = chain.links;
  for (Link& link : links) link.inertia_com_kg_m2 = std::max(link.inertia_com_kg_m2, kMujocoMinInertia);
  return make_chain<N>(links, chain.body_mass_kg, chain.gravity_m_s2);
}

template <int N>
void compare_at_random_states(const ChainModel<N>& given, std::uint64_t seed, int states) {
  SCOPED_TRACE("seed=" + std::to_string(seed));
  const ChainModel<N> chain = as_in_mujoco(given);
  Mujoco mujoco(chain_mjcf(chain, 1e-4), "chain.xml");
  ASSERT_EQ(mujoco.model()->nv, N);
  const Eigen::Matrix<double, N, N> t = relative_to_absolute<N>();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), rate(-10.0, 10.0);
  double worst_mass = 0.0, worst_bias = 0.0;
  for (int s = 0; s < states; ++s) {
    Vec<N> q, qdot;
    for (int i = 0; i < N; ++i) {
      q[i] = angle(rng);
      qdot[i] = rate(rng);
    }
    mujoco.forward(q, qdot);
    ChainTerms<N> terms;
    compute_chain_terms(chain, t * q, t * qdot, terms);
    const Eigen::Matrix<double, N, N> mass = t.transpose() * terms.mass * t;
    const Vec<N> bias = t.transpose() * (terms.velocity + terms.gravity);
    worst_mass = std::max(worst_mass, relative_error(mass, mujoco.mass_matrix()));
    worst_bias = std::max(worst_bias, relative_error(bias, mujoco.bias()));
  }
  EXPECT_LT(worst_mass, kRelTol);
  EXPECT_LT(worst_bias, kRelTol);
}

template <int N>
ChainModel<N> random_chain(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<Link, N> links;
  for (Link& link : links) {
    const double length = 0.1 + 0.4 * unit(rng), mass = 0.1 + 2.0 * unit(rng);
    link = {length, mass, length * (3.0 * unit(rng) - 1.0), mass * length * length * unit(rng) / 3.0,
            length * (2.0 * unit(rng) - 1.0)};
  }
  return make_chain<N>(links, 0.5 + 5.0 * unit(rng), 9.81);
}

TEST(ChainMujocoTest, PaperLegMassMatrixAndBiasForces) {
  compare_at_random_states(paper_leg(MassModel::distal_point), 1, 200);
  compare_at_random_states(paper_leg(MassModel::uniform_rod), 2, 200);
}

TEST(ChainMujocoTest, TwoSegmentLegMassMatrixAndBiasForces) {
  for (MassModel model : {MassModel::distal_point, MassModel::uniform_rod}) {
    const Link link = make_link(0.25, 0.5, model);
    compare_at_random_states(make_chain<2>({link, link}, 3.0, 9.81), 3, 200);
  }
}

TEST(ChainMujocoTest, RandomChainsWithComsOffTheSegments) {
  for (std::uint64_t seed = 10; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    compare_at_random_states(random_chain<2>(rng), seed, 50);
    compare_at_random_states(random_chain<3>(rng), seed, 50);
    compare_at_random_states(random_chain<4>(rng), seed, 50);
  }
}

// The passive chain (zero joint torques) falling for 0.5 s: seareq's equations integrated with its own
// Dormand–Prince at tight tolerances against MuJoCo's RK4 at a fixed step. Returns the largest differences in
// the absolute angles (rad) and rates (rad/s) over MuJoCo's steps.
struct Deviation {
  double angle_rad = 0.0;
  double rate_rad_s = 0.0;
};

template <int N>
Deviation free_fall_deviation(const ChainModel<N>& given, const std::type_identity_t<Vec<N>>& q0,
                              const std::type_identity_t<Vec<N>>& qdot0, double step_s) {
  const ChainModel<N> chain = as_in_mujoco(given);
  const int steps = static_cast<int>(std::lround(0.5 / step_s));
  Mujoco mujoco(chain_mjcf(chain, step_s), "chain.xml");
  mujoco.set_state(q0, qdot0);

  const Eigen::Matrix<double, N, N> t = relative_to_absolute<N>();
  using State = std::array<double, 2 * N>;
  auto falling = [&chain](const State& x, State& dxdt, double /*t*/) {
    const Vec<N> phi = Eigen::Map<const Vec<N>>(x.data()), phidot = Eigen::Map<const Vec<N>>(x.data() + N);
    ChainTerms<N> terms;
    compute_chain_terms(chain, phi, phidot, terms);
    const Vec<N> phiddot = terms.mass.llt().solve(-terms.velocity - terms.gravity);
    for (int i = 0; i < N; ++i) {
      dxdt[i] = phidot[i];
      dxdt[N + i] = phiddot[i];
    }
  };
  State x0;
  Eigen::Map<Vec<N>>(x0.data()) = t * q0;
  Eigen::Map<Vec<N>>(x0.data() + N) = t * qdot0;
  ode::DenseRun<2 * N> run(ode::Tolerances{1e-13, 1e-13, 1e-5, 1e-3});
  run.start(x0, 0.0);
  Deviation worst;
  for (int s = 1; s <= steps; ++s) {
    mj_step(mujoco.model(), mujoco.data());
    const double time = s * step_s;
    while (run.current_time() < time) {
      if (run.step(falling) != ode::StepStatus::ok) {
        ADD_FAILURE() << "Dormand–Prince failed at t = " << run.current_time();
        return {1.0, 1.0};
      }
    }
    const State x = run.state_at(time);
    const Vec<N> phi = Eigen::Map<const Vec<N>>(x.data()), phidot = Eigen::Map<const Vec<N>>(x.data() + N);
    worst.angle_rad = std::max(worst.angle_rad, (t * mujoco.qpos() - phi).template lpNorm<Eigen::Infinity>());
    worst.rate_rad_s = std::max(worst.rate_rad_s, (t * mujoco.qvel() - phidot).template lpNorm<Eigen::Infinity>());
  }
  EXPECT_NEAR(mujoco.data()->time, 0.5, 1e-9);
  return worst;
}

TEST(ChainMujocoTest, FreeFallTrajectoryMatchesMujocoRk4) {
  // The paper's leg (uniform rods) folding from a bent pose: the difference is RK4's truncation error, so it
  // shrinks 16× when MuJoCo's step halves (measured: 1.2e-9 rad at 0.1 ms, 7.6e-11 rad at 0.05 ms).
  const ChainModel<3> rods = paper_leg(MassModel::uniform_rod);
  const Deviation coarse = free_fall_deviation(rods, Vec<3>(1.2, 0.6, 1.0), Vec<3>::Zero(), 1e-4);
  const Deviation fine = free_fall_deviation(rods, Vec<3>(1.2, 0.6, 1.0), Vec<3>::Zero(), 5e-5);
  EXPECT_LT(fine.angle_rad, 2e-10);
  EXPECT_LT(fine.rate_rad_s, 2e-8);
  EXPECT_GT(coarse.angle_rad / fine.angle_rad, 12.0);
  EXPECT_LT(coarse.angle_rad / fine.angle_rad, 20.0);
  EXPECT_GT(coarse.rate_rad_s / fine.rate_rad_s, 12.0);
  EXPECT_LT(coarse.rate_rad_s / fine.rate_rad_s, 20.0);
  // A two-segment leg (shank and thigh as uniform rods, two of the paper's links) folding from a bent pose with
  // the thigh turning (measured: 1.4e-11 rad, 2.8e-10 rad/s; at 0.05 ms the difference reaches the Dormand–Prince
  // reference's own floor, ~2e-12 rad, so no convergence ratio is asserted here).
  const Link rod = make_link(0.25, 0.5, MassModel::uniform_rod);
  const Deviation two = free_fall_deviation(make_chain<2>({rod, rod}, 3.0, 9.81), Vec<2>(1.2, 0.9), Vec<2>(0.0, 1.0), 1e-4);
  EXPECT_LT(two.angle_rad, 1e-10);
  EXPECT_LT(two.rate_rad_s, 1e-8);
  // Random chains with COMs off their segments, one of them spinning (measured: ≤ 2e-12 rad, 1e-10 rad/s).
  std::mt19937_64 rng(30);
  for (const Deviation& d : {free_fall_deviation(random_chain<3>(rng), Vec<3>(0.3, -1.0, 2.0), Vec<3>(1.0, -2.0, 3.0), 1e-4),
                             free_fall_deviation(random_chain<2>(rng), Vec<2>(2.0, 1.0), Vec<2>(0.0, 4.0), 1e-4)}) {
    EXPECT_LT(d.angle_rad, 1e-10);
    EXPECT_LT(d.rate_rad_s, 1e-8);
  }
}

}  // namespace
}  // namespace seareq::leg
