// The two passes of a spatial linkage (linkage.hpp's derive_spatial), and what the first leaves
// for the second. spatial_placement.cpp chooses the spanning tree, declares the joints'
// freedoms as quantities, composes each link's pose along the tree and writes one loop's
// equations per joint off it; spatial_velocity.cpp derives L from the joints' twists.
#pragma once

#include <map>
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

/// An S-S coupler (a link whose only joints are two spherical ones), replaced by the distance
/// between the centres of its two joints.
struct Coupler {
  int link = -1;
  int joints[2] = {-1, -1};
  PointRef ends[2];  // each joint's point on the link at the coupler's other end
  ex length_squared;
};

/// The world coordinates of a point whose velocity is an input or an output, as quantities.
struct PointSymbols {
  int link = -1;
  Vec3 at;
};

/// What placing a spatial linkage leaves for its velocity pass.
struct Placement {
  const Linkage* linkage = nullptr;
  std::vector<bool> in_tree, removed_joint;        // per joint (removed: an S-S coupler's)
  std::vector<TreeEdge> tree;                      // per link
  std::vector<int> order;                          // links in tree order, the ground first
  std::vector<rigid::Motion> pose;                 // per link
  std::vector<rigid::Motion> middle;               // per universal tree joint: between its turns
  std::vector<std::vector<int>> freedom_quantity;  // per joint, per freedom: quantity, or -1
  std::vector<Coupler> couplers;
  std::vector<int> coupler_loop;               // per coupler, the number of its loop
  std::map<int, int> loop_of;                  // per joint off the tree, the number of its loop
  std::map<std::string, PointSymbols> points;  // by point name
  VariableSet variables;                       // the configuration symbols

  int ground() const;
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
