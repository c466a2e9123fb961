#pragma once
// URDF import (docs/method.md §4, docs/config.md `[robot] urdf`): turns the body-down tree of a robot
// description into the stance chain of leg::ChainModel, pinned at the paw, with the links numbered from the
// ground up (docs/method.md §4's convention). It translates and does not simulate, as Pinocchio's URDF
// parser does: it reads the tree at the URDF's zero configuration and
//
//   - takes the leg's plane normal from the first joint's axis (every joint axis must be parallel to it, and
//     horizontal: the plane holds gravity, the root frame's −z), and seareq's x (forward) as the root frame's
//     x projected on the plane, y as its z (up);
//   - projects the joint origins and the tip link's origin on that plane: segment k runs from the joint (or,
//     for the lowest segment, the tip) below it to the joint above it, its length the projected distance;
//   - lumps into the link each joint moves every link hanging from it through fixed joints (mass, COM, and
//     the parallel-axis inertia about the plane normal), then writes the COM as (along, across) the segment.
//
// The body is not read from the URDF: its mass is the config's (a quadruped's trunk is shared by its legs).
// Errors throw seareq::InputError, one line, naming the file and the URDF element: a joint or link not found,
// a joint that is not revolute or continuous, a joint not hanging from the one above it through fixed joints,
// axes not parallel (a non-planar leg) or not horizontal, a moving link with no <inertial>, a tip not fixed
// below the last joint or on its axis, another moving joint hanging from the leg, or a segment whose mass,
// COM or inertia the chain does not accept.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "seareq/leg/chain.hpp"

namespace seareq::io {

// Where one segment of the stance chain came from.
struct UrdfSegment {
  std::string joint;                      // the URDF joint that moves it (at its upper end in the stance chain)
  std::vector<std::string> links;         // the URDF links lumped into it, the moving one first
  double reference_angle_rad = 0.0;       // its absolute angle φ at the URDF's zero configuration
};

// The imported leg: segments from the ground up, as leg::make_chain takes them.
struct UrdfLeg {
  std::vector<leg::Link> links;           // [0] is the segment from the tip to the lowest joint
  std::vector<UrdfSegment> segments;      // the same order
  Eigen::Vector3d plane_normal;           // seareq's +z (out of the plane) in the URDF's root frame
  Eigen::Vector3d forward;                // seareq's +x in the root frame
  Eigen::Vector3d up;                     // seareq's +y in the root frame
};

// Parses the URDF file and imports the leg whose revolute (or continuous) joints are joints_body_down (from the
// body down: hip, knee[, ankle]) and whose contact point is the origin of tip_link. Throws InputError.
UrdfLeg import_urdf_leg(const std::filesystem::path& path, const std::vector<std::string>& joints_body_down,
                        const std::string& tip_link);

// The same from URDF text; source names it in the messages.
UrdfLeg import_urdf_leg_text(std::string_view xml, const std::string& source,
                             const std::vector<std::string>& joints_body_down, const std::string& tip_link);

namespace detail {
// Throws InputError unless the leg has n segments (used by make_urdf_chain).
void require_segments(const UrdfLeg& leg, int n);
}  // namespace detail

// The chain of an imported leg with N segments and the config's body and gravity. Throws InputError (key
// "robot.urdf_joints") if the leg does not have N segments, or what leg::make_chain throws.
template <int N>
leg::ChainModel<N> make_urdf_chain(const UrdfLeg& leg, double body_mass_kg, double gravity_m_s2) {
  detail::require_segments(leg, N);
  std::array<leg::Link, N> links;
  for (int k = 0; k < N; ++k) links[k] = leg.links[k];
  return leg::make_chain<N>(links, body_mass_kg, gravity_m_s2);
}

}  // namespace seareq::io
