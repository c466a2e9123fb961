#include "seareq/io/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "seareq/core/error.hpp"
#include "seareq/io/input_file.hpp"

namespace seareq::io {

namespace {

// Axes within this angle (rad) count as parallel, or as horizontal: URDFs write π/2 with ~6 digits.
constexpr double kAngleTolerance = 1e-5;
// Points closer than this in the plane (m) coincide.
constexpr double kLengthTolerance = 1e-9;

// Collects what urdfdom reports through console_bridge (it prints to stderr otherwise), so that a parse
// failure becomes one InputError carrying urdfdom's reason.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) first_error_ = text;
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

Eigen::Vector3d to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::string joint_element(const std::string& name) { return "<joint name=\"" + name + "\">"; }
std::string link_element(const std::string& name) { return "<link name=\"" + name + "\">"; }

// One mass in the plane: its mass, COM in the root frame and inertia about its COM and the plane normal.
struct PointInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  double inertia_kg_m2 = 0.0;
};

class Importer {
 public:
  Importer(const urdf::ModelInterface& model, std::string source) : model_(model), source_(std::move(source)) {}

  UrdfLeg run(const std::vector<std::string>& joint_names, const std::string& tip_name) {
    if (joint_names.empty()) fail("robot.urdf_joints", "is empty", "the leg's joints from the body down");
    std::vector<const urdf::Joint*> joints;
    for (const std::string& name : joint_names) joints.push_back(&find_joint(name));
    const urdf::Link& tip = find_link(tip_name);

    // Each joint's moving link with the links fixed to it; each next joint and the tip must hang from it.
    std::vector<std::vector<const urdf::Link*>> rigid(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
      rigid[j] = rigid_body_of(find_link(joints[j]->child_link_name));
      const bool last = j + 1 == joints.size();
      const std::string below = last ? tip.name : joints[j + 1]->parent_link_name;
      if (!contains(rigid[j], below)) {
        if (last) {
          fail(link_element(tip.name), "is not fixed below the last joint '" + joints[j]->name + "'",
               "urdf_tip: a link hanging from '" + joints[j]->child_link_name + "' through fixed joints only");
        }
        fail(joint_element(joints[j + 1]->name),
             "does not hang from the link joint '" + joints[j]->name + "' moves (through fixed joints only)",
             "urdf_joints in order from the body down");
      }
      for (const urdf::Link* link : rigid[j]) {
        for (const auto& child : link->child_joints) {
          if (child->type == urdf::Joint::FIXED || (!last && child->name == joints[j + 1]->name)) continue;
          fail(joint_element(child->name), "moves a link hanging from the leg but is not in urdf_joints",
               "a leg whose only moving joints are urdf_joints (a planar chain)");
        }
      }
    }
    frame_plane(joints);

    // Ground up: segment k is moved by joint N−1−k and runs from the joint below it (or the tip) to it.
    const int n = static_cast<int>(joints.size());
    UrdfLeg leg;
    leg.plane_normal = normal_;
    leg.forward = forward_;
    leg.up = up_;
    for (int k = 0; k < n; ++k) {
      const int j = n - 1 - k;
      const Eigen::Vector3d upper = world_pose(find_link(joints[j]->child_link_name)).translation();
      const Eigen::Vector3d lower = k == 0 ? world_pose(tip).translation()
                                           : world_pose(find_link(joints[j + 1]->child_link_name)).translation();
      const Eigen::Vector2d segment = in_plane(upper - lower);
      const double length = segment.norm();
      if (!(length > kLengthTolerance)) {
        if (k == 0) {
          fail(link_element(tip.name), "lies on the axis of the last joint '" + joints[j]->name + "'",
               "urdf_tip: the contact point, away from the joint");
        }
        fail(joint_element(joints[j + 1]->name), "lies on the axis of joint '" + joints[j]->name + "'",
             "joints apart in the leg's plane");
      }
      const Eigen::Vector2d along = segment / length;
      const Eigen::Vector2d across(-along.y(), along.x());
      const PointInertia lumped = lump(rigid[j], *joints[j]);
      const Eigen::Vector2d com = in_plane(lumped.com_m - lower);
      leg::Link link{length, lumped.mass_kg, com.dot(along), lumped.inertia_kg_m2, com.dot(across)};
      try {
        leg::detail::validate_link(link, k);
      } catch (const InputError& e) {
        fail(link_element(joints[j]->child_link_name), std::string("as a segment, ") + e.what(),
             "a segment the chain accepts");
      }
      UrdfSegment segment_info;
      segment_info.joint = joints[j]->name;
      for (const urdf::Link* l : rigid[j]) segment_info.links.push_back(l->name);
      segment_info.reference_angle_rad = std::atan2(along.y(), along.x());
      leg.links.push_back(link);
      leg.segments.push_back(std::move(segment_info));
    }
    return leg;
  }

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& what, const std::string& allowed) const {
    throw InputError(source_ + ": " + element + ": " + what + "; expected " + allowed);
  }

  const urdf::Joint& find_joint(const std::string& name) const {
    const auto joint = model_.getJoint(name);
    if (!joint) fail(joint_element(name), "not found", "a joint of the URDF (urdf_joints)");
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      fail(joint_element(name), "is of type " + type_name(joint->type), "revolute or continuous");
    }
    return *joint;
  }

  const urdf::Link& find_link(const std::string& name) const {
    const auto link = model_.getLink(name);
    if (!link) fail(link_element(name), "not found", "a link of the URDF");
    return *link;
  }

  static std::string type_name(int type) {
    switch (type) {
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::FLOATING: return "floating";
      case urdf::Joint::PLANAR: return "planar";
      case urdf::Joint::FIXED: return "fixed";
      default: return "unknown";
    }
  }

  static bool contains(const std::vector<const urdf::Link*>& links, const std::string& name) {
    for (const urdf::Link* link : links) {
      if (link->name == name) return true;
    }
    return false;
  }

  // The link and every link hanging from it through fixed joints, depth first, the link itself first.
  static std::vector<const urdf::Link*> rigid_body_of(const urdf::Link& moving) {
    std::vector<const urdf::Link*> links{&moving};
    for (std::size_t i = 0; i < links.size(); ++i) {
      for (const auto& child : links[i]->child_joints) {
        if (child->type != urdf::Joint::FIXED) continue;
        for (const auto& link : links[i]->child_links) {
          if (link->name == child->child_link_name) links.push_back(link.get());
        }
      }
    }
    return links;
  }

  // The link's frame in the root frame at the zero configuration (every joint angle 0).
  Eigen::Isometry3d world_pose(const urdf::Link& link) const {
    const auto cached = poses_.find(link.name);
    if (cached != poses_.end()) return cached->second;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (link.parent_joint) {
      pose = world_pose(*link.getParent()) * to_isometry(link.parent_joint->parent_to_joint_origin_transform);
    }
    poses_.emplace(link.name, pose);
    return pose;
  }

  Eigen::Vector3d world_axis(const urdf::Joint& joint) const {
    return (world_pose(find_link(joint.child_link_name)).linear() * to_vector(joint.axis)).normalized();
  }

  // The plane from the first axis; x forward as the root's x, y up as the root's z.
  void frame_plane(const std::vector<const urdf::Joint*>& joints) {
    const Eigen::Vector3d axis = world_axis(*joints.front());
    if (!axis.allFinite()) fail(joint_element(joints.front()->name), "has a zero <axis>", "a unit axis");
    for (const urdf::Joint* joint : joints) {
      const double sine = world_axis(*joint).cross(axis).norm();
      if (!(sine <= kAngleTolerance)) {
        fail(joint_element(joint->name),
             "axis is " + format_number(std::asin(std::min(sine, 1.0))) + " rad from joint '" + joints.front()->name +
                 "''s (a leg out of one plane)",
             "axes parallel within " + format_number(kAngleTolerance) + " rad");
      }
    }
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    if (!(std::abs(axis.dot(z)) <= kAngleTolerance)) {
      fail(joint_element(joints.front()->name), "axis is not horizontal in the root frame (z up)",
           "joint axes perpendicular to the root's z within " + format_number(kAngleTolerance) +
               " rad, so that gravity lies in the leg's plane");
    }
    up_ = (z - z.dot(axis) * axis).normalized();
    normal_ = axis;
    if (up_.cross(normal_).dot(Eigen::Vector3d::UnitX()) < 0.0) normal_ = -axis;
    forward_ = up_.cross(normal_);
  }

  Eigen::Vector2d in_plane(const Eigen::Vector3d& v) const { return {v.dot(forward_), v.dot(up_)}; }

  // Mass, COM and the inertia about the plane normal through the COM of the links, which move as one.
  PointInertia lump(const std::vector<const urdf::Link*>& links, const urdf::Joint& joint) const {
    const urdf::Link& moving = *links.front();
    if (!moving.inertial) {
      fail(link_element(moving.name), "has no <inertial> but joint '" + joint.name + "' moves it",
           "an <inertial> with mass, origin and inertia on every moving link");
    }
    std::vector<PointInertia> parts;
    for (const urdf::Link* link : links) {
      if (!link->inertial) continue;  // a frame (a fixed marker link): no mass
      const urdf::Inertial& in = *link->inertial;
      // A negative part would be hidden in a positive total (the segment's sum is checked below).
      if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
        fail(link_element(link->name), "has a mass of " + format_number(in.mass) + " kg", "a mass >= 0 on every link");
      }
      const Eigen::Isometry3d frame = world_pose(*link) * to_isometry(in.origin);
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Matrix3d world = frame.linear() * inertia * frame.linear().transpose();
      parts.push_back({in.mass, frame.translation(), normal_.dot(world * normal_)});
    }
    PointInertia total;
    for (const PointInertia& part : parts) {
      total.mass_kg += part.mass_kg;
      total.com_m += part.mass_kg * part.com_m;
    }
    if (!(total.mass_kg > 0.0)) {
      fail(link_element(moving.name), "has a total mass of " + format_number(total.mass_kg) + " kg",
           "a moving link with a mass > 0");
    }
    total.com_m /= total.mass_kg;
    for (const PointInertia& part : parts) {
      total.inertia_kg_m2 += part.inertia_kg_m2 + part.mass_kg * in_plane(part.com_m - total.com_m).squaredNorm();
    }
    return total;
  }

  const urdf::ModelInterface& model_;
  std::string source_;
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d forward_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitY();
  mutable std::map<std::string, Eigen::Isometry3d> poses_;
};

}  // namespace

namespace detail {
void require_segments(const UrdfLeg& leg, int n) {
  if (static_cast<int>(leg.links.size()) != n) {
    throw InputError("robot.urdf_joints", std::to_string(leg.links.size()) + " joints",
                     std::to_string(n) + " joints for this leg");
  }
}
}  // namespace detail

UrdfLeg import_urdf_leg_text(std::string_view xml, const std::string& source,
                             const std::vector<std::string>& joints_body_down, const std::string& tip_link) {
  urdf::ModelInterfaceSharedPtr model;
  {
    CapturedLog log;
    model = urdf::parseURDF(std::string(xml));
    // urdfdom logs some errors and goes on: an <inertial> whose mass, origin or inertia is not a number ("nan",
    // "abc") is logged and kept with zeros, which would make a link massless without a word. Any error it logs
    // refuses the file.
    if (!model || !log.first_error().empty()) {
      throw InputError(source + ": not a valid URDF" + (log.first_error().empty() ? "" : " (" + log.first_error() + ")") +
                       "; expected a <robot> description urdfdom can parse");
    }
  }
  return Importer(*model, source).run(joints_body_down, tip_link);
}

UrdfLeg import_urdf_leg(const std::filesystem::path& path, const std::vector<std::string>& joints_body_down,
                        const std::string& tip_link) {
  constexpr std::uintmax_t kMaxBytes = 16u << 20;  // a whole robot's description is well under a megabyte
  std::string why;
  const std::optional<std::string> text = read_input_file(path, kMaxBytes, why);
  if (!text) throw InputError("robot.urdf", path.string(), "a readable URDF file of at most 16 MiB; " + why);
  return import_urdf_leg_text(*text, path.string(), joints_body_down, tip_link);
}

}  // namespace seareq::io
