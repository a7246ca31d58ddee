// Reading a robot's URDF file (tinyxml2) into the spatial linkage IR of linkage.hpp, as a .sym
// file of links and joints would give it: each link written in its home pose (every joint at
// 0) in the world, so that each joint's point and axis read the same in both its links.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "linkage/linkage.hpp"
#include "linkage/rigid_motion.hpp"

namespace singc::urdf {

/// A URDF tree, or the chain of it from a root link to a tip link.
struct Robot {
  std::string name;          // the robot's name, made a C identifier
  linkage::Linkage linkage;  // spatial; the root link is the ground
  /// Each link's URDF frame at home (every joint at 0), in the world, which is the frame of the
  /// chain's root link: a point or an axis given in a link's frame is where this motion puts
  /// it, and the tip's twist is in the root's frame.
  std::map<std::string, rigid::Motion> home;
  /// One line per joint: what was read and where it is at home (for --emit-equations).
  std::vector<std::string> description;
  /// Each joint's name as the file writes it -> the identifier that names it (see read_robot).
  std::map<std::string, std::string> joint_names;
  /// Each joint that follows another by <mimic> -> the joint it follows (identifiers): it has
  /// no quantity of its own.
  std::map<std::string, std::string> followers;
};

/// Which part of the tree to read: the chain from `root` (empty: the tree's root) to `tip`, or
/// the whole tree when `tip` is empty; `parts`, the components of the tip's twist that are the
/// chain's outputs (0 to 5 for wx ... vz; empty: all six).
struct Selection {
  std::string root, tip;
  std::vector<int> parts;
};

/// Reads the file. Links get a point "origin" (the URDF frame's origin, also their twist's
/// reference point) and one point per joint they have, named after it; joints are named as
/// in the file, their freedoms too (a revolute joint's angle is its name), and links and joints
/// each keep their names in a namespace of their own, as in URDF, where a name is an
/// identifier: other names are made identifiers (names.hpp's IdentifierMap). Fixed joints weld
/// their links; revolute, continuous and prismatic joints move, a <mimic> one as the joint it
/// follows when that joint is read too. The chain's inputs are its joints' rates (but a
/// follower's) and its output the tip's twist; the whole tree has none. What is off the chain
/// (a floating base, a gripper's mimic fingers) is not read beyond its frame. Throws
/// CompileError at the element at fault (FILE:LINE) for a file that is not URDF, or that singc
/// cannot take.
Robot read_robot(const std::string& path, const Selection& selection);
/// The same, of a file's text given in memory (errors name `path`).
Robot read_robot_text(std::string_view text, const std::string& path, const Selection& selection);

}  // namespace singc::urdf
