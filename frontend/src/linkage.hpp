// Pass 3 for links and joints: the loop-closure equations from the joint graph (a spanning tree
// and one vector loop per independent cycle) and the velocity matrix from twist loop equations
// over the joint rates. The resolver has already turned names into indices and numbers into
// expressions in the parameters.
#pragma once

#include <string>
#include <vector>

#include "singc/ir.hpp"

namespace singc::linkage {

struct Point {
  std::string name;
  GiNaC::ex x, y;  // in the link's own frame (the world frame for the ground)
  SourceLocation location;
};

struct Link {
  std::string name;
  bool ground = false;
  std::vector<Point> points;
  SourceLocation location;
};

struct PointRef {
  int link = -1;
  int point = -1;
};

enum class JointKind { revolute, prismatic };

/// A joint moves its second link relative to its first: a revolute turns it about the shared
/// point (rate: the relative angle's derivative), a prismatic slides the second point along
/// the line through the first with direction (dx, dy) in the first link's frame (rate: the
/// slide's derivative), the two links keeping the same orientation.
struct Joint {
  std::string name;
  JointKind kind = JointKind::revolute;
  PointRef first, second;
  GiNaC::ex dx, dy, lo, hi;  // prismatic only
  SourceLocation location;
};

enum class VelocityKind { joint_rate, angular_velocity, point_velocity };

/// An input or an output: a joint's rate, a link's angular velocity or a point's velocity
/// (two components).
struct Velocity {
  VelocityKind kind;
  int index = -1;  // the joint, or the link
  int point = -1;  // for a point velocity
  SourceLocation location;
};

struct Linkage {
  std::vector<Link> links;  // the ground is one of them
  std::vector<Joint> joints;
  std::vector<Velocity> inputs, outputs;
};

/// Fills the mechanism's quantities (one angle per link orientation, one coordinate per
/// prismatic slide and per point-velocity component), configuration variables, constraints
/// and velocity matrix. Throws CompileError for a disconnected mechanism.
void derive(const Linkage& linkage, ir::Mechanism& mechanism);

/// The mobility at an assembled configuration found by Newton's method from seeded random
/// starts: the dimension of the kernel of L there. Throws CompileError when no start assembles
/// the mechanism.
int mobility(const ir::Mechanism& mechanism);

}  // namespace singc::linkage
