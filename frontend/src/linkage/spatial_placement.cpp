// Pass 1 of a spatial linkage: the spanning tree, the quantities, the poses and the loop
// equations (see linkage.hpp and spatial_linkage.hpp).
//
// The joint graph's spanning tree prefers the joints that are cheapest to walk through (free,
// prismatic and revolute joints first) and leaves the ones that are cheapest to close off it
// (a spherical joint closes with three point equations and no variable of its own). Every tree
// joint's freedoms are quantities; each link's pose is composed from them along the tree
// (rigid_motion.hpp keeps it multilinear). Each joint off the tree closes one loop: its points
// coincide and its axes agree, and its slides, if it has any, are quantities too.
//
// One rule removes an idle freedom: a binary link between two spherical joints (an S-S coupler)
// spins about the line through their centres without moving anything, so RPM would be
// everywhere. Such a coupler is replaced by the constraint that keeps the two centres at its
// length, whose velocity row is d . (v_B - v_A) = 0 with d the line between them.
#include <algorithm>
#include <map>
#include <numeric>
#include <queue>
#include <set>

#include "linkage/spatial_linkage.hpp"

namespace singc::linkage::spatial {

using rigid::operator+;
using rigid::operator-;
using rigid::operator*;

std::size_t term_count(const ex& e, const VariableSet& variables) {
  const ex x = e.expand();
  if (x.is_zero()) return 0;
  std::set<ex, GiNaC::ex_is_less> monomials;
  auto add = [&](const ex& term) {
    ex monomial = 1;
    const bool product = GiNaC::is_a<GiNaC::mul>(term);
    for (std::size_t i = 0; i < (product ? term.nops() : 1); ++i) {
      const ex factor = product ? term.op(i) : term;
      const ex base = GiNaC::is_a<GiNaC::power>(factor) ? factor.op(0) : factor;
      if (variables.count(base)) monomial *= factor;
    }
    monomials.insert(monomial);
  };
  if (GiNaC::is_a<GiNaC::add>(x)) {
    for (std::size_t i = 0; i < x.nops(); ++i) add(x.op(i));
  } else {
    add(x);
  }
  return monomials.size();
}

bool depends_on(const ex& e, const VariableSet& variables) {
  for (const ex& v : variables)
    if (e.has(v)) return true;
  return false;
}

int Placement::ground() const {
  for (std::size_t k = 0; k < linkage->links.size(); ++k)
    if (linkage->links[k].ground) return int(k);
  throw std::logic_error("internal error: no ground");
}
Vec3 Placement::local(const PointRef& r) const {
  return linkage->links[r.link].points[r.point].at;
}
Vec3 Placement::world(const PointRef& r) const {
  return world(r.link, local(r));
}
Vec3 Placement::world(int link, const Vec3& p) const {
  return rigid::expanded(pose[link].t + pose[link].R * p);
}
Vec3 Placement::unit_axis(int joint, int axis) const {
  return rigid::normalized(linkage->joints[joint].axes[axis]);
}
std::size_t Placement::term_count(const ex& e) const {
  return spatial::term_count(e, variables);
}
std::size_t Placement::term_count(const Vec3& v) const {
  return term_count(v[0]) + term_count(v[1]) + term_count(v[2]);
}
std::size_t Placement::term_count(const rigid::Twist& t) const {
  return term_count(t.w) + term_count(t.v);
}
bool Placement::depends_on_variables(const ex& e) const {
  return depends_on(e, variables);
}

namespace {

using rigid::Mat3;
using rigid::Motion;

/// How costly a joint is on the tree, in its freedoms, against how costly it is to close:
/// lower weights go on the tree first. A joint with a limit prefers the tree, where its
/// freedoms are quantities that can carry the limit.
int tree_weight(const Joint& j) {
  const bool limited =
      std::any_of(j.freedoms.begin(), j.freedoms.end(), [](const Freedom& f) { return f.limited; });
  int weight = 0;
  switch (j.kind) {
    case JointKind::fixed:  // a weld: always walked through, never closed
      weight = -2;
      break;
    case JointKind::free:
      weight = 0;
      break;
    case JointKind::prismatic:
    case JointKind::revolute:
      weight = 2;
      break;
    case JointKind::cylindrical:
    case JointKind::universal:
      weight = 4;
      break;
    case JointKind::spherical:
      weight = 6;
      break;
  }
  // A follower's angle is its leader's, which only a tree joint has as a quantity.
  return weight - (limited || j.follows ? 1 : 0);
}

/// A joint's freedom as symbols: a coordinate's value, or an angle's cosine and sine.
struct FreedomSymbols {
  ex value, c, s;
};

class Placer {
 public:
  Placer(const Linkage& linkage, ir::Mechanism& m, const SpatialOptions& options,
         Derivation& derivation)
      : l_(linkage),
        m_(m),
        fixed_(options.fixed),
        frame_variables_(options.frame_variables),
        derivation_(derivation) {}

  Placement run() {
    find_couplers();
    spanning_tree();
    declare_freedoms();
    place_links();
    loop_equations();
    point_quantities();
    Placement p;
    p.linkage = &l_;
    p.in_tree = std::move(in_tree_);
    p.removed_joint = std::move(removed_joint_);
    p.tree = std::move(tree_);
    p.order = std::move(order_);
    p.pose = std::move(pose_);
    p.middle = std::move(middle_);
    p.freedom_quantity = std::move(freedom_quantity_);
    p.couplers = std::move(couplers_);
    p.coupler_loop = std::move(coupler_loop_);
    p.loop_of = std::move(loop_of_);
    p.points = std::move(point_);
    p.variables = std::move(variable_set_);
    return p;
  }

 private:
  bool depends_on_variables(const ex& e) const { return depends_on(e, variable_set_); }

  // --- structure ---------------------------------------------------------------------------

  int ground() const {
    for (std::size_t k = 0; k < l_.links.size(); ++k)
      if (l_.links[k].ground) return int(k);
    throw std::logic_error("internal error: no ground");
  }

  std::vector<int> joints_of(int link) const {
    std::vector<int> out;
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (l_.joints[j].first.link == link || l_.joints[j].second.link == link)
        out.push_back(int(j));
    return out;
  }

  bool named_by_a_velocity(int link) const {
    for (const auto* list : {&l_.inputs, &l_.outputs})
      for (const Velocity& v : *list)
        if (v.kind != VelocityKind::joint_rate && v.index == link) return true;
    return false;
  }

  bool rate_is_named(int joint) const {
    for (const auto* list : {&l_.inputs, &l_.outputs})
      for (const Velocity& v : *list)
        if (v.kind == VelocityKind::joint_rate && v.index == joint) return true;
    return false;
  }

  /// Binary links between two spherical joints, whose spin about their line is idle.
  void find_couplers() {
    removed_joint_.assign(l_.joints.size(), false);
    removed_link_.assign(l_.links.size(), false);
    for (std::size_t k = 0; k < l_.links.size(); ++k) {
      if (l_.links[k].ground) continue;
      const std::vector<int> joints = joints_of(int(k));
      if (joints.size() != 2) continue;
      if (l_.joints[joints[0]].kind != JointKind::spherical ||
          l_.joints[joints[1]].kind != JointKind::spherical)
        continue;
      Coupler c;
      c.link = int(k);
      Vec3 centre[2];
      for (int e = 0; e < 2; ++e) {
        const Joint& j = l_.joints[joints[e]];
        c.joints[e] = joints[e];
        const bool first_here = j.first.link == int(k);
        c.ends[e] = first_here ? j.second : j.first;
        centre[e] = local(first_here ? j.first : j.second);
      }
      for (const int j : c.joints)
        if (rate_is_named(j))
          throw CompileError(
              velocity_location(j),
              "rate(" + l_.joints[j].name + ") of a spherical joint of the S-S coupler '" +
                  l_.links[k].name +
                  "': the coupler's spin is idle, so singc replaces it by the distance between "
                  "its centres and its joints' rates are not velocities of L");
      if (named_by_a_velocity(int(k)))
        throw CompileError(l_.links[k].location,
                           "link '" + l_.links[k].name +
                               "' is an S-S coupler, whose spin about the line of its spherical "
                               "joints is idle: its velocities are not determined (name a "
                               "velocity of another link)");
      const Vec3 d = centre[1] - centre[0];
      c.length_squared = rigid::dot(d, d).expand();
      for (const int j : c.joints) removed_joint_[j] = true;
      removed_link_[k] = true;
      couplers_.push_back(c);
    }
  }

  SourceLocation velocity_location(int joint) const {
    for (const auto* list : {&l_.inputs, &l_.outputs})
      for (const Velocity& v : *list)
        if (v.kind == VelocityKind::joint_rate && v.index == joint) return v.location;
    return l_.joints[joint].location;
  }

  int find(std::vector<int>& parent, int k) const {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  }

  /// Kruskal's spanning tree by tree_weight (ties in declaration order), then walked breadth
  /// first from the ground so that every parent is placed before its children.
  void spanning_tree() {
    std::vector<int> order(l_.joints.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return tree_weight(l_.joints[a]) < tree_weight(l_.joints[b]);
    });
    std::vector<int> component(l_.links.size());
    std::iota(component.begin(), component.end(), 0);
    in_tree_.assign(l_.joints.size(), false);
    for (const int j : order) {
      if (removed_joint_[j]) continue;
      const int a = find(component, l_.joints[j].first.link);
      const int b = find(component, l_.joints[j].second.link);
      if (a == b) continue;
      component[std::max(a, b)] = std::min(a, b);
      in_tree_[j] = true;
    }
    tree_.assign(l_.links.size(), {});
    std::vector<bool> reached(l_.links.size(), false);
    std::queue<int> queue;
    reached[ground()] = true;
    queue.push(ground());
    while (!queue.empty()) {
      const int k = queue.front();
      queue.pop();
      order_.push_back(k);
      for (std::size_t j = 0; j < l_.joints.size(); ++j) {
        if (!in_tree_[j]) continue;
        const Joint& joint = l_.joints[j];
        const bool forward = joint.first.link == k;
        const int other = forward ? joint.second.link : joint.first.link;
        if ((!forward && joint.second.link != k) || reached[other]) continue;
        reached[other] = true;
        tree_[other] = {int(j), k, forward};
        queue.push(other);
      }
    }
    for (std::size_t k = 0; k < l_.links.size(); ++k) {
      if (reached[k] || removed_link_[k]) continue;
      throw CompileError(
          l_.links[k].location,
          "link '" + l_.links[k].name + "' is not connected to the ground by any chain of joints");
    }
    for (const Coupler& c : couplers_)
      if (!reached[c.ends[0].link] || !reached[c.ends[1].link])
        throw CompileError(l_.links[c.link].location,
                           "the S-S coupler '" + l_.links[c.link].name +
                               "' must close a loop: without it, a link it joins is not "
                               "connected to the ground");
  }

  // --- configuration -----------------------------------------------------------------------

  int add_quantity(const std::string& name, QuantityKind kind, const ex& lo, const ex& hi,
                   const SourceLocation& at) {
    return linkage::add_quantity(m_, name, kind, lo, hi, at);
  }

  ex add_variable(const std::string& name, VariableKind kind, int quantity) {
    return linkage::add_variable(m_, name, kind, quantity);
  }

  /// Whether freedom k of joint j is a quantity: every freedom of a tree joint, and the slide
  /// of a prismatic or cylindrical joint that closes a loop.
  bool is_quantity(int j, std::size_t k) const {
    const Joint& joint = l_.joints[j];
    if (removed_joint_[j] || joint.follows) return false;
    if (in_tree_[j]) return true;
    return (joint.kind == JointKind::prismatic && k == 0) ||
           (joint.kind == JointKind::cylindrical && k == 1);
  }

  void declare_freedoms() {
    symbols_.assign(l_.joints.size(), {});
    freedom_quantity_.assign(l_.joints.size(), {});
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      const Joint& joint = l_.joints[j];
      if (!in_tree_[j] && !removed_joint_[j] && joint.kind == JointKind::free)
        throw CompileError(joint.location,
                           "free joint '" + joint.name +
                               "' closes a loop of free joints: a free joint names the pose of a "
                               "link, so it must be the only free joint on the links' path to "
                               "the ground");
      symbols_[j].resize(joint.freedoms.size());
      freedom_quantity_[j].assign(joint.freedoms.size(), -1);
      for (std::size_t k = 0; k < joint.freedoms.size(); ++k) {
        const Freedom& f = joint.freedoms[k];
        if (!is_quantity(int(j), k)) {
          if (f.limited)
            throw CompileError(f.location,
                               "joint '" + joint.name +
                                   "' closes a loop, so its angle is no "
                                   "quantity and cannot be limited; limit a joint of the "
                                   "spanning tree instead");
          continue;
        }
        const int q = add_quantity(f.name, f.kind, f.lo, f.hi, f.location);
        freedom_quantity_[j][k] = q;
        FreedomSymbols& symbols = symbols_[j][k];
        if (f.kind == QuantityKind::angle) {
          symbols.c = add_variable("cos(" + f.name + ")", VariableKind::cosine, q);
          symbols.s = add_variable("sin(" + f.name + ")", VariableKind::sine, q);
        } else {
          symbols.value = add_variable(f.name, VariableKind::coordinate, q);
        }
        if (const auto it = fixed_.find(f.name); it != fixed_.end())
          symbols = {it->second, GiNaC::cos(it->second), GiNaC::sin(it->second)};
      }
    }
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (l_.joints[j].follows) symbols_[j][0] = follower_symbols(int(j));
    for (const auto& v : m_.configuration) {
      variable_set_.insert(v.symbol);
    }
  }

  /// A follower's value from its leader's symbols: m v + o for a slide; for an angle, the
  /// cosine and sine of m t + o, (c + i s)^m turned by the offset, polynomial in c and s.
  FreedomSymbols follower_symbols(int j) const {
    const Joint& joint = l_.joints[j];
    const Follow& f = *joint.follows;
    if (!in_tree_[j])
      throw CompileError(joint.location, "joint '" + joint.name +
                                             "' follows another (<mimic>) but closes a loop: a "
                                             "follower must be on the linkage's spanning tree");
    const Joint& leader = l_.joints[f.joint];
    if (leader.follows || freedom_quantity_[f.joint].size() != 1 ||
        freedom_quantity_[f.joint][0] < 0)
      throw CompileError(joint.location, "joint '" + joint.name + "' follows '" + leader.name +
                                             "', which has no quantity of its own to follow");
    const FreedomSymbols& lead = symbols_[f.joint][0];
    if (joint.freedoms[0].kind == QuantityKind::coordinate)
      return {(f.multiplier * lead.value + f.offset).expand(), 0, 0};
    const int m = GiNaC::ex_to<GiNaC::numeric>(f.multiplier).to_int();
    const ex s = m < 0 ? -lead.s : lead.s;
    ex C = 1, S = 0;
    for (int k = 0; k < std::abs(m); ++k) {
      const ex next_c = (C * lead.c - S * s).expand();
      S = (S * lead.c + C * s).expand();
      C = next_c;
    }
    return {0, (C * f.cos_offset - S * f.sin_offset).expand(),
            (S * f.cos_offset + C * f.sin_offset).expand()};
  }

  Vec3 local(const PointRef& r) const { return l_.links[r.link].points[r.point].at; }
  Vec3 world(const PointRef& r) const { return world(r.link, local(r)); }
  Vec3 world(int link, const Vec3& p) const {
    return rigid::expanded(pose_[link].t + pose_[link].R * p);
  }

  Vec3 unit_axis(int joint, int axis) const {
    return rigid::normalized(l_.joints[joint].axes[axis]);
  }

  /// The turn about a joint's axis by the angle of one of its freedoms.
  Mat3 turn(int joint, int axis, int freedom) const {
    const FreedomSymbols& f = symbols_[joint][freedom];
    return rigid::rotation_about(unit_axis(joint, axis), f.c, f.s);
  }

  Mat3 euler(int joint, int first) const {
    const auto& f = symbols_[joint];
    return rigid::euler_zyx(f[first].c, f[first].s, f[first + 1].c, f[first + 1].s, f[first + 2].c,
                            f[first + 2].s);
  }

  /// The rotation of a tree joint's second link relative to its first.
  Mat3 rotation(int joint) const {
    switch (l_.joints[joint].kind) {
      case JointKind::revolute:
      case JointKind::cylindrical:
        return turn(joint, 0, 0);
      case JointKind::prismatic:
      case JointKind::fixed:
        return rigid::identity();
      case JointKind::universal:
        return rigid::expanded(turn(joint, 0, 0) * turn(joint, 1, 1));
      case JointKind::spherical:
        return euler(joint, 0);
      case JointKind::free:
        return euler(joint, 3);
    }
    return rigid::identity();
  }

  /// How far a joint moves its second point from its first, in the first link's frame.
  Vec3 shift(int joint) const {
    const Joint& j = l_.joints[joint];
    const auto& f = symbols_[joint];
    switch (j.kind) {
      case JointKind::prismatic:
        return rigid::expanded(f[0].value * j.axes[0]);
      case JointKind::cylindrical:
        return rigid::expanded(f[1].value * j.axes[0]);
      case JointKind::free:
        return {f[0].value, f[1].value, f[2].value};
      default:
        return {0, 0, 0};
    }
  }

  /// A bound on how far a joint moves its second point from its first.
  ex shift_bound(const Joint& j) const {
    auto magnitude = [](const Freedom& f) {
      return GiNaC::sqrt(GiNaC::pow(f.lo, 2)) + GiNaC::sqrt(GiNaC::pow(f.hi, 2));
    };
    auto length = [](const Vec3& v) { return GiNaC::sqrt(rigid::dot(v, v).expand()); };
    switch (j.kind) {
      case JointKind::prismatic:
        return magnitude(j.freedoms[0]) * length(j.axes[0]);
      case JointKind::cylindrical:
        return magnitude(j.freedoms[1]) * length(j.axes[0]);
      case JointKind::free:
        return magnitude(j.freedoms[0]) + magnitude(j.freedoms[1]) + magnitude(j.freedoms[2]);
      default:
        return 0;
    }
  }

  ex norm_of(const Vec3& v) const { return GiNaC::sqrt(rigid::dot(v, v).expand()); }

  /// Poses down the tree, with a bound on each link origin's distance from the world origin.
  void place_links() {
    pose_.assign(l_.links.size(), {});
    reach_.assign(l_.links.size(), 0);
    middle_.assign(l_.joints.size(), {});
    for (const int k : order_) {
      const TreeEdge& e = tree_[k];
      if (e.joint < 0) continue;  // the ground
      const Joint& j = l_.joints[e.joint];
      const Vec3 P = local(j.first), Q = local(j.second);
      const Motion& parent = pose_[e.parent];
      const Vec3 moved = shift(e.joint);
      const Mat3 turned = rotation(e.joint);
      pose_[k] =
          rigid::compose(parent, e.forward ? rigid::joint_motion(P, moved, turned, Q)
                                           : rigid::inverse_joint_motion(P, moved, turned, Q));
      if (j.kind == JointKind::universal) {
        // The frame between the two turns, reached from the parent's side, in which the centre
        // is at P and both axes have their written coordinates: the joint's twists.
        const Vec3 none{0, 0, 0};
        middle_[e.joint] =
            e.forward ? rigid::compose(parent, rigid::joint_motion(P, none, turn(e.joint, 0, 0), P))
                      : rigid::compose(
                            parent, rigid::inverse_joint_motion(P, none, turn(e.joint, 1, 1), Q));
      }
      reach_[k] = reach_[e.parent] + norm_of(P) + norm_of(Q) + shift_bound(j);
      if (frame_variables_) frame_as_variables(k);
    }
  }

  /// Replaces link k's rotation and origin by coordinates of their own ("k.r11" ... "k.r33" in
  /// [-1, 1], "k.x", "k.y", "k.z" within its reach), each tied to its composed expression by a
  /// constraint; entries that depend on no variable stay as they are.
  void frame_as_variables(int k) {
    Motion& pose = pose_[k];
    const std::string& name = l_.links[k].name;
    auto own = [&](ex& entry, const std::string& what, const ex& bound) {
      if (!depends_on_variables(entry)) return;
      const int q = add_quantity(name + "." + what, QuantityKind::coordinate, -bound, bound,
                                 l_.links[k].location);
      const ex symbol = add_variable(name + "." + what, VariableKind::coordinate, q);
      variable_set_.insert(symbol);
      add_constraint(symbol - entry, "frame of " + name + ": " + what);
      entry = symbol;
    };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        own(pose.R[i][j], "r" + std::to_string(i + 1) + std::to_string(j + 1), 1);
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) own(pose.t[i], axes[i], reach_[k]);
    pose.B = rigid::expanded(rigid::skew(pose.t) * pose.R);
  }

  /// The joints from the ground to `link`, the ground's end first.
  std::vector<int> path_to(int link) const {
    std::vector<int> path;
    for (int k = link; tree_[k].joint >= 0; k = tree_[k].parent) path.push_back(k);
    return {path.rbegin(), path.rend()};
  }

  std::string chain_of(int a, int b) const {
    std::string names;
    for (const int side : {a, b})
      for (const int k : path_to(side))
        names += (names.empty() ? "" : ", ") + l_.joints[tree_[k].joint].name;
    return names.empty() ? "the ground" : "joints " + names;
  }

  void add_constraint(const ex& polynomial, const std::string& origin) {
    const ex p = polynomial.expand();
    if (!p.is_zero()) m_.constraints.push_back({p, origin});
  }

  void add_vector_constraint(const Vec3& v, const std::string& what, const std::string& how) {
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) add_constraint(v[i], what + " " + axes[i] + how);
  }

  void loop_equations() {
    int loop = 0;
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (in_tree_[j] || removed_joint_[j]) continue;
      const Joint& chord = l_.joints[j];
      const int a = chord.first.link, b = chord.second.link;
      loop_of_[int(j)] = ++loop;
      derivation_.loop_joints.push_back(int(j));
      const std::string name = "loop " + std::to_string(loop);
      const std::string how = ": joint " + chord.name + " closes the chain of " + chain_of(a, b);
      // The second point is where the joint puts it: at the first, moved by the slide.
      Vec3 gap = world(chord.second) - world(chord.first);
      if (chord.kind == JointKind::prismatic || chord.kind == JointKind::cylindrical)
        gap = gap - pose_[a].R * shift(int(j));
      add_vector_constraint(rigid::expanded(gap), name, how);
      const Mat3& Ra = pose_[a].R;
      const Mat3& Rb = pose_[b].R;
      switch (chord.kind) {
        case JointKind::revolute:
        case JointKind::cylindrical: {
          const Vec3 u = unit_axis(int(j), 0);
          add_vector_constraint(rigid::expanded(Rb * u - Ra * u), name + " axis", how);
          break;
        }
        case JointKind::prismatic:
        case JointKind::fixed:  // (a weld off the tree: the same orientation, as a slide's)
          for (int axis = 0; axis < 2; ++axis) {
            Vec3 e{0, 0, 0};
            e[axis] = 1;
            add_vector_constraint(rigid::expanded(Rb * e - Ra * e),
                                  name + " orientation " + (axis == 0 ? "x" : "y"), how);
          }
          break;
        case JointKind::universal: {
          const Vec3 u1 = unit_axis(int(j), 0), u2 = unit_axis(int(j), 1);
          add_constraint(rigid::dot(Ra * u1, Rb * u2) - rigid::dot(u1, u2), name + " axes" + how);
          break;
        }
        case JointKind::spherical:
        case JointKind::free:
          break;
      }
    }
    for (Coupler& c : couplers_) {
      ++loop;
      derivation_.loop_joints.push_back(c.joints[0]);
      coupler_loop_.push_back(loop);
      const Vec3 d = world(c.ends[1]) - world(c.ends[0]);
      add_constraint(rigid::dot(d, d) - c.length_squared,
                     "loop " + std::to_string(loop) + " distance: the S-S coupler " +
                         l_.links[c.link].name + " keeps joints " + l_.joints[c.joints[0]].name +
                         " and " + l_.joints[c.joints[1]].name + " apart, closing the chain of " +
                         chain_of(c.ends[0].link, c.ends[1].link));
    }
  }

  /// The points whose velocities are inputs or outputs get their world coordinates as
  /// quantities ("G.x", "G.y", "G.z"), so that results show where they are.
  void point_quantities() {
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list) {
        if (v.kind != VelocityKind::point_velocity) continue;
        const PointRef r{v.index, v.point};
        const std::string& name = l_.links[r.link].points[r.point].name;
        if (const auto seen = point_.find(name); seen != point_.end()) {
          if (seen->second.link == r.link) continue;
          throw CompileError(v.location, "two velocities of points named '" + name +
                                             "' on different links: rename one of the points");
        }
        const ex bound = reach_[r.link] + norm_of(local(r));
        const Vec3 at = world(r);
        PointSymbols symbols{r.link, {}};
        const char* axes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
          const std::string q = name + "." + axes[i];
          const int index = add_quantity(q, QuantityKind::coordinate, -bound, bound, v.location);
          symbols.at[i] = add_variable(q, VariableKind::coordinate, index);
          add_constraint(symbols.at[i] - at[i], "point " + q + ": the " + axes[i] + " of " +
                                                    l_.links[r.link].name + "." + name);
        }
        point_[name] = symbols;
      }
  }

  const Linkage& l_;
  ir::Mechanism& m_;
  const Fixed& fixed_;
  const bool frame_variables_;
  std::set<ex, GiNaC::ex_is_less> variable_set_;
  Derivation& derivation_;
  std::vector<Coupler> couplers_;
  std::vector<int> coupler_loop_;
  std::vector<bool> removed_joint_, removed_link_;
  std::vector<bool> in_tree_;                         // per joint
  std::vector<TreeEdge> tree_;                        // per link
  std::vector<int> order_;                            // links in tree order, the ground first
  std::vector<std::vector<FreedomSymbols>> symbols_;  // per joint, per freedom
  std::vector<std::vector<int>> freedom_quantity_;    // per joint, per freedom, or -1
  std::vector<Motion> pose_;                          // per link
  std::vector<Motion> middle_;  // per universal tree joint: the frame between its turns
  std::vector<ex> reach_;
  std::map<int, int> loop_of_;  // chord joint -> loop number
  std::map<std::string, PointSymbols> point_;
};

}  // namespace

Placement place(const Linkage& linkage, ir::Mechanism& mechanism, const SpatialOptions& options,
                Derivation& derivation) {
  return Placer(linkage, mechanism, options, derivation).run();
}

}  // namespace singc::linkage::spatial

namespace singc::linkage {

Derivation derive_spatial(const Linkage& linkage, ir::Mechanism& mechanism,
                          const SpatialOptions& options) {
  Derivation derivation;
  const spatial::Placement placement = spatial::place(linkage, mechanism, options, derivation);
  spatial::derive_velocities(placement, mechanism);
  mechanism.drawing = drawing_of(linkage, [&](const PointRef& r) -> std::optional<Vec3> {
    // An S-S coupler has no pose of its own: its points at its joints are where the joints'
    // other points are, and any others are not drawn.
    for (const spatial::Coupler& c : placement.couplers) {
      if (c.link != r.link) continue;
      for (int k = 0; k < 2; ++k) {
        const Joint& j = linkage.joints[c.joints[k]];
        const PointRef& own = j.first.link == c.link ? j.first : j.second;
        if (own.point == r.point) return placement.world(c.ends[k]);
      }
      return std::nullopt;
    }
    return placement.world(r);
  });
  return derivation;
}

}  // namespace singc::linkage
