#include "seareq/io/urdf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "seareq/core/error.hpp"
#include "seareq/leg/chain.hpp"

namespace seareq::io {
namespace {

const std::string kPaperLeg = std::string(SEAREQ_TEST_DATA_DIR) + "/../../examples/paper-leg.urdf";

// A URDF of a two-joint leg hanging down from `base`, each joint pitching about `axis`, with the given
// extra elements inside <robot> (appended after the leg).
std::string leg_urdf(const std::string& hip_axis = "0 1 0", const std::string& knee_axis = "0 1 0",
                     const std::string& knee_type = "revolute", const std::string& extra = "") {
  const std::string inertia = "<inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" izz=\"0.003\"/>";
  return "<robot name=\"t\">\n"
         "<link name=\"base\"/>\n"
         "<joint name=\"hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"thigh\"/>"
         "<axis xyz=\"" + hip_axis + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
         "<link name=\"thigh\"><inertial><origin xyz=\"0 0 -0.1\"/><mass value=\"1.0\"/>" + inertia + "</inertial></link>\n"
         "<joint name=\"knee\" type=\"" + knee_type + "\"><parent link=\"thigh\"/><child link=\"shank\"/>"
         "<origin xyz=\"0 0 -0.3\"/><axis xyz=\"" + knee_axis + "\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
         "<link name=\"shank\"><inertial><origin xyz=\"0.02 0 -0.1\"/><mass value=\"0.5\"/>" + inertia + "</inertial></link>\n"
         "<joint name=\"foot_mount\" type=\"fixed\"><parent link=\"shank\"/><child link=\"foot\"/>"
         "<origin xyz=\"0 0 -0.25\"/></joint>\n"
         "<link name=\"foot\"/>\n" + extra + "</robot>\n";
}

UrdfLeg import_text(const std::string& xml, const std::vector<std::string>& joints = {"hip", "knee"},
                    const std::string& tip = "foot") {
  return import_urdf_leg_text(xml, "t.urdf", joints, tip);
}

std::string urdf_error(const std::string& xml, const std::vector<std::string>& joints = {"hip", "knee"},
                     const std::string& tip = "foot") {
  try {
    import_text(xml, joints, tip);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfTest, PaperLegIsExactlyTheTomlPaperLeg) {
  const UrdfLeg leg = import_urdf_leg(kPaperLeg, {"hip", "knee", "ankle"}, "foot_tip");
  const leg::ChainModel<3> chain = make_urdf_chain<3>(leg, 3.0, 9.81);
  const leg::ChainModel<3> paper = leg::paper_leg();
  // Bit for bit: every number of the URDF is exact in binary and the projections are exact.
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(chain.links[k].length_m, paper.links[k].length_m);
    EXPECT_EQ(chain.links[k].mass_kg, paper.links[k].mass_kg);
    EXPECT_EQ(chain.links[k].com_offset_m, paper.links[k].com_offset_m);
    EXPECT_EQ(chain.links[k].com_lateral_m, 0.0);
    EXPECT_EQ(chain.links[k].inertia_com_kg_m2, paper.links[k].inertia_com_kg_m2);
  }
  EXPECT_EQ(chain.coupling, paper.coupling);
  EXPECT_EQ(chain.coupling_sin, paper.coupling_sin);
  EXPECT_EQ(chain.gravity_coefficient, paper.gravity_coefficient);
  EXPECT_EQ(chain.gravity_coefficient_sin, paper.gravity_coefficient_sin);
  EXPECT_EQ(chain.inertia_kg_m2, paper.inertia_kg_m2);
  // Ground up: foot, shin, thigh, each pointing up at the zero configuration (the leg hangs straight).
  ASSERT_EQ(leg.segments.size(), 3u);
  EXPECT_EQ(leg.segments[0].joint, "ankle");
  EXPECT_EQ(leg.segments[0].links, (std::vector<std::string>{"foot", "foot_tip"}));
  EXPECT_EQ(leg.segments[2].joint, "hip");
  for (const UrdfSegment& s : leg.segments) EXPECT_DOUBLE_EQ(s.reference_angle_rad, std::numbers::pi / 2);
  EXPECT_EQ(leg.forward, Eigen::Vector3d::UnitX());
  EXPECT_EQ(leg.up, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(leg.plane_normal, -Eigen::Vector3d::UnitY());
}

TEST(UrdfTest, SegmentsFromTheGroundUpWithOffLineComs) {
  const UrdfLeg leg = import_text(leg_urdf());
  ASSERT_EQ(leg.links.size(), 2u);
  // Shank (ground up first): from the foot (z = −0.55) to the knee (z = −0.3), pointing up; its COM 0.02 m
  // forward of the line and 0.15 m above the foot. Up's left normal is −x, so forward is −across.
  EXPECT_NEAR(leg.links[0].length_m, 0.25, 1e-15);
  EXPECT_EQ(leg.links[0].mass_kg, 0.5);
  EXPECT_NEAR(leg.links[0].com_offset_m, 0.15, 1e-15);
  EXPECT_NEAR(leg.links[0].com_lateral_m, -0.02, 1e-15);
  // Inertia about the plane normal (y): iyy.
  EXPECT_NEAR(leg.links[0].inertia_com_kg_m2, 0.002, 1e-15);
  EXPECT_NEAR(leg.links[1].length_m, 0.3, 1e-15);
  EXPECT_NEAR(leg.links[1].com_offset_m, 0.2, 1e-15);
  EXPECT_EQ(leg.segments[0].links, (std::vector<std::string>{"shank", "foot"}));
  // Reversed axes give the same leg: the plane's orientation comes from the root frame, not the axis sign.
  const UrdfLeg reversed = import_text(leg_urdf("0 -1 0", "0 -1 0"));
  EXPECT_EQ(reversed.plane_normal, leg.plane_normal);
  EXPECT_NEAR(reversed.links[0].com_lateral_m, -0.02, 1e-15);
  // Mixed signs are parallel axes too.
  EXPECT_NO_THROW(import_text(leg_urdf("0 1 0", "0 -1 0")));
}

TEST(UrdfTest, FixedLinksAreLumpedWithTheParallelAxisTheorem) {
  // A 2 kg point 0.1 m in front of the shank's line at the knee's height plus a massless frame: the segment's
  // mass 2.5 kg, COM and inertia by hand.
  const std::string extra =
      "<joint name=\"motor_mount\" type=\"fixed\"><parent link=\"shank\"/><child link=\"motor\"/>"
      "<origin xyz=\"0.1 0.05 0\" rpy=\"0.4 0.2 0.1\"/></joint>\n"
      "<link name=\"motor\"><inertial><mass value=\"2.0\"/>"
      "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n"
      "<joint name=\"marker_mount\" type=\"fixed\"><parent link=\"motor\"/><child link=\"marker\"/></joint>\n"
      "<link name=\"marker\"/>\n";
  const UrdfLeg leg = import_text(leg_urdf("0 1 0", "0 1 0", "revolute", extra));
  const leg::Link& shank = leg.links[0];
  EXPECT_DOUBLE_EQ(shank.mass_kg, 2.5);
  // In the plane (forward x, up z) from the foot at z = −0.55: shank COM (0.02, 0.15), motor (0.1, 0.25).
  const double cx = (0.5 * 0.02 + 2.0 * 0.1) / 2.5, cz = (0.5 * 0.15 + 2.0 * 0.25) / 2.5;
  EXPECT_NEAR(shank.com_offset_m, cz, 1e-15);
  EXPECT_NEAR(shank.com_lateral_m, -cx, 1e-15);
  const auto sq = [](double x) { return x * x; };
  const double inertia =
      0.002 + 0.5 * (sq(0.02 - cx) + sq(0.15 - cz)) + 2.0 * (sq(0.1 - cx) + sq(0.25 - cz));  // out-of-plane y ignored
  EXPECT_NEAR(shank.inertia_com_kg_m2, inertia, 1e-15);
  EXPECT_EQ(leg.segments[0].links, (std::vector<std::string>{"shank", "foot", "motor", "marker"}));
}

TEST(UrdfTest, InertiaAboutThePlaneNormalFromATurnedTensorWithProducts) {
  // The shank's inertial turned by a about x: about the normal (±y), I = cos²a iyy − 2 sin a cos a iyz + sin²a izz
  // (ixy and ixz do not reach it).
  std::string xml = leg_urdf();
  const std::size_t from = xml.find("<link name=\"shank\">");
  xml.replace(from, xml.find("</link>", from) + 7 - from,
              "<link name=\"shank\"><inertial><origin xyz=\"0.02 0 -0.1\" rpy=\"0.3 0 0\"/><mass value=\"0.5\"/>"
              "<inertia ixx=\"0.004\" ixy=\"0.0001\" ixz=\"0.0002\" iyy=\"0.003\" iyz=\"0.0003\" izz=\"0.001\"/>"
              "</inertial></link>");
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(import_text(xml).links[0].inertia_com_kg_m2, c * c * 0.003 - 2.0 * s * c * 0.0003 + s * s * 0.001, 1e-17);
}

TEST(UrdfTest, MiniCheetahLegFromItsPublicDescription) {
  // examples/legs/mini-cheetah.urdf (Cheetah-Software's MiniCheetah.h): by hand from that file's numbers.
  const UrdfLeg leg = import_urdf_leg(std::string(SEAREQ_TEST_DATA_DIR) + "/../../examples/legs/mini-cheetah.urdf",
                                      {"hip", "knee"}, "foot");
  ASSERT_EQ(leg.links.size(), 2u);
  const leg::Link& shank = leg.links[0];
  EXPECT_NEAR(shank.length_m, 0.175, 1e-15);
  EXPECT_EQ(shank.mass_kg, 0.064);
  EXPECT_NEAR(shank.com_offset_m, 0.175 - 0.061, 1e-15);
  EXPECT_NEAR(shank.com_lateral_m, 0.0, 1e-15);
  EXPECT_NEAR(shank.inertia_com_kg_m2, 248e-6, 1e-18);
  // The thigh carries the knee rotor (0.055 kg) on the hip axis; the COM's 0.016 m along y is out of plane.
  const leg::Link& thigh = leg.links[1];
  const double mass = 0.634 + 0.055, com_z = -0.634 * 0.02 / mass;  // below the hip
  EXPECT_NEAR(thigh.length_m, 0.209, 1e-15);
  EXPECT_DOUBLE_EQ(thigh.mass_kg, mass);
  EXPECT_NEAR(thigh.com_offset_m, 0.209 + com_z, 1e-15);
  EXPECT_NEAR(thigh.com_lateral_m, 0.0, 1e-15);
  const double inertia = 2103e-6 + 63e-6 + 0.634 * (-0.02 - com_z) * (-0.02 - com_z) + 0.055 * com_z * com_z;
  EXPECT_NEAR(thigh.inertia_com_kg_m2, inertia, 1e-17);
  EXPECT_EQ(leg.segments[1].links, (std::vector<std::string>{"thigh", "knee_rotor"}));
  EXPECT_NO_THROW(make_urdf_chain<2>(leg, 3.3, 9.81));
}

TEST(UrdfTest, ErrorsNameTheUrdfElement) {
  EXPECT_NE(urdf_error(leg_urdf(), {"hip", "kne"}).find("t.urdf: <joint name=\"kne\">: not found"), std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"hip", "knee"}, "toe").find("<link name=\"toe\">: not found"), std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0 0 1", "prismatic")).find("<joint name=\"knee\">: is of type prismatic; "
                                                                   "expected revolute or continuous"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"hip", "foot_mount"}).find("<joint name=\"foot_mount\">: is of type fixed"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0.01 1 0")).find("<joint name=\"knee\">: axis is"), std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "1 0 0")).find("a leg out of one plane"), std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf("0 0 1", "0 0 1")).find("<joint name=\"hip\">: axis is not horizontal"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"knee", "hip"}).find("<joint name=\"hip\">: does not hang from the link joint "
                                                       "'knee' moves"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"hip"}).find("<link name=\"foot\">: is not fixed below the last joint 'hip'"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"hip", "knee"}, "shank").find("<link name=\"shank\">: lies on the axis of the "
                                                                "last joint 'knee'"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf(), {"hip", "knee"}, "thigh").find("<link name=\"thigh\">: is not fixed below"),
            std::string::npos);
  std::string no_inertial = leg_urdf();
  const std::size_t from = no_inertial.find("<link name=\"shank\">");
  no_inertial.replace(from, no_inertial.find("</link>", from) + 7 - from, "<link name=\"shank\"/>");
  EXPECT_NE(urdf_error(no_inertial).find("<link name=\"shank\">: has no <inertial> but joint 'knee' moves it"),
            std::string::npos);
  const std::string toe = "<joint name=\"toe\" type=\"revolute\"><parent link=\"foot\"/><child link=\"toe_link\"/>"
                          "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
                          "<link name=\"toe_link\"/>";
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0 1 0", "revolute", toe))
                .find("<joint name=\"toe\">: moves a link hanging from the leg but is not in urdf_joints"),
            std::string::npos);
  EXPECT_NE(urdf_error("<robot name=\"t\"><link name=\"a\"></robot>").find("t.urdf: not a valid URDF"),
            std::string::npos);
  EXPECT_THROW(import_urdf_leg("/nonexistent/leg.urdf", {"hip"}, "foot"), InputError);
  // The chain's own checks, named by the URDF link: a 5 m COM on a 0.25 m shank.
  std::string far = leg_urdf();
  far.replace(far.find("0.02 0 -0.1"), 11, "5.0 0 -0.1");
  EXPECT_NE(urdf_error(far).find("<link name=\"shank\">: as a segment, links[0].com_lateral_m"), std::string::npos)
      << urdf_error(far);
  EXPECT_THROW(make_urdf_chain<3>(import_text(leg_urdf()), 3.0, 9.81), InputError);
}

// A link fixed to the shank, lumped into its segment, with the given mass value and inertia element.
std::string pad_on_shank(const std::string& mass, const std::string& ixx = "0.001") {
  return "<joint name=\"pad_mount\" type=\"fixed\"><parent link=\"shank\"/><child link=\"pad\"/>"
         "<origin xyz=\"0 0 -0.2\"/></joint><link name=\"pad\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"" +
         mass + "\"/><inertia ixx=\"" + ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/>"
         "</inertial></link>";
}

// urdfdom logs an <inertial> it cannot read and keeps it with zeros: the pad would be massless without a word,
// the segment's total still positive. A negative part inside a positive total is no mass either.
TEST(UrdfTest, AnUnreadableOrNegativeInertialIsRefusedNotTakenAsMassless) {
  EXPECT_NO_THROW(import_text(leg_urdf("0 1 0", "0 1 0", "revolute", pad_on_shank("0.1"))));
  for (const char* bad_mass : {"nan", "abc", "1e400"}) {
    SCOPED_TRACE(bad_mass);
    EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0 1 0", "revolute", pad_on_shank(bad_mass))).find("t.urdf: not a valid URDF"),
              std::string::npos);
  }
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0 1 0", "revolute", pad_on_shank("0.1", "nan"))).find("not a valid URDF"),
            std::string::npos);
  EXPECT_NE(urdf_error(leg_urdf("0 1 0", "0 1 0", "revolute", pad_on_shank("-0.1")))
                .find("<link name=\"pad\">: has a mass of -0.1 kg; expected a mass >= 0 on every link"),
            std::string::npos);
}

// A device or a FIFO is no URDF: refused before it is opened (reading /dev/zero would never end).
TEST(UrdfTest, ADeviceOrADirectoryIsNotReadAsAUrdf) {
  for (const char* path : {"/dev/zero", "/tmp"}) {
    SCOPED_TRACE(path);
    try {
      import_urdf_leg(path, {"hip", "knee"}, "foot");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("robot.urdf"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace seareq::io
