// The syntax tree of a .sym file, exactly as written: names are not resolved yet, and every node
// keeps its source location so that later passes can point at the offending text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singc/diagnostic.hpp"

namespace singc::ast {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  // tuple: `(a, b, ...)`, a column vector of its operands (vectors among them are spliced in).
  enum class Kind { number, name, negate, add, subtract, multiply, divide, power, call, tuple };
  Kind kind;
  SourceLocation location;
  double value = 0.0;             // number (already in radians when written with `deg`)
  std::string text;               // name, or function name of a call, or the number as written
  std::vector<ExprPtr> operands;  // children, left to right
};

/// `[lo, hi]`, shared by every name of a declaration list.
struct Range {
  ExprPtr lo, hi;
  SourceLocation location;
};

struct ParameterDecl {
  std::string name;
  SourceLocation location;
  ExprPtr value;
};

enum class QuantityKind { coordinate, angle };

struct QuantityDecl {
  std::string name;
  SourceLocation location;
  QuantityKind kind;
  std::shared_ptr<const Range> range;  // null: none written (angles default to the circle)
};

struct ConstraintDecl {
  ExprPtr lhs, rhs;
  SourceLocation location;
  std::string text;  // the equation as written, for comments and --emit-equations
};

/// `vector NAME = EXPR` or `matrix NAME = EXPR`: a named value that later expressions use.
struct DefinitionDecl {
  enum class Kind { vector, matrix };
  Kind kind;
  std::string name;
  SourceLocation location;
  ExprPtr value;
};

/// `singular NAME`: the set where the matrix NAME is rank deficient.
struct SingularDecl {
  std::string matrix;
  SourceLocation location;
};

/// One item of an `input` or `output` list: a coordinate or angle name (equation level), or
/// for a linkage `rate(JOINT)`, `omega(LINK)`, `velocity(LINK.POINT)` or `twist(LINK)`.
struct RoleDecl {
  enum class Kind { name, rate, omega, velocity, twist };
  Kind kind = Kind::name;
  std::string name;   // the quantity, joint or link
  std::string point;  // for velocity(LINK.POINT)
  SourceLocation location;
};

/// `P = (x, y)` or `P = (x, y, z)` in a link's own frame (in the world frame for the ground).
struct PointDecl {
  std::string name;
  SourceLocation location;
  std::vector<ExprPtr> coordinates;  // two in a planar linkage, three in a spatial one
};

/// `ground NAME: ...` or `link NAME: ...`: points, and `axis NAME = (x, y, z)` directions.
struct LinkDecl {
  std::string name;
  SourceLocation location;
  bool ground = false;
  bool binary = false;  // `link NAME: P, Q length L`: P at the origin, Q on the x axis
  std::vector<PointDecl> points;
  std::vector<PointDecl> axes;
};

/// `LINK.POINT` in a joint (or `LINK.AXIS` where a joint names an axis).
struct PointRef {
  std::string link, point;
  SourceLocation location;
};

/// A joint's direction: a vector written in place, `(x, y[, z])`, or a link's named axis.
struct AxisDecl {
  std::vector<ExprPtr> components;  // empty when `named` is used
  PointRef named;
  SourceLocation location;
};

/// The three names a free joint gives its position or orientation, each with the range written
/// after it or after the names that follow it: `x, y in [-1, 1], z in [0, 2]`.
struct NamedFreedoms {
  std::vector<std::string> names;
  std::vector<SourceLocation> locations;
  std::vector<std::shared_ptr<const Range>> ranges;  // per name; null: none written
};

/// A joint between two links, at point `first` of the first and `second` of the second:
///   revolute NAME: A.P, B.Q [about AXIS] [in [lo, hi]]
///   prismatic NAME: A.P, B.Q along AXIS in [lo, hi]
///   cylindrical NAME: A.P, B.Q along AXIS in [lo, hi] [angle in [lo, hi]]
///   universal NAME: A.P, B.Q about AXIS [in [lo, hi]], AXIS [in [lo, hi]]
///   spherical NAME: A.P, B.Q
///   free NAME: A.P, B.Q position X, Y, Z in [lo, hi] orientation PHI, THETA, PSI [in [lo, hi]]
///   (each name of position and orientation may have a range of its own)
struct JointDecl {
  enum class Kind { revolute, prismatic, cylindrical, universal, spherical, free };
  Kind kind;
  std::string name;
  SourceLocation location;
  PointRef first, second;
  std::vector<AxisDecl> axes;  // revolute (none in a planar file), prismatic, cylindrical: one;
                               // universal: two
  // Per axis, its range (null: none written); a cylindrical joint's second is its angle's.
  std::vector<std::shared_ptr<const Range>> ranges;
  NamedFreedoms position, orientation;  // free joints only
};

/// `robot "FILE.urdf"`: a URDF tree whose links and joints the file's own build on.
struct RobotDecl {
  std::string path;  // as written, relative to the .sym file's folder
  SourceLocation location;
};

/// `point LINK.NAME = (x, y, z)` or `axis LINK.NAME = (...)`: a point or an axis added to a
/// link declared elsewhere (a URDF link's, in its URDF frame).
struct ExtraPointDecl {
  PointRef where;  // the link and the new name
  bool axis = false;
  std::vector<ExprPtr> coordinates;
};

struct Mechanism {
  std::string file;
  std::string name;  // empty when there is no `mechanism` line
  SourceLocation name_location;
  std::vector<ParameterDecl> parameters;
  std::vector<QuantityDecl> quantities;
  std::vector<DefinitionDecl> definitions;
  std::vector<ConstraintDecl> constraints;
  std::vector<SingularDecl> singular;
  std::vector<RoleDecl> inputs, outputs;
  std::vector<LinkDecl> links;  // the ground among them
  std::vector<JointDecl> joints;
  std::vector<RobotDecl> robots;  // at most one is allowed; the resolver says so
  std::vector<ExtraPointDecl> extra_points;

  /// Whether the file describes links and joints rather than equations.
  bool is_linkage() const {
    return !links.empty() || !joints.empty() || !robots.empty() || !extra_points.empty();
  }
};

}  // namespace singc::ast
