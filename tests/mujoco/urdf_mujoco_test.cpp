// The URDF importer and the chain together against MuJoCo, which reads the same URDF with its own parser.
// From MuJoCo's compiled tree at the zero configuration the test takes every body's mass, COM and principal
// inertia, the joints' anchors and axes and the tip's position, and rebuilds the stance chain in MJCF: a hinge
// at the tip, then one hinge per joint from the ground up, each segment's bodies welded to it with their
// inertials as MuJoCo compiled them (MuJoCo sums them itself), and the body's point mass at the hip. MuJoCo's
// mass matrix and bias forces of that chain, at random states, must equal seareq's of the imported chain after
// the change to absolute angles φ = φ_ref + T q (docs/method.md §4; T lower-triangular ones).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mujoco/mujoco_support.hpp"
#include "seareq/io/urdf.hpp"
#include "support/files.hpp"

namespace seareq::io {
namespace {

using test::exact;
using test::Mujoco;

constexpr double kRelTol = 1e-10;

struct LegCase {
  std::string path;
  std::vector<std::string> joints;  // from the body down
  std::string tip;
  double body_mass_kg;
};

std::vector<LegCase> legs() {
  const std::string data = SEAREQ_TEST_DATA_DIR;
  return {{data + "/../../examples/paper-leg.urdf", {"hip", "knee", "ankle"}, "foot_tip", 3.0},
          {data + "/urdf/two_segment.urdf", {"hip", "knee"}, "foot", 3.3},
          {data + "/urdf/three_segment.urdf", {"hip_pitch", "knee", "ankle"}, "foot_contact", 5.0}};
}

// MuJoCo keeps every URDF link as a body (fusestatic off), so the test can see which bodies move with which
// joint and where the tip is; MuJoCo refuses moving bodies with inertias below 1e-15, so the point-mass links
// of the paper's leg get 1e-14 kg·m² (≈1e-13 of M, far below the tolerance).
std::string for_mujoco(std::string urdf) {
  const std::size_t robot = urdf.find("<robot");
  const std::size_t end = urdf.find('>', robot);
  urdf.insert(end + 1, "\n<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\" boundinertia=\"1e-14\"/></mujoco>");
  return urdf;
}

std::string vec3(const double* v) { return exact(v[0]) + " " + exact(v[1]) + " " + exact(v[2]); }
std::string vec3(const Eigen::Vector3d& v) { return vec3(v.data()); }

// The joint a body moves with: its own, or its nearest ancestor's; -1 for the world and bodies welded to it.
int moving_joint(const mjModel* m, int body) {
  while (body > 0 && m->body_jntnum[body] == 0) body = m->body_parentid[body];
  return body > 0 ? m->body_jntadr[body] : -1;
}

Eigen::Vector3d at(const double* array, int index) { return Eigen::Map<const Eigen::Vector3d>(array + 3 * index); }

struct StanceChain {
  std::string mjcf;
  std::vector<double> reference_angle_rad;  // φ at q = 0, from MuJoCo's positions
};

StanceChain stance_chain_from(Mujoco& tree, const LegCase& c, const UrdfLeg& imported) {
  const mjModel* m = tree.model();
  mjData* d = tree.data();
  mj_resetData(m, d);
  mj_kinematics(m, d);
  const int n = static_cast<int>(c.joints.size());
  std::vector<int> joint_id(n);
  for (int j = 0; j < n; ++j) {
    joint_id[j] = mj_name2id(m, mjOBJ_JOINT, c.joints[j].c_str());
    EXPECT_GE(joint_id[j], 0) << c.joints[j];
    // Every axis MuJoCo sees is parallel to the plane normal the importer chose.
    EXPECT_LT(at(d->xaxis, joint_id[j]).cross(imported.plane_normal).norm(), 1e-12) << c.joints[j];
  }
  const int tip = mj_name2id(m, mjOBJ_BODY, c.tip.c_str());
  EXPECT_GE(tip, 0) << c.tip;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), normal = imported.plane_normal;
  const Eigen::Vector3d forward = up.cross(normal);

  StanceChain out;
  out.mjcf = "<mujoco>\n <option gravity=\"0 0 -9.81\"/>\n <worldbody>\n";
  std::string close;
  Eigen::Vector3d previous_lower = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const int j = n - 1 - k;
    const Eigen::Vector3d lower = k == 0 ? at(d->xpos, tip) : at(d->xanchor, joint_id[j + 1]);
    const Eigen::Vector3d upper = at(d->xanchor, joint_id[j]);
    const Eigen::Vector3d segment = upper - lower;
    out.reference_angle_rad.push_back(std::atan2(segment.dot(up), segment.dot(forward)));
    out.mjcf += "<body pos=\"" + vec3(Eigen::Vector3d(lower - previous_lower)) + "\">\n<joint type=\"hinge\" axis=\"" +
                vec3(normal) + "\"/>\n";
    previous_lower = lower;
    // The body carrying the joint first (a moving MuJoCo body needs an inertial of its own), then the rest.
    std::vector<int> members{m->jnt_bodyid[joint_id[j]]};
    for (int b = 1; b < m->nbody; ++b) {
      if (b != members.front() && moving_joint(m, b) == joint_id[j] && m->body_mass[b] > 0.0) members.push_back(b);
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int b = members[i];
      double quat[4];
      mju_mat2Quat(quat, d->ximat + 9 * b);
      const std::string inertial = "<inertial pos=\"" + vec3(Eigen::Vector3d(at(d->xipos, b) - lower)) + "\" quat=\"" +
                                   exact(quat[0]) + " " + vec3(quat + 1) + "\" mass=\"" + exact(m->body_mass[b]) +
                                   "\" diaginertia=\"" + vec3(m->body_inertia + 3 * b) + "\"/>\n";
      out.mjcf += i == 0 ? inertial : "<body>" + inertial + "</body>\n";
    }
    close += "</body>\n";
  }
  out.mjcf += "<body pos=\"" + vec3(Eigen::Vector3d(at(d->xanchor, joint_id[0]) - previous_lower)) +
              "\"><inertial pos=\"0 0 0\" mass=\"" + exact(c.body_mass_kg) + "\" diaginertia=\"0 0 0\"/></body>\n";
  out.mjcf += close + " </worldbody>\n</mujoco>\n";
  return out;
}

template <int N>
void compare(const LegCase& c, std::uint64_t seed) {
  SCOPED_TRACE(c.path + " seed=" + std::to_string(seed));
  const UrdfLeg imported = import_urdf_leg(c.path, c.joints, c.tip);
  const leg::ChainModel<N> chain = make_urdf_chain<N>(imported, c.body_mass_kg, 9.81);
  Mujoco tree(for_mujoco(test::read_file(c.path)), "leg.urdf");
  const StanceChain stance = stance_chain_from(tree, c, imported);
  for (int k = 0; k < N; ++k) {
    EXPECT_NEAR(std::remainder(stance.reference_angle_rad[k] - imported.segments[k].reference_angle_rad,
                               2.0 * std::numbers::pi),
                0.0, 1e-12);
  }
  Mujoco mujoco(stance.mjcf, "stance.xml");
  ASSERT_EQ(mujoco.model()->nv, N);

  const Eigen::Matrix<double, N, N> t = Eigen::Matrix<double, N, N>::Ones().template triangularView<Eigen::Lower>();
  const leg::Vec<N> phi_ref = Eigen::Map<const leg::Vec<N>>(stance.reference_angle_rad.data());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), rate(-10.0, 10.0);
  double worst_mass = 0.0, worst_bias = 0.0;
  for (int s = 0; s < 200; ++s) {
    leg::Vec<N> q, qdot;
    for (int i = 0; i < N; ++i) {
      q[i] = angle(rng);
      qdot[i] = rate(rng);
    }
    mujoco.forward(q, qdot);
    leg::ChainTerms<N> terms;
    leg::compute_chain_terms(chain, phi_ref + t * q, t * qdot, terms);
    const Eigen::MatrixXd mass = t.transpose() * terms.mass * t;
    const Eigen::VectorXd bias = t.transpose() * (terms.velocity + terms.gravity);
    const Eigen::MatrixXd mass_mj = mujoco.mass_matrix();
    const Eigen::VectorXd bias_mj = mujoco.bias();
    worst_mass = std::max(worst_mass, (mass - mass_mj).lpNorm<Eigen::Infinity>() / mass_mj.lpNorm<Eigen::Infinity>());
    worst_bias = std::max(worst_bias, (bias - bias_mj).lpNorm<Eigen::Infinity>() / bias_mj.lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst_mass, kRelTol);
  EXPECT_LT(worst_bias, kRelTol);
}

TEST(UrdfMujocoTest, PaperLeg) { compare<3>(legs()[0], 1); }
TEST(UrdfMujocoTest, TwoSegmentLegWithRotorAndFoot) { compare<2>(legs()[1], 2); }
TEST(UrdfMujocoTest, ThreeSegmentLegWithTurnedFramesAndFixedLinks) { compare<3>(legs()[2], 3); }

}  // namespace
}  // namespace seareq::io
