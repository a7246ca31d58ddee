// Loop equations and twist velocity equations of a spatial linkage (see linkage.hpp).
//
// The joint graph's spanning tree prefers the joints that are cheapest to walk through (free,
// prismatic and revolute joints first) and leaves the ones that are cheapest to close off it
// (a spherical joint closes with three point equations and no variable of its own). Every tree
// joint's freedoms are quantities; each link's pose is composed from them along the tree
// (rigid_motion.hpp keeps it multilinear). Each joint off the tree closes one loop: its points
// coincide and its axes agree, and its slides, if it has any, are quantities too. L comes from
// the twists: a loop's joint twists times their rates sum to zero, all in world Plücker
// coordinates (moments about the world origin).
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

#include "linkage.hpp"
#include "rigid_motion.hpp"

namespace singc::linkage {
namespace {

using GiNaC::ex;
using rigid::Mat3;
using rigid::Motion;
using rigid::Twist;
using rigid::operator+;
using rigid::operator-;
using rigid::operator*;

/// How costly a joint is on the tree, in its freedoms, against how costly it is to close:
/// lower weights go on the tree first. A joint with a limit prefers the tree, where its
/// freedoms are quantities that can carry the limit.
int tree_weight(const Joint& j) {
  const bool limited =
      std::any_of(j.freedoms.begin(), j.freedoms.end(), [](const Freedom& f) { return f.limited; });
  int weight = 0;
  switch (j.kind) {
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
  return weight - (limited ? 1 : 0);
}

const char* const kTwistParts[6] = {"wx", "wy", "wz", "vx", "vy", "vz"};

ex part_of(const Twist& t, int part) {
  return part < 3 ? t.w[part] : t.v[part - 3];
}

/// A joint's freedom as symbols: a coordinate's value, or an angle's cosine and sine.
struct FreedomSymbols {
  ex value, c, s;
};

/// How the spanning tree reaches a link: through `joint` from `parent`; `forward` when the
/// parent is the joint's first link (the joint moves the child as written).
struct TreeEdge {
  int joint = -1;
  int parent = -1;
  bool forward = true;
};

/// An S-S coupler, replaced by the distance between the centres of its two joints.
struct Coupler {
  int link = -1;
  int joints[2] = {-1, -1};
  PointRef ends[2];  // each joint's point on the link at the coupler's other end
  ex length_squared;
};

class SpatialDeriver {
 public:
  SpatialDeriver(const Linkage& linkage, ir::Mechanism& m, const SpatialOptions& options)
      : l_(linkage), m_(m), fixed_(options.fixed), frame_variables_(options.frame_variables) {}

  Derivation run() {
    find_couplers();
    spanning_tree();
    declare_freedoms();
    place_links();
    loop_equations();
    point_quantities();
    assign_roles();
    velocity_matrix();
    return derivation_;
  }

 private:
  // --- sizes -------------------------------------------------------------------------------

  /// The number of monomials in the configuration variables: what an expression costs the
  /// quadratic form (coefficients in the parameters are free).
  std::size_t term_count(const ex& e) const {
    const ex x = e.expand();
    if (x.is_zero()) return 0;
    std::set<ex, GiNaC::ex_is_less> monomials;
    auto add = [&](const ex& term) {
      ex monomial = 1;
      const bool product = GiNaC::is_a<GiNaC::mul>(term);
      for (std::size_t i = 0; i < (product ? term.nops() : 1); ++i) {
        const ex factor = product ? term.op(i) : term;
        const ex base = GiNaC::is_a<GiNaC::power>(factor) ? factor.op(0) : factor;
        if (variable_set_.count(base)) monomial *= factor;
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
  std::size_t term_count(const Vec3& v) const {
    return term_count(v[0]) + term_count(v[1]) + term_count(v[2]);
  }
  std::size_t term_count(const Twist& t) const { return term_count(t.w) + term_count(t.v); }

  bool depends_on_variables(const ex& e) const {
    for (const ex& v : variables_)
      if (e.has(v)) return true;
    return false;
  }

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
    const int q = int(m_.quantities.size());
    m_.quantities.push_back({name, kind, Role::passive, lo, hi, at, {}});
    return q;
  }

  ex add_variable(const std::string& name, VariableKind kind, int quantity) {
    m_.configuration.push_back({name, kind, quantity, GiNaC::realsymbol(name)});
    return m_.configuration.back().symbol;
  }

  /// Whether freedom k of joint j is a quantity: every freedom of a tree joint, and the slide
  /// of a prismatic or cylindrical joint that closes a loop.
  bool is_quantity(int j, std::size_t k) const {
    const Joint& joint = l_.joints[j];
    if (removed_joint_[j]) return false;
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
    for (const auto& v : m_.configuration) {
      variables_.append(v.symbol);
      variable_set_.insert(v.symbol);
    }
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
      variables_.append(symbol);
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

  // --- velocities --------------------------------------------------------------------------

  /// The quantities whose derivatives are this velocity's rates, when its rates are such.
  std::vector<int> quantities_of(const Velocity& v) const {
    if (v.kind == VelocityKind::point_velocity) {
      std::vector<int> out;
      const PointSymbols& p = point_.at(l_.links[v.index].points[v.point].name);
      for (const auto& var : m_.configuration)
        for (const ex& s : p.at)
          if (GiNaC::ex(var.symbol).is_equal(s)) out.push_back(var.quantity);
      return out;
    }
    if (v.kind != VelocityKind::joint_rate) return {};
    const Joint& j = l_.joints[v.index];
    if (j.kind == JointKind::spherical || j.kind == JointKind::free) return {};
    std::vector<int> out;
    for (const int q : freedom_quantity_[v.index])
      if (q >= 0) out.push_back(q);
    return out;
  }

  void assign_roles() {
    using Roles = std::pair<const std::vector<Velocity>*, Role>;
    for (const auto& [list, role] :
         {Roles{&l_.inputs, Role::input}, Roles{&l_.outputs, Role::output}})
      for (const Velocity& v : *list)
        for (const int q : quantities_of(v)) {
          m_.quantities[q].role = role;
          m_.quantities[q].role_location = v.location;
        }
  }

  /// The names of a joint's rates, one per column.
  std::vector<std::string> rate_names(const Joint& j) const {
    const std::string& n = j.name;
    switch (j.kind) {
      case JointKind::revolute:
      case JointKind::prismatic:
        return {n + "'"};
      case JointKind::cylindrical:
      case JointKind::universal:
        return {j.freedoms[0].name + "'", j.freedoms[1].name + "'"};
      case JointKind::spherical:
        return {n + ".wx'", n + ".wy'", n + ".wz'"};
      case JointKind::free:
        break;
    }
    return {n + ".wx'", n + ".wy'", n + ".wz'", n + ".vx'", n + ".vy'", n + ".vz'"};
  }

  /// The names of an input's or output's columns.
  std::vector<std::string> column_names(const Velocity& v) const {
    const std::string& link = l_.links[v.index].name;
    switch (v.kind) {
      case VelocityKind::joint_rate:
        return rate_names(l_.joints[v.index]);
      case VelocityKind::angular_velocity:
        return {link + ".wx'", link + ".wy'", link + ".wz'"};
      case VelocityKind::point_velocity: {
        const std::string& p = l_.links[v.index].points[v.point].name;
        return {p + ".x'", p + ".y'", p + ".z'"};
      }
      case VelocityKind::twist:
        break;
    }
    return {link + ".wx'", link + ".wy'", link + ".wz'",
            link + ".vx'", link + ".vy'", link + ".vz'"};
  }

  /// The free joint whose rates are this twist: the link's tree joint, when it is a free joint
  /// from the ground as written (its rates are then the link's twist exactly), else -1.
  int free_joint_of_twist(const Velocity& v) const {
    if (v.kind != VelocityKind::twist) return -1;
    const TreeEdge& e = tree_[v.index];
    if (e.joint < 0 || !e.forward || e.parent != ground()) return -1;
    return l_.joints[e.joint].kind == JointKind::free ? e.joint : -1;
  }

  /// Columns: outputs, inputs, then the rates of the other joints in declaration order.
  void velocity_columns() {
    ir::VelocityMatrix& L = m_.velocity;
    rate_columns_.assign(l_.joints.size(), {});
    velocity_columns_.clear();
    auto add = [&](const Velocity& v) {
      std::vector<int> columns;
      for (const std::string& name : column_names(v)) {
        columns.push_back(int(L.columns.size()));
        L.columns.push_back({name});
      }
      if (v.kind == VelocityKind::joint_rate) rate_columns_[v.index] = columns;
      if (const int free = free_joint_of_twist(v); free >= 0) rate_columns_[free] = columns;
      column_joint_.resize(L.columns.size(),
                           v.kind == VelocityKind::joint_rate ? v.index : free_joint_of_twist(v));
      velocity_columns_.push_back(columns);
    };
    for (const Velocity& v : l_.outputs) add(v);
    L.output_count = int(L.columns.size());
    for (const Velocity& v : l_.inputs) add(v);
    L.input_count = int(L.columns.size()) - L.output_count;
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (!rate_columns_[j].empty() || removed_joint_[j]) continue;
      for (const std::string& name : rate_names(l_.joints[j])) {
        rate_columns_[j].push_back(int(L.columns.size()));
        L.columns.push_back({name});
        column_joint_.push_back(int(j));
      }
    }
    if (!l_.outputs.empty()) L.first_output = l_.outputs.front().location;
  }

  /// Whether a joint's twist is computed from its second link's pose rather than its first's:
  /// from the parent for a tree joint (its own variables do not enter), from the shorter
  /// expression for one that closes a loop (both are equal on the configuration space).
  bool from_second(int joint, std::size_t first_terms, std::size_t second_terms) const {
    const Joint& j = l_.joints[joint];
    if (in_tree_[joint]) {
      const int child = tree_[j.second.link].joint == joint ? j.second.link : j.first.link;
      return !tree_[child].forward;
    }
    return second_terms < first_terms;
  }

  Twist either_side(int joint, const Twist& first, const Twist& second) const {
    return from_second(joint, term_count(first), term_count(second)) ? second : first;
  }

  Twist turn_twist(int joint, int axis) const {
    const Joint& j = l_.joints[joint];
    const Vec3 u = unit_axis(joint, axis);
    return either_side(
        joint, rigid::to_world(pose_[j.first.link], rigid::rotation_twist(u, local(j.first))),
        rigid::to_world(pose_[j.second.link], rigid::rotation_twist(u, local(j.second))));
  }

  Twist slide_twist(int joint) const {
    const Joint& j = l_.joints[joint];
    const Vec3& d = j.axes[0];
    return either_side(joint, rigid::to_world(pose_[j.first.link], rigid::translation_twist(d)),
                       rigid::to_world(pose_[j.second.link], rigid::translation_twist(d)));
  }

  /// Turns about the world axes through the point c.
  static std::vector<Twist> turns_about(const Vec3& c) {
    std::vector<Twist> out;
    for (int k = 0; k < 3; ++k) {
      Vec3 e{0, 0, 0};
      e[k] = 1;
      out.push_back(rigid::rotation_twist(e, c));
    }
    return out;
  }

  /// The unit twists of a joint's rates in the world: how its second link moves relative to
  /// its first per unit rate.
  std::vector<Twist> joint_twists(int index) const {
    const Joint& j = l_.joints[index];
    switch (j.kind) {
      case JointKind::revolute:
        return {turn_twist(index, 0)};
      case JointKind::prismatic:
        return {slide_twist(index)};
      case JointKind::cylindrical:
        return {turn_twist(index, 0), slide_twist(index)};
      case JointKind::universal: {
        const Vec3 u1 = unit_axis(index, 0), u2 = unit_axis(index, 1);
        if (in_tree_[index]) {
          const Vec3 centre = local(j.first);  // in the frame between the turns
          return {rigid::to_world(middle_[index], rigid::rotation_twist(u1, centre)),
                  rigid::to_world(middle_[index], rigid::rotation_twist(u2, centre))};
        }
        // Off the tree: each axis from the link it is fixed in.
        return {rigid::to_world(pose_[j.first.link], rigid::rotation_twist(u1, local(j.first))),
                rigid::to_world(pose_[j.second.link], rigid::rotation_twist(u2, local(j.second)))};
      }
      case JointKind::spherical: {
        const Vec3 a = world(j.first), b = world(j.second);
        return turns_about(from_second(index, term_count(a), term_count(b)) ? b : a);
      }
      case JointKind::free: {
        std::vector<Twist> out = turns_about(pose_[j.second.link].t);
        for (int k = 0; k < 3; ++k) {
          Vec3 e{0, 0, 0};
          e[k] = 1;
          out.push_back(rigid::translation_twist(e));
        }
        return out;
      }
    }
    return {};
  }

  using TwistSum = std::map<int, Twist>;  // column -> coefficient

  /// The twist of every link relative to the ground, down the tree.
  void link_twists() {
    twists_.assign(l_.joints.size(), {});
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (!removed_joint_[j]) twists_[j] = joint_twists(int(j));
    link_twist_.assign(l_.links.size(), {});
    for (const int k : order_) {
      const TreeEdge& e = tree_[k];
      if (e.joint < 0) continue;
      TwistSum t = link_twist_[e.parent];
      const ex sign = e.forward ? 1 : -1;
      for (std::size_t r = 0; r < twists_[e.joint].size(); ++r) {
        Twist& column = t[rate_columns_[e.joint][r]];
        column = rigid::expanded(column + sign * twists_[e.joint][r]);
      }
      link_twist_[k] = t;
    }
  }

  void add_row(const std::vector<ex>& row, const std::string& origin) {
    for (const ex& entry : row)
      if (!entry.is_zero()) {
        rows_.push_back(row);
        m_.velocity.row_origins.push_back(origin);
        return;
      }
  }

  std::vector<ex> empty_row() const { return std::vector<ex>(m_.velocity.columns.size(), 0); }

  /// One row per twist component of the sum, named "ORIGIN, wx" and so on.
  void add_twist_rows(const TwistSum& t, const std::string& origin) {
    for (int part = 0; part < 6; ++part) {
      std::vector<ex> row = empty_row();
      for (const auto& [column, twist] : t)
        row[column] = (row[column] + part_of(twist, part)).expand();
      add_row(row, origin + ", " + kTwistParts[part]);
    }
  }

  /// A sum of twists with their moments about the point c instead of the world origin (the
  /// velocity there, v + w x c): the rows of a loop are the same equations about any point,
  /// as an invertible combination of them.
  TwistSum about(const TwistSum& t, const Vec3& c) const {
    TwistSum out;
    for (const auto& [column, twist] : t)
      out[column] = rigid::expanded(Twist{twist.w, twist.v + rigid::cross(twist.w, c)});
    return out;
  }

  std::size_t sum_terms(const TwistSum& t) const {
    std::size_t n = 0;
    for (const auto& [column, twist] : t) n += term_count(twist);
    return n;
  }

  struct Reference {
    std::string name;
    Vec3 point;
  };

  /// The points a block of twist rows may take its moments about: the world origin, and each
  /// point of the joints whose rates it holds, as each of the joint's links places it.
  std::vector<Reference> references(const TwistSum& t) const {
    std::vector<Reference> out{{"the origin", {0, 0, 0}}};
    std::set<std::string> seen;
    for (const auto& [column, twist] : t) {
      const int j = column_joint_[column];
      if (j < 0) continue;
      const Joint& joint = l_.joints[j];
      for (const PointRef& r : {joint.first, joint.second}) {
        const std::string name =
            l_.links[r.link].name + "." + l_.links[r.link].points[r.point].name;
        if (seen.insert(name).second) out.push_back({name, world(r)});
      }
    }
    return out;
  }

  /// How many passive columns of a twist sum that no other block of rows holds have a constant
  /// twist with one nonzero component: such a column's rate is settled by its row alone, and
  /// the right-kernel sets leave it out (systems.cpp). Passive columns count because every set
  /// but II, IO and IIM has them (an output's would help the forward set only, and cost the
  /// others terms: a serial arm's twist about the tool made its inverse set 82 variables
  /// instead of 34).
  int settled_columns(const TwistSum& t) const {
    int n = 0;
    const int passive = m_.velocity.output_count + m_.velocity.input_count;
    for (const auto& [column, twist] : t) {
      if (column_blocks_[column] > 1 || column < passive) continue;
      int nonzero = 0;
      bool constant = true;
      for (int part = 0; part < 6; ++part) {
        const ex e = part_of(twist, part).expand();
        if (e.is_zero()) continue;
        ++nonzero;
        constant = constant && !depends_on_variables(e);
      }
      n += nonzero == 1 && constant;
    }
    return n;
  }

  /// Adds the rows of a twist sum about the reference that settles the most columns, then
  /// leaves the fewest terms (moments about a spherical joint's centre make its three twists
  /// constant, and its rates settled).
  void add_best_twist_rows(const TwistSum& t, const std::vector<Reference>& candidates,
                           const std::string& origin) {
    TwistSum best = t;
    std::string name = "the origin";
    auto score = [this](const TwistSum& s) {
      return std::make_pair(-settled_columns(s), sum_terms(s));
    };
    auto lowest = score(t);
    for (const Reference& r : candidates) {
      const TwistSum shifted = about(t, r.point);
      if (const auto n = score(shifted); n < lowest) {
        best = shifted;
        name = r.name;
        lowest = n;
      }
    }
    add_twist_rows(best, origin + " about " + name);
  }

  /// The sum of twists that closes a chord's loop: T(first) + twists(chord) * rates -
  /// T(second), without the columns of the path both sides share (they cancel).
  TwistSum loop_sum(int j) const {
    const Joint& chord = l_.joints[j];
    TwistSum t = link_twist_[chord.first.link];
    for (std::size_t r = 0; r < twists_[j].size(); ++r) {
      Twist& column = t[rate_columns_[j][r]];
      column = column + twists_[j][r];
    }
    for (const auto& [column, twist] : link_twist_[chord.second.link])
      t[column] = t[column] - twist;
    for (auto it = t.begin(); it != t.end();) {
      it->second = rigid::expanded(it->second);
      it = term_count(it->second) == 0 ? t.erase(it) : std::next(it);
    }
    return t;
  }

  /// In how many blocks of rows (loops, inputs' and outputs' definitions) each column is.
  void count_column_blocks() {
    column_blocks_.assign(m_.velocity.columns.size(), 0);
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (!in_tree_[j] && !removed_joint_[j])
        for (const auto& [column, twist] : loop_sum(int(j))) ++column_blocks_[column];
    for (const auto& columns : velocity_columns_)
      for (const int c : columns) ++column_blocks_[c];
    for (const Coupler& c : couplers_)
      for (const int end : {0, 1})
        for (const auto& [column, twist] : link_twist_[c.ends[end].link]) ++column_blocks_[column];
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list)
        if (v.kind != VelocityKind::joint_rate && free_joint_of_twist(v) < 0)
          for (const auto& [column, twist] : link_twist_[v.index]) ++column_blocks_[column];
  }

  void loop_rows() {
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (in_tree_[j] || removed_joint_[j]) continue;
      const TwistSum t = loop_sum(int(j));
      add_best_twist_rows(t, references(t),
                          "loop " + std::to_string(loop_of_.at(int(j))) + " twist");
    }
    for (std::size_t c = 0; c < couplers_.size(); ++c) coupler_row(couplers_[c], coupler_loop_[c]);
  }

  /// d . (v_B - v_A) = 0, d the line between the coupler's centres, v the centres' velocities.
  void coupler_row(const Coupler& c, int loop) {
    const Vec3 a = world(c.ends[0]), b = world(c.ends[1]);
    const Vec3 d = b - a;
    std::vector<ex> row = empty_row();
    auto add = [&](int link, const Vec3& p, const ex& sign) {
      for (const auto& [column, twist] : link_twist_[link]) {
        const Vec3 velocity = twist.v + rigid::cross(twist.w, p);
        row[column] = (row[column] + sign * rigid::dot(d, velocity)).expand();
      }
    };
    add(c.ends[1].link, b, 1);
    add(c.ends[0].link, a, -1);
    add_row(row, "loop " + std::to_string(loop) + " distance, rate");
  }

  /// The rows that define an input's or output's columns from the twist of its link.
  void define_velocity(const Velocity& v, const std::vector<int>& columns) {
    if (v.kind == VelocityKind::joint_rate || free_joint_of_twist(v) >= 0) return;
    const std::string& link = l_.links[v.index].name;
    const TwistSum& t = link_twist_[v.index];
    static const char* const axes[] = {"x", "y", "z"};
    if (v.kind == VelocityKind::point_velocity) {
      const Vec3& p = point_.at(l_.links[v.index].points[v.point].name).at;
      for (int i = 0; i < 3; ++i) {
        std::vector<ex> row = empty_row();
        row[columns[i]] = 1;
        for (const auto& [c, twist] : t)
          row[c] = (row[c] - (twist.v + rigid::cross(twist.w, p))[i]).expand();
        add_row(row, m_.velocity.columns[columns[i]].name + " = velocity(" + link + "." +
                         l_.links[v.index].points[v.point].name + ")");
      }
      return;
    }
    const std::string what = (v.kind == VelocityKind::twist ? "twist(" : "omega(") + link + ")";
    if (v.kind == VelocityKind::angular_velocity) {
      for (int i = 0; i < 3; ++i) {
        std::vector<ex> row = empty_row();
        row[columns[i]] = 1;
        for (const auto& [c, twist] : t) row[c] = (row[c] - twist.w[i]).expand();
        add_row(row, std::string("angular ") + axes[i] + " of " + what);
      }
      return;
    }
    // The twist's own columns as a twist sum: its angular part turns about the link's origin
    // o, whose velocity is its linear part, so (w, v_o) is the world-origin twist
    // (w, v_o + o x w); minus the link's twist down the tree, it sums to zero.
    const Vec3& o = pose_[v.index].t;
    TwistSum sum;
    for (const auto& [c, twist] : t) sum[c] = rigid::expanded(Twist{} - twist);
    for (int k = 0; k < 3; ++k) {
      Vec3 e{0, 0, 0};
      e[k] = 1;
      sum[columns[k]] = rigid::rotation_twist(e, o);
      sum[columns[3 + k]] = rigid::translation_twist(e);
    }
    std::vector<Reference> candidates = references(t);
    candidates.push_back({"the origin of " + link, o});
    add_best_twist_rows(sum, candidates, what);
  }

  void velocity_matrix() {
    velocity_columns();
    link_twists();
    count_column_blocks();
    loop_rows();
    std::size_t k = 0;
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list) define_velocity(v, velocity_columns_[k++]);
    m_.velocity.entries = GiNaC::matrix(rows_.size(), m_.velocity.columns.size());
    for (std::size_t i = 0; i < rows_.size(); ++i)
      for (std::size_t c = 0; c < rows_[i].size(); ++c) m_.velocity.entries(i, c) = rows_[i][c];
  }

  struct PointSymbols {
    int link;
    Vec3 at;
  };

  const Linkage& l_;
  ir::Mechanism& m_;
  const Fixed& fixed_;
  const bool frame_variables_;
  GiNaC::lst variables_;  // the configuration symbols, once declared
  std::set<ex, GiNaC::ex_is_less> variable_set_;
  Derivation derivation_;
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
  std::vector<std::vector<int>> rate_columns_;      // per joint
  std::vector<int> column_joint_;                   // per column: its joint, or -1
  std::vector<int> column_blocks_;                  // per column: the blocks of rows it is in
  std::vector<std::vector<int>> velocity_columns_;  // per output, then per input
  std::vector<std::vector<Twist>> twists_;          // per joint, per rate
  std::vector<TwistSum> link_twist_;                // per link
  std::vector<std::vector<ex>> rows_;
};

}  // namespace

Derivation derive_spatial(const Linkage& linkage, ir::Mechanism& mechanism,
                          const SpatialOptions& options) {
  return SpatialDeriver(linkage, mechanism, options).run();
}

}  // namespace singc::linkage
