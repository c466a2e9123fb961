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
#include <map>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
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
  bool balance_out_of_plane = false;  // see principal_inertials
};

std::vector<LegCase> legs() {
  const std::string data = SEAREQ_TEST_DATA_DIR;
  return {{data + "/../../examples/paper-leg.urdf", {"hip", "knee", "ankle"}, "foot_tip", 3.0},
          {data + "/urdf/two_segment.urdf", {"hip", "knee"}, "foot", 3.3},
          {data + "/urdf/three_segment.urdf", {"hip_pitch", "knee", "ankle"}, "foot_contact", 5.0},
          {data + "/../../examples/legs/mini-cheetah.urdf", {"hip", "knee"}, "foot", 3.3, true},
          {data + "/../../examples/legs/cassie-left-leg.urdf",
           {"hip_flexion_left", "knee_joint_left", "ankle_joint_left"}, "left_toe", 24.1}};
}

// Every <inertial> rewritten in its principal axes (Eigen's eigensolver, to ~1e-16): MuJoCo 2.2.2 diagonalises
// a full tensor itself only to ~1e-7 relative (measured: 1.1e-9 kg·m² on a 0.012 kg·m² tensor), too coarse
// for an oracle at 1e-10, while a turned principal frame it takes as it is. The same inertia, written
// differently: the importer still reads the original file.
//
// Mini Cheetah's published thigh tensor breaks the triangle inequality (principal moments ≈ 2295, 1791 and
// 407 · 1e-6 kg·m²: no rigid body has them), which MuJoCo refuses. With balance_out_of_plane, such a tensor
// gets equal increases of ixx and izz until it is valid: in a leg whose link frames all have y
// along the plane normal (Mini Cheetah's: every axis is y, no frame is turned), iyy alone reaches the planar
// dynamics, so the comparison is unchanged.
std::string principal_inertials(std::string urdf, bool balance_out_of_plane) {
  const std::regex number_attribute("(\\w+)=\"([^\"]*)\"");
  std::size_t at = 0;
  while ((at = urdf.find("<inertial>", at)) != std::string::npos) {
    const std::size_t end = urdf.find("</inertial>", at);
    const std::string block = urdf.substr(at, end - at);
    std::map<std::string, std::string> attributes;
    for (std::sregex_iterator it(block.begin(), block.end(), number_attribute), stop; it != stop; ++it) {
      attributes[(*it)[1]] = (*it)[2];
    }
    const auto value = [&](const std::string& key) { return attributes.count(key) ? std::stod(attributes[key]) : 0.0; };
    std::istringstream rpy_text(attributes.count("rpy") ? attributes["rpy"] : "0 0 0");
    double roll = 0, pitch = 0, yaw = 0;
    rpy_text >> roll >> pitch >> yaw;
    const Eigen::Matrix3d origin = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
    Eigen::Matrix3d inertia;
    inertia << value("ixx"), value("ixy"), value("ixz"), value("ixy"), value("iyy"), value("iyz"), value("ixz"),
        value("iyz"), value("izz");
    Eigen::Matrix3d full = origin * inertia * origin.transpose();
    if (balance_out_of_plane) {
      const auto excess = [](const Eigen::Matrix3d& tensor) {  // > 0 when the largest moment exceeds the others' sum
        const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(tensor).eigenvalues();
        return m[2] - m[0] - m[1];
      };
      const Eigen::Matrix3d out_of_plane = Eigen::Vector3d(1.0, 0.0, 1.0).asDiagonal();
      // Margin 1e-9 kg·m² above equality, which MuJoCo's own check could read either way.
      for (int i = 0; i < 50 && excess(full) > -1e-9; ++i) full += (excess(full) + 1e-9) * out_of_plane;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(full);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) *= -1.0;
    const Eigen::Vector3d angles = axes.eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
    const Eigen::Vector3d moments = eigen.eigenvalues();
    const std::string xyz = attributes.count("xyz") ? attributes["xyz"] : "0 0 0";
    const std::string replacement = "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + exact(angles[2]) + " " +
                                    exact(angles[1]) + " " + exact(angles[0]) + "\"/><mass value=\"" +
                                    attributes["value"] + "\"/><inertia ixx=\"" + exact(moments[0]) +
                                    "\" ixy=\"0\" ixz=\"0\" iyy=\"" + exact(moments[1]) + "\" iyz=\"0\" izz=\"" +
                                    exact(moments[2]) + "\"/>";
    urdf.replace(at, end - at, replacement);
    at += replacement.size();
  }
  return urdf;
}

// MuJoCo keeps every URDF link as a body (fusestatic off), so the test can see which bodies move with which
// joint and where the tip is; MuJoCo refuses moving bodies with inertias below 1e-15, so the point-mass links
// of the paper's leg get 1e-14 kg·m² (≈1e-13 of M, far below the tolerance).
std::string for_mujoco(std::string urdf, bool balance_out_of_plane) {
  urdf = principal_inertials(std::move(urdf), balance_out_of_plane);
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
  Mujoco tree(for_mujoco(test::read_file(c.path), c.balance_out_of_plane), "leg.urdf");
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
TEST(UrdfMujocoTest, MiniCheetahLeg) { compare<2>(legs()[3], 4); }
// Every leg shipped in examples/legs/ (the paper's is examples/paper-leg.urdf, above): Cassie's three-segment leg
// with a foot segment, its joints turned by the hip's abduction and rotation frames, full inertia tensors.
TEST(UrdfMujocoTest, CassieLeftLeg) { compare<3>(legs()[4], 5); }

}  // namespace
}  // namespace seareq::io
