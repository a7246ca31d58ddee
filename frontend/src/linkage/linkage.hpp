// Pass 3 for links and joints: the loop-closure equations from the joint graph (a spanning tree
// and one loop per independent cycle) and the velocity matrix from twist loop equations over
// the joint rates. The resolver has already turned names into indices and numbers into
// expressions in the parameters. Planar linkages (planar_linkage.cpp) keep one angle per link;
// spatial ones (spatial_linkage.cpp) compose each link's pose from joint variables along the
// tree. Both fill the same IR.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "singc/ir.hpp"

namespace singc::linkage {

/// A position or direction in a link's frame, in the parameters; z is 0 in a planar linkage.
using Vec3 = std::array<GiNaC::ex, 3>;

/// A named point or axis of a link, in the link's own frame (the world frame for the ground).
struct Point {
  std::string name;
  Vec3 at;
  SourceLocation location;
};

struct Link {
  std::string name;
  bool ground = false;
  std::vector<Point> points;
  std::vector<Point> axes;
  SourceLocation location;
  /// The point, in the link's frame, whose velocity is the linear part of twist(LINK): the
  /// frame's origin, or for a link read from a URDF file its URDF frame's origin.
  Vec3 origin{0, 0, 0};
};

struct PointRef {
  int link = -1;
  int point = -1;
};

enum class JointKind { revolute, prismatic, cylindrical, universal, spherical, free, fixed };

/// One freedom of a joint as a quantity: an angle or a slide, with its range.
struct Freedom {
  std::string name;  // the quantity's name: "J", "U.1", "S.phi", or a free joint's own names
  QuantityKind kind = QuantityKind::angle;
  GiNaC::ex lo, hi;      // radians for angles; the full circle when no range was written
  bool limited = false;  // a range was written
  SourceLocation location;
};

/// A joint of one freedom whose value follows another's (a URDF <mimic>): multiplier * the
/// leader's + offset. It has no quantity and no column of its own: its twist enters L times the
/// multiplier in the leader's column. Both are revolute or both prismatic, on the tree.
struct Follow {
  int joint = -1;            // the leader
  GiNaC::ex multiplier = 1;  // a whole number for angles: cos and sin stay polynomial
  GiNaC::ex offset = 0;
  /// For angles, the offset's cosine and sine, exactly on the unit circle (urdf_frames.hpp), so
  /// that the follower's turn is a rotation.
  GiNaC::ex cos_offset = 1, sin_offset = 0;
};

/// A joint moves its second link relative to its first, about or along its axes, written in the
/// first link's frame. In a spatial linkage the two links' frames are parallel where the joint's
/// variables are all 0, so an axis has the same coordinates in either link's frame:
/// - revolute: turns about the axis through the first point (planar: about z);
/// - prismatic: slides the second point along the axis through the first (the slide is in
///   units of the axis as written), the links keeping their orientation;
/// - cylindrical: both, on one axis; universal: turns about the first axis (fixed in the first
///   link), then about the second (fixed in the second link), both through the point;
/// - spherical: turns by Rz(phi) Ry(theta) Rx(psi) about the point;
/// - free: moves the second point by (x, y, z) from the first and turns by Rz Ry Rx;
/// - fixed: welds the two links (a URDF's fixed joint), the second point at the first.
/// Freedoms, in order: revolute angle; prismatic slide; cylindrical angle, slide; universal
/// two angles; spherical phi, theta, psi; free x, y, z, phi, theta, psi; fixed none.
struct Joint {
  std::string name;
  JointKind kind = JointKind::revolute;
  PointRef first, second;
  std::vector<Vec3> axes;  // as written (a planar prismatic's (dx, dy) has z = 0)
  std::vector<Freedom> freedoms;
  SourceLocation location;
  std::optional<Follow> follows;
};

/// The number of rates (columns of L) a joint of this kind has.
int rate_count(JointKind kind);

enum class VelocityKind { joint_rate, angular_velocity, point_velocity, twist };

/// An input or an output: a joint's rates, a link's angular velocity, a point's velocity, or a
/// link's twist (its angular velocity and the velocity of its frame's origin).
struct Velocity {
  VelocityKind kind = VelocityKind::joint_rate;
  int index = -1;  // the joint, or the link
  int point = -1;  // for a point velocity
  SourceLocation location;
  /// Of a twist, the components that are velocities, 0 to 5 for wx, wy, wz, vx, vy, vz in
  /// order (an arm of fewer than six joints has fewer outputs); empty: all six.
  std::vector<int> parts;
};

struct Linkage {
  bool spatial = false;     // points are 3-D and joints have axes
  std::vector<Link> links;  // the ground is one of them
  std::vector<Joint> joints;
  std::vector<Velocity> inputs, outputs;
  /// The URDF file the links and joints came from (empty: a .sym file's own), and one line per
  /// joint read from it (see ir::Mechanism::reading).
  std::string read_from;
  std::vector<std::string> reading;
};

/// What the derivation tells the checks that follow it: the joint that closes each loop, in
/// the order of the loops.
struct Derivation {
  std::vector<int> loop_joints;
};

/// The parameter symbols of the quantities a slice fixes (`singc --fix`), by name.
using Fixed = std::map<std::string, GiNaC::realsymbol>;

struct SpatialOptions {
  /// A spatial linkage writes these quantities' values in their parameters already (their
  /// quantities are declared, for the slice pass to remove), so that its choices of
  /// expressions (which side of a loop, which reference point) are made for the slice.
  Fixed fixed;
  /// Each moving link's rotation matrix and origin as coordinates, tied to its parent's and its
  /// joint's by equations, instead of poses composed along the tree (LinkFrames::variables).
  bool frame_variables = false;
  /// Every leg's joints as they are written, instead of each distance leg reduced to the
  /// distance between its ends (LegForm::full).
  bool full_legs = false;
};

/// Fills the mechanism's quantities, configuration variables, constraints and velocity matrix,
/// by planar_linkage.cpp or spatial_linkage.cpp. Throws CompileError for a disconnected
/// mechanism.
Derivation derive(const Linkage& linkage, ir::Mechanism& mechanism,
                  const SpatialOptions& options = {});
Derivation derive_planar(const Linkage& linkage, ir::Mechanism& mechanism);
Derivation derive_spatial(const Linkage& linkage, ir::Mechanism& mechanism,
                          const SpatialOptions& options);

/// The linkage's drawing (ir::Drawing) with each point where `world` puts it; a point `world`
/// has no place for (nullopt) is left out.
ir::Drawing drawing_of(const Linkage& linkage,
                       const std::function<std::optional<Vec3>(const PointRef&)>& world);

/// Appends a passive quantity to the mechanism and returns its index.
int add_quantity(ir::Mechanism& m, const std::string& name, QuantityKind kind, const GiNaC::ex& lo,
                 const GiNaC::ex& hi, const SourceLocation& at);
/// Appends a configuration variable of `quantity` and returns its symbol.
GiNaC::ex add_variable(ir::Mechanism& m, const std::string& name, VariableKind kind, int quantity);
/// Gives each input's and output's quantities (those whose derivatives are its rates) their
/// role.
void assign_roles(const Linkage& l, ir::Mechanism& m,
                  const std::function<std::vector<int>(const Velocity&)>& quantities_of);

/// Gives L's columns from `first` on the quantities whose derivatives they are, when there is
/// one per column (a slice that fixes one locks the column for `workspace`).
void set_column_quantities(ir::VelocityMatrix& L, std::size_t first,
                           const std::vector<int>& quantities);

/// Whether an angle freedom's range is the whole circle or more: no limit then.
bool turns_all_round(const ir::Mechanism& m, const Freedom& f);

/// The limit of an angle freedom of `joint` at (cos t, sin t) = (c, s), or of a slide at d,
/// with its rate on L's `column` (see ir::JointLimit); `in_range` when the freedom is a
/// quantity, whose range bounds it already.
ir::JointLimit angle_limit(const ir::Mechanism& m, const Freedom& f, const GiNaC::ex& c,
                           const GiNaC::ex& s, int column, bool in_range);
ir::JointLimit slide_limit(const ir::Mechanism& m, const Freedom& f, const GiNaC::ex& d,
                           int column);

/// What L is at generic assembled configurations, found by Newton's method from seeded random
/// starts: the dimension of its kernel (the mobility) and the ranks of the blocks the method
/// needs to be generically full.
struct Assembly {
  int mobility = 0;
  int loop_rows = 0, loop_rank = 0;  // the rows of the loop twist equations, and their rank
  int first_dependent_loop = -1;     // the first loop whose rows depend on the earlier ones
  std::vector<int> idle_columns;     // passive columns that move with inputs and outputs locked
  bool forward_everywhere = false;   // L_I rank deficient (with inputs locked, still moves)
  bool inverse_everywhere = false;   // L_O rank deficient
};

/// Throws CompileError when no start assembles the mechanism. Where the blocks are deficient at
/// every configuration tried (two), they are reported deficient.
Assembly assemble(const ir::Mechanism& mechanism);

}  // namespace singc::linkage
