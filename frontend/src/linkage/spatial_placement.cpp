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
// Legs whose joints only keep their ends at a distance are replaced by that distance
// (method.md section 9): a binary link between two spherical joints (an S-S coupler), whose
// spin about the line of their centres is idle, so that RPM would be everywhere; and, unless
// the full form is asked for, S-P-S and U-P-S legs, whose passive joints would cost the
// systems two angles each and their rates (the 6-UPS platform: 219 variables against 24). The
// constraint is |B - A|^2 = rho^2, rho the prismatic joint's slide (plus an offset); its
// velocity row is d . (v_B - v_A) = rho rho' with d = B - A.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>

#include <singc/expression_text.hpp>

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
        full_legs_(options.full_legs),
        derivation_(derivation) {}

  Placement run() {
    find_legs();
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
    p.legs = std::move(legs_);
    p.leg_loop = std::move(leg_loop_);
    p.leg_slide = std::move(leg_slide_);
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

  /// The legs that only keep their two ends at a distance (spatial_linkage.hpp's Leg): every
  /// S-S coupler, whose spin about its line is idle, and, unless the full form is asked for,
  /// every S-P-S and U-P-S leg that find_distance_leg accepts.
  void find_legs() {
    removed_joint_.assign(l_.joints.size(), false);
    removed_link_.assign(l_.links.size(), false);
    leg_slide_.assign(l_.joints.size(), false);
    for (std::size_t k = 0; k < l_.links.size(); ++k) find_coupler(int(k));
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (l_.joints[j].kind == JointKind::prismatic && !removed_joint_[j])
        find_distance_leg(int(j));
  }

  /// A binary link between two spherical joints.
  void find_coupler(int k) {
    if (l_.links[k].ground) return;
    const std::vector<int> joints = joints_of(k);
    if (joints.size() != 2) return;
    if (l_.joints[joints[0]].kind != JointKind::spherical ||
        l_.joints[joints[1]].kind != JointKind::spherical)
      return;
    Leg c;
    c.kind = "S-S";
    c.links = {k};
    c.joints = joints;
    Vec3 centre[2];
    for (int e = 0; e < 2; ++e) {
      const Joint& j = l_.joints[joints[e]];
      const bool first_here = j.first.link == k;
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
    if (named_by_a_velocity(k))
      throw CompileError(l_.links[k].location,
                         "link '" + l_.links[k].name +
                             "' is an S-S coupler, whose spin about the line of its spherical "
                             "joints is idle: its velocities are not determined (name a "
                             "velocity of another link)");
    const Vec3 d = centre[1] - centre[0];
    c.length_squared = rigid::dot(d, d).expand();
    remove(c);
  }

  void remove(const Leg& leg) {
    for (const int j : leg.joints) removed_joint_[j] = true;
    for (const int k : leg.links) removed_link_[k] = true;
    if (leg.prismatic >= 0) leg_slide_[leg.prismatic] = true;
    legs_.push_back(leg);
  }

  /// The other joint of a binary link, or -1.
  int other_joint(int link, int joint) const {
    if (l_.links[link].ground || named_by_a_velocity(link) || removed_link_[link]) return -1;
    const std::vector<int> joints = joints_of(link);
    if (joints.size() != 2) return -1;
    return joints[0] == joint ? joints[1] : joints[0];
  }

  static const char* letter(JointKind kind) {
    return kind == JointKind::universal ? "U" : kind == JointKind::spherical ? "S" : "?";
  }

  /// A leg X -U or S- L1 -P- L2 -S- Y through the prismatic joint p, with L1 and L2 binary,
  /// reduced to the distance rho between the U's (S's) centre and the far S's when its joints
  /// fix nothing else (method.md section 9): the S centre slides along the line through the
  /// near centre, and a U's axes are perpendicular, the one fixed in L1 perpendicular to the
  /// leg, the one fixed in X turning all round. A U's other range bounds the angle between the
  /// leg and its fixed axis: an inequality on the ends. Anything else keeps its joints, with
  /// the reason in the legs' lines of --emit-equations.
  void find_distance_leg(int p) {
    const Joint& slide = l_.joints[p];
    const int la = slide.first.link, lb = slide.second.link;
    const int ja = other_joint(la, p), jb = other_joint(lb, p);
    if (ja < 0 || jb < 0 || removed_joint_[ja] || removed_joint_[jb]) return;
    const JointKind ka = l_.joints[ja].kind, kb = l_.joints[jb].kind;
    const bool spheres = ka == JointKind::spherical && kb == JointKind::spherical;
    const bool u_s = (ka == JointKind::universal && kb == JointKind::spherical) ||
                     (kb == JointKind::universal && ka == JointKind::spherical);
    if (!spheres && !u_s) return;
    // The near end: the U, or of two S the one whose outer link is the ground.
    const auto outer = [&](int joint, int inner) {
      const Joint& j = l_.joints[joint];
      return j.first.link == inner ? j.second : j.first;
    };
    const bool b_at_ground =
        l_.links[outer(jb, lb).link].ground && !l_.links[outer(ja, la).link].ground;
    const bool a_near = ka == JointKind::universal || (spheres && !b_at_ground);
    const int near = a_near ? ja : jb, far = a_near ? jb : ja;
    const int l1 = a_near ? la : lb, l2 = a_near ? lb : la;
    const std::string joints =
        l_.joints[near].name + ", " + slide.name + ", " + l_.joints[far].name;
    Leg leg;
    leg.kind = std::string(letter(l_.joints[near].kind)) + "-P-S";
    const std::string what = "joints " + joints + " (" + leg.kind + " leg of " + l_.links[l1].name +
                             ", " + l_.links[l2].name + ")";
    const auto keep = [&](const std::string& why) {
      m_.legs.push_back({what + ": kept as written, " + why, false});
    };
    if (full_legs_) return keep("by --legs full");
    if (rate_is_named(near) || rate_is_named(far) || slide.follows)
      return keep("since a rate of its U or S joints is named or its slide follows another");
    leg.links = {l1, l2};
    leg.joints = {near, p, far};
    leg.ends[0] = outer(near, l1);
    leg.ends[1] = outer(far, l2);
    leg.prismatic = p;
    // The far centre in L1's frame is c + sigma P a: L2 only slides relative to L1.
    const Joint& nj = l_.joints[near];
    const Joint& fj = l_.joints[far];
    const Vec3 near_centre = local(nj.first.link == l1 ? nj.first : nj.second);
    const Vec3 far_point = local(fj.first.link == l2 ? fj.first : fj.second);
    const bool forward = slide.first.link == l1;
    const Vec3 c = forward ? local(slide.first) - local(slide.second) + far_point
                           : far_point + local(slide.second) - local(slide.first);
    const ex sigma = forward ? 1 : -1;
    const Vec3 a = rigid::normalized(slide.axes[0]);
    const Vec3 e0 = rigid::expanded(c - near_centre);
    const Vec3 off_line = rigid::expanded(rigid::cross(e0, a));
    if (!off_line[0].is_zero() || !off_line[1].is_zero() || !off_line[2].is_zero())
      return keep("since its far centre does not slide along the line through its near one");
    const ex along = rigid::dot(e0, a).expand();
    const Freedom& range = slide.freedoms[0];
    const double at_lo = m_.at_defaults(along + sigma * range.lo);
    const double at_hi = m_.at_defaults(along + sigma * range.hi);
    if (!(at_lo * at_hi > 0)) return keep("since its slide's range passes through length 0");
    const ex sign = at_lo > 0 ? 1 : -1;
    leg.offset = (sign * along).expand();
    leg.slope = (sign * sigma).expand();
    const Vec3 direction = rigid::expanded(sign * a);  // in L1's frame, from near to far
    if (nj.kind == JointKind::universal) {
      const std::string why = universal_leg(leg, near, l1, direction);
      if (!why.empty()) return keep(why);
    }
    if (!reaches_ground_without(leg))
      return keep(
          "since it closes no loop (without it, a link it joins has no other path to "
          "the ground)");
    remove(leg);
  }

  /// Whether both ends of a leg reach the ground through the joints outside it and the legs
  /// found so far: a leg must close a loop to be a distance between two placed links.
  bool reaches_ground_without(const Leg& leg) const {
    std::vector<bool> reached(l_.links.size(), false);
    std::queue<int> queue;
    reached[ground()] = true;
    queue.push(ground());
    while (!queue.empty()) {
      const int k = queue.front();
      queue.pop();
      for (std::size_t j = 0; j < l_.joints.size(); ++j) {
        if (removed_joint_[j] ||
            std::find(leg.joints.begin(), leg.joints.end(), int(j)) != leg.joints.end())
          continue;
        const Joint& joint = l_.joints[j];
        if (joint.first.link != k && joint.second.link != k) continue;
        const int other = joint.first.link == k ? joint.second.link : joint.first.link;
        if (reached[other]) continue;
        reached[other] = true;
        queue.push(other);
      }
    }
    return reached[leg.ends[0].link] && reached[leg.ends[1].link];
  }

  /// Whether the U joint at a leg's near end lets the leg point anywhere but for a range of
  /// its angle with the U's fixed axis, which it records; the reason if not.
  std::string universal_leg(Leg& leg, int near, int l1, const Vec3& direction) const {
    const Joint& u = l_.joints[near];
    if (u.first.link == l1) return "since its U's first axis is fixed in the leg";
    const Vec3 fixed = unit_axis(near, 0), own = unit_axis(near, 1);
    if (!rigid::dot(fixed, own).expand().is_zero())
      return "since its U's axes are not perpendicular";
    if (!rigid::dot(direction, own).expand().is_zero())
      return "since the leg is not perpendicular to its U's second axis";
    if (!turns_all_round(m_, u.freedoms[0])) return "since its U's first angle is limited";
    for (const Vec3* v : {&fixed, &own, &direction})
      for (int i = 0; i < 3; ++i)
        if (!GiNaC::is_a<GiNaC::numeric>((*v)[i].evalf()))
          return "since its U's axes depend on parameters";
    leg.universal = near;
    leg.fixed_axis = fixed;
    const Freedom& tilt = u.freedoms[1];
    if (turns_all_round(m_, tilt)) {
      leg.can_lock = true;
      return "";
    }
    // The signed angle from the fixed axis to the leg, about the second axis, grows with the
    // second angle: the leg's angle with the fixed axis is |theta0 + t| on (-pi, pi].
    const double theta0 =
        std::atan2(m_.at_defaults(rigid::dot(direction, rigid::cross(own, fixed))),
                   m_.at_defaults(rigid::dot(direction, fixed)));
    const double from = theta0 + m_.at_defaults(tilt.lo), to = theta0 + m_.at_defaults(tilt.hi);
    const auto reaches = [&](double target) {
      const double k = std::ceil((from - target) / (2 * M_PI));
      return target + 2 * M_PI * k <= to + 1e-12;
    };
    const auto polar = [](double t) { return std::acos(std::cos(t)); };
    const double lowest = reaches(0) ? 0 : std::min(polar(from), polar(to));
    const double highest = reaches(M_PI) ? M_PI : std::max(polar(from), polar(to));
    leg.can_lock = lowest == 0 || highest == M_PI;
    const auto clean = [](double c) { return std::abs(c) < 1e-14 ? 0.0 : c; };
    if (lowest > 0) leg.cos_highest = clean(std::cos(lowest));
    if (highest < M_PI) leg.cos_lowest = clean(std::cos(highest));
    return "";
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
    for (const Leg& c : legs_)
      if (!reached[c.ends[0].link] || !reached[c.ends[1].link])
        throw CompileError(l_.links[c.links.front()].location,
                           "the " + c.kind + " leg of '" + l_.links[c.links.front()].name +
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
    if (joint.follows) return false;
    if (removed_joint_[j]) return leg_slide_[j];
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
          // A reduced leg's U range is an inequality on its ends (leg_equations).
          if (f.limited && !removed_joint_[j])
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
    for (Leg& leg : legs_) leg_equations(leg, ++loop);
  }

  /// A leg's names: "the U-P-S leg lower1, upper1 (joints U1, P1, S1)".
  std::string leg_name(const Leg& leg) const {
    std::string links, joints;
    for (const int k : leg.links) links += (links.empty() ? "" : ", ") + l_.links[k].name;
    for (const int j : leg.joints) joints += (joints.empty() ? "" : ", ") + l_.joints[j].name;
    return "the " + leg.kind + " leg " + links + " (joints " + joints + ")";
  }

  /// |B - A|^2 = rho^2 between the leg's ends; a U's range of angles between the leg and its
  /// fixed axis u as rho cos(largest) <= d.u <= rho cos(smallest); and the U's gimbal lock,
  /// u x d = 0, as the leg's own singularity.
  void leg_equations(Leg& leg, int loop) {
    derivation_.loop_joints.push_back(leg.joints.front());
    leg_loop_.push_back(loop);
    const std::string name = "loop " + std::to_string(loop);
    const Vec3 d = world(leg.ends[1]) - world(leg.ends[0]);
    const std::string chain = chain_of(leg.ends[0].link, leg.ends[1].link);
    if (leg.prismatic < 0) {
      add_constraint(rigid::dot(d, d) - leg.length_squared,
                     name + " distance: the S-S coupler " + l_.links[leg.links.front()].name +
                         " keeps joints " + l_.joints[leg.joints[0]].name + " and " +
                         l_.joints[leg.joints[1]].name + " apart, closing the chain of " + chain);
      return;
    }
    const ex rho = (leg.offset + leg.slope * symbols_[leg.prismatic][0].value).expand();
    leg.length = rho;
    const std::string length = expression_text(rho, TextStyle::math);
    add_constraint(rigid::dot(d, d) - GiNaC::pow(rho, 2),
                   name + " distance: " + leg_name(leg) + " keeps its ends " + length +
                       " apart, closing the chain of " + chain);
    m_.legs.push_back({leg_name(leg) + ": reduced to " + name + "'s distance " + length, true});
    if (leg.universal < 0) return;
    const Joint& u = l_.joints[leg.universal];
    const Vec3 axis = rigid::expanded(pose_[leg.ends[0].link].R * leg.fixed_axis);
    const ex along = rigid::dot(d, axis).expand();
    const std::string range = name + " direction: " + u.freedoms[1].name +
                              "'s range as the angle of " + leg_name(leg) + " with " +
                              u.freedoms[0].name + "'s axis";
    if (leg.cos_lowest) add_inequality(along - decimal(*leg.cos_lowest) * rho, range + ", largest");
    if (leg.cos_highest)
      add_inequality(decimal(*leg.cos_highest) * rho - along, range + ", smallest");
    if (!leg.can_lock) return;
    ir::LegSingularity lock{leg_name(leg),
                            {},
                            name + " lock: the leg along " + u.freedoms[0].name + "'s axis, " +
                                u.name + "'s gimbal lock"};
    for (const ex& e : rigid::expanded(rigid::cross(axis, d)))
      if (!e.is_zero()) lock.polynomials.push_back(e);
    m_.leg_singularities.push_back(lock);
  }

  /// A double as an exact decimal (a cosine of a range's end).
  static ex decimal(double v) {
    return GiNaC::numeric(std::llround(v * 1e15)) / GiNaC::numeric(1000000000000000LL);
  }

  void add_inequality(const ex& polynomial, const std::string& origin) {
    const ex p = polynomial.expand();
    if (!p.is_zero()) m_.inequalities.push_back({p, origin});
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
  const bool full_legs_;
  std::set<ex, GiNaC::ex_is_less> variable_set_;
  Derivation& derivation_;
  std::vector<Leg> legs_;
  std::vector<int> leg_loop_;
  std::vector<bool> removed_joint_, removed_link_, leg_slide_;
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
    // A leg's links have no pose of their own: their points at its end joints are where those
    // joints' other points are, and any others are not drawn.
    for (const spatial::Leg& leg : placement.legs) {
      if (std::find(leg.links.begin(), leg.links.end(), r.link) == leg.links.end()) continue;
      for (int k = 0; k < 2; ++k) {
        const Joint& j = linkage.joints[k == 0 ? leg.joints.front() : leg.joints.back()];
        const PointRef& own = j.first.link == leg.ends[k].link ? j.second : j.first;
        if (own.link == r.link && own.point == r.point) return placement.world(leg.ends[k]);
      }
      return std::nullopt;
    }
    return placement.world(r);
  });
  return derivation;
}

}  // namespace singc::linkage
