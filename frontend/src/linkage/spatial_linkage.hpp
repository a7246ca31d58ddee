// The two passes of a spatial linkage (linkage.hpp's derive_spatial), and what the first leaves
// for the second. spatial_placement.cpp chooses the spanning tree, declares the joints'
// freedoms as quantities, composes each link's pose along the tree and writes one loop's
// equations per joint off it; spatial_velocity.cpp derives L from the joints' twists.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "linkage/linkage.hpp"
#include "linkage/rigid_motion.hpp"

namespace singc::linkage::spatial {

using GiNaC::ex;
using VariableSet = std::set<ex, GiNaC::ex_is_less>;

/// How the spanning tree reaches a link: through `joint` from `parent`; `forward` when the
/// parent is the joint's first link (the joint moves the child as written).
struct TreeEdge {
  int joint = -1;
  int parent = -1;
  bool forward = true;
};

/// A leg whose joints only keep its two ends at a distance, replaced by that distance: an S-S
/// coupler (one link between two spherical joints), or a chain ground -U or S- link -P- link -S-
/// link whose prismatic joint sets the distance (method.md section 9). Its links and joints
/// leave the tree; the prismatic joint's slide stays a quantity, its rate a column.
struct Leg {
  std::vector<int> links;   // the leg's own links, from the first end
  std::vector<int> joints;  // from the first end: 2 for a coupler, 3 for a U-P-S or S-P-S leg
  PointRef ends[2];         // each end joint's point on the link outside the leg
  /// The distance between the ends is rho = offset + slope * P, P the prismatic joint's slide
  /// (a coupler: rho^2 = length_squared, no slide).
  int prismatic = -1;
  ex offset, slope;
  ex length;  // rho in the slide's symbol (pass 1 sets it)
  ex length_squared;
  /// A U joint at the first end: its axis fixed in the first end's link, and the cosines of the
  /// angle between that axis and the leg that its other axis's range allows (nullopt: no bound).
  int universal = -1;
  Vec3 fixed_axis;
  std::optional<double> cos_lowest, cos_highest;  // cos of the largest and smallest angle
  bool can_lock = false;  // the leg can lie along the fixed axis (the U's gimbal lock)
  std::string kind;       // "S-S", "S-P-S", "U-P-S"
};

/// The world coordinates of a point whose velocity is an input or an output, as quantities.
struct PointSymbols {
  int link = -1;
  Vec3 at;
};

/// What placing a spatial linkage leaves for its velocity pass.
struct Placement {
  const Linkage* linkage = nullptr;
  std::vector<bool> in_tree, removed_joint;        // per joint (removed: a leg's)
  std::vector<TreeEdge> tree;                      // per link
  std::vector<int> order;                          // links in tree order, the ground first
  std::vector<rigid::Motion> pose;                 // per link
  std::vector<rigid::Motion> middle;               // per universal tree joint: between its turns
  std::vector<std::vector<int>> freedom_quantity;  // per joint, per freedom: quantity, or -1
  std::vector<Leg> legs;
  std::vector<int> leg_loop;                   // per leg, the number of its loop
  std::vector<bool> leg_slide;                 // per joint: a reduced leg's prismatic joint
  std::map<int, int> loop_of;                  // per joint off the tree, the number of its loop
  std::map<std::string, PointSymbols> points;  // by point name
  VariableSet variables;                       // the configuration symbols

  int ground() const;
  /// Whether a joint's rates are gone with its leg (a reduced leg's slide keeps its rate).
  bool rates_removed(int joint) const { return removed_joint[joint] && !leg_slide[joint]; }
  /// A point of a link in the link's frame, and in the world.
  Vec3 local(const PointRef& r) const;
  Vec3 world(const PointRef& r) const;
  Vec3 world(int link, const Vec3& p) const;
  Vec3 unit_axis(int joint, int axis) const;
  std::size_t term_count(const ex& e) const;
  std::size_t term_count(const Vec3& v) const;
  std::size_t term_count(const rigid::Twist& t) const;
  bool depends_on_variables(const ex& e) const;
};

/// The number of monomials in the variables: what an expression costs the quadratic form
/// (coefficients in the parameters are free).
std::size_t term_count(const ex& e, const VariableSet& variables);
bool depends_on(const ex& e, const VariableSet& variables);

/// Pass 1: the tree, the quantities, the poses and the loop equations; records the joint that
/// closes each loop in `derivation`.
Placement place(const Linkage& linkage, ir::Mechanism& mechanism, const SpatialOptions& options,
                Derivation& derivation);

/// Pass 2: the velocity matrix, and the roles of the quantities whose rates are velocities.
void derive_velocities(const Placement& placement, ir::Mechanism& mechanism);

}  // namespace singc::linkage::spatial
