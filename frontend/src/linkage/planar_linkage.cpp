// Loop equations and twist velocity equations of a planar linkage (see linkage.hpp). Every
// link's pose is written through the spanning tree from the ground, so each joint off the tree
// closes one loop: its two points must coincide (revolute) or lie on the sliding line
// (prismatic). The same tree gives each link's twist as a sum of joint twists, and a loop's
// twists must sum to zero.
#include <map>
#include <numeric>
#include <queue>

#include "linkage/linkage.hpp"

namespace singc::linkage {
namespace {

using GiNaC::ex;

struct Vec2 {
  ex x = 0, y = 0;
};
Vec2 operator+(const Vec2& a, const Vec2& b) {
  return {a.x + b.x, a.y + b.y};
}
Vec2 operator-(const Vec2& a, const Vec2& b) {
  return {a.x - b.x, a.y - b.y};
}
Vec2 operator*(const ex& k, const Vec2& v) {
  return {k * v.x, k * v.y};
}

/// A planar twist (angular rate, velocity of the point at the world origin) per unit rate.
struct Twist {
  ex w = 0;
  Vec2 v;
};

/// Where a link is: world(P) = origin + R P, with R the rotation by the link's angle.
struct Pose {
  Vec2 origin;
  ex c = 1, s = 0;  // cos and sin of the link's angle (the ground's is 0)
  Vec2 rotate(const Vec2& p) const { return {c * p.x - s * p.y, s * p.x + c * p.y}; }
  Vec2 world(const Vec2& p) const { return origin + rotate(p); }
};

/// How the spanning tree reaches a link: through `joint` from `parent`, moving with sign
/// `sign` the way the joint moves its second link relative to its first.
struct TreeEdge {
  int joint = -1;
  int parent = -1;
  int sign = 0;
};

ex norm_of(const Vec2& v) {
  return GiNaC::sqrt(GiNaC::pow(v.x, 2) + GiNaC::pow(v.y, 2));
}

class Deriver {
 public:
  Deriver(const Linkage& linkage, ir::Mechanism& m) : l_(linkage), m_(m) {}

  Derivation run() {
    orientation_classes();
    spanning_tree();
    declare_angles_and_slides();
    place_links();
    loop_equations();
    point_quantities();
    assign_roles();
    velocity_matrix();
    joint_limits();  // after the velocity matrix: a limit's rate is on its joint's column
    m_.drawing = drawing_of(l_, [this](const PointRef& r) -> std::optional<Vec3> {
      const Vec2 at = world(r);
      return Vec3{at.x, at.y, 0};
    });
    return derivation_;
  }

 private:
  // --- structure ---------------------------------------------------------------------------

  int ground() const {
    for (std::size_t k = 0; k < l_.links.size(); ++k)
      if (l_.links[k].ground) return int(k);
    throw std::logic_error("internal error: no ground");
  }

  int find(int k) const { return class_[k] == k ? k : find(class_[k]); }

  /// A prismatic joint keeps its links parallel, so they share one orientation.
  void orientation_classes() {
    class_.resize(l_.links.size());
    std::iota(class_.begin(), class_.end(), 0);
    for (const Joint& j : l_.joints) {
      if (j.kind != JointKind::prismatic) continue;
      int a = find(j.first.link), b = find(j.second.link);
      if (a > b) std::swap(a, b);
      class_[b] = a;  // the root is the class's first link in declaration order
    }
  }

  bool fixed_orientation(int link) const { return find(link) == find(ground()); }

  void spanning_tree() {
    tree_.assign(l_.links.size(), {});
    in_tree_.assign(l_.joints.size(), false);
    std::vector<bool> reached(l_.links.size(), false);
    std::queue<int> queue;
    reached[ground()] = true;
    queue.push(ground());
    order_.clear();
    while (!queue.empty()) {
      const int k = queue.front();
      queue.pop();
      order_.push_back(k);
      for (std::size_t j = 0; j < l_.joints.size(); ++j) {
        const Joint& joint = l_.joints[j];
        int other = -1, sign = 0;
        if (joint.first.link == k) {
          other = joint.second.link;
          sign = 1;
        } else if (joint.second.link == k) {
          other = joint.first.link;
          sign = -1;
        }
        if (other < 0 || reached[other]) continue;
        reached[other] = true;
        tree_[other] = {int(j), k, sign};
        in_tree_[j] = true;
        queue.push(other);
      }
    }
    for (std::size_t k = 0; k < l_.links.size(); ++k)
      if (!reached[k])
        throw CompileError(l_.links[k].location,
                           "link '" + l_.links[k].name +
                               "' is not connected to the ground by any chain of joints");
  }

  // --- configuration -----------------------------------------------------------------------

  int add_quantity(const std::string& name, QuantityKind kind, const ex& lo, const ex& hi,
                   const SourceLocation& at) {
    return linkage::add_quantity(m_, name, kind, lo, hi, at);
  }

  void add_variable(const std::string& name, VariableKind kind, int quantity) {
    linkage::add_variable(m_, name, kind, quantity);
  }

  /// One angle per orientation class but the ground's (named after its first link), then
  /// one coordinate per prismatic slide.
  void declare_angles_and_slides() {
    angle_of_class_.assign(l_.links.size(), -1);
    for (std::size_t k = 0; k < l_.links.size(); ++k) {
      if (find(int(k)) != int(k) || fixed_orientation(int(k))) continue;
      const std::string& name = l_.links[k].name;
      angle_of_class_[k] =
          add_quantity(name, QuantityKind::angle, -GiNaC::Pi, GiNaC::Pi, l_.links[k].location);
      add_variable("cos(" + name + ")", VariableKind::cosine, angle_of_class_[k]);
      cos_.push_back(m_.configuration.back().symbol);
      add_variable("sin(" + name + ")", VariableKind::sine, angle_of_class_[k]);
      sin_.push_back(m_.configuration.back().symbol);
      trig_of_class_[int(k)] = int(cos_.size()) - 1;
    }
    slide_.assign(l_.joints.size(), -1);
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      const Joint& joint = l_.joints[j];
      if (joint.kind != JointKind::prismatic) continue;
      slide_[j] = add_quantity(joint.name, QuantityKind::coordinate, joint.freedoms[0].lo,
                               joint.freedoms[0].hi, joint.location);
      add_variable(joint.name, VariableKind::coordinate, slide_[j]);
      slide_symbol_[int(j)] = m_.configuration.back().symbol;
    }
  }

  Vec2 local(const PointRef& r) const {
    const Point& p = l_.links[r.link].points[r.point];
    return {p.at[0], p.at[1]};
  }
  Vec2 world(const PointRef& r) const { return pose_[r.link].world(local(r)); }
  /// A prismatic joint's sliding direction in the world. Every pose's rotation is known before
  /// the tree is walked (place_links sets them first), so this holds during the walk too.
  Vec2 direction(const Joint& j) const {
    return pose_[j.first.link].rotate({j.axes[0][0], j.axes[0][1]});
  }

  /// Poses down the tree, with a bound on the distance of each link's origin from the world
  /// origin (for the ranges of point coordinates).
  void place_links() {
    pose_.assign(l_.links.size(), {});
    reach_.assign(l_.links.size(), 0);
    for (std::size_t k = 0; k < l_.links.size(); ++k) {
      const auto it = trig_of_class_.find(find(int(k)));
      if (it == trig_of_class_.end()) continue;
      pose_[k].c = cos_[it->second];
      pose_[k].s = sin_[it->second];
    }
    for (const int k : order_) {
      const TreeEdge& e = tree_[k];
      if (e.joint < 0) continue;  // the ground
      const Joint& j = l_.joints[e.joint];
      const PointRef& at_parent = e.sign > 0 ? j.first : j.second;
      const PointRef& at_child = e.sign > 0 ? j.second : j.first;
      Vec2 origin = world(at_parent) - pose_[k].rotate(local(at_child));
      ex reach = reach_[e.parent] + norm_of(local(at_parent)) + norm_of(local(at_child));
      if (j.kind == JointKind::prismatic) {
        origin = origin + ex(e.sign) * slide_symbol_.at(e.joint) * direction(j);
        const Freedom& slide = j.freedoms[0];
        reach += (GiNaC::sqrt(GiNaC::pow(slide.lo, 2)) + GiNaC::sqrt(GiNaC::pow(slide.hi, 2))) *
                 norm_of({j.axes[0][0], j.axes[0][1]});
      }
      pose_[k].origin = {origin.x.expand(), origin.y.expand()};
      reach_[k] = reach;
    }
  }

  /// The joints from the ground to `link`, the ground's end first.
  std::vector<int> path_to(int link) const {
    std::vector<int> path;
    for (int k = link; tree_[k].joint >= 0; k = tree_[k].parent) path.push_back(k);
    return {path.rbegin(), path.rend()};
  }

  std::string chain_of(const Joint& chord) const {
    std::string names;
    for (const int side : {chord.first.link, chord.second.link})
      for (const int k : path_to(side))
        names += (names.empty() ? "" : ", ") + l_.joints[tree_[k].joint].name;
    return names.empty() ? "the ground" : "joints " + names;
  }

  void loop_equations() {
    int loop = 0;
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (in_tree_[j]) continue;
      const Joint& chord = l_.joints[j];
      Vec2 gap = world(chord.second) - world(chord.first);
      if (chord.kind == JointKind::prismatic)
        gap = gap - slide_symbol_.at(int(j)) * direction(chord);
      ++loop;
      chord_loop_[int(j)] = loop;
      derivation_.loop_joints.push_back(int(j));
      const std::string how = ": joint " + chord.name + " closes the chain of " + chain_of(chord);
      const std::string name = "loop " + std::to_string(loop);
      add_constraint(gap.x, name + " x" + how);
      add_constraint(gap.y, name + " y" + how);
    }
  }

  /// Each limited joint's JointLimit. A revolute joint's angle t = (second link's angle) -
  /// (first's) is no quantity, so its limit is a row of every set, bilinear in the links'
  /// cosines and sines (linear beside the ground); a range of the whole circle is no limit.
  void joint_limits() {
    for (std::size_t k = 0; k < l_.joints.size(); ++k) {
      const Joint& j = l_.joints[k];
      const Freedom& f = j.freedoms[0];
      if (!f.limited) continue;
      if (j.kind == JointKind::prismatic) {
        m_.limits.push_back(slide_limit(m_, f, slide_symbol_.at(int(k)), rate_column_[k]));
        continue;
      }
      if (turns_all_round(m_, f)) continue;
      const Pose &a = pose_[j.first.link], &b = pose_[j.second.link];
      const ex c = b.c * a.c + b.s * a.s, s = b.s * a.c - b.c * a.s;  // cos t, sin t
      ir::JointLimit limit = angle_limit(m_, f, c, s, rate_column_[k], false);
      if (!m_.depends_on_configuration(limit.polynomial))
        throw CompileError(f.location, "joint '" + j.name +
                                           "' has no angle to limit: its links keep one "
                                           "orientation (a prismatic joint joins them)");
      m_.limits.push_back(std::move(limit));
    }
  }

  void add_constraint(const ex& polynomial, const std::string& origin) {
    const ex p = polynomial.expand();
    if (!p.is_zero()) m_.constraints.push_back({p, origin});
  }

  /// The points whose velocities are inputs or outputs get their world coordinates as
  /// quantities ("G.x", "G.y"), so that results show where they are.
  void point_quantities() {
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list) {
        if (v.kind != VelocityKind::point_velocity) continue;
        const PointRef r{v.index, v.point};
        const std::string& name = l_.links[r.link].points[r.point].name;
        const auto seen = point_symbols_.find(name);
        if (seen != point_symbols_.end()) {
          if (seen->second.link == r.link) continue;
          throw CompileError(v.location, "two velocities of points named '" + name +
                                             "' on different links: rename one of the points");
        }
        const ex bound = reach_[r.link] + norm_of(local(r));
        const Vec2 at = world(r);
        PointSymbols symbols{r.link, {}, {}, -1};
        symbols.quantity = int(m_.quantities.size());
        for (const char axis : {'x', 'y'}) {
          const std::string q = name + "." + axis;
          const int index = add_quantity(q, QuantityKind::coordinate, -bound, bound, v.location);
          add_variable(q, VariableKind::coordinate, index);
          const ex& symbol = m_.configuration.back().symbol;
          (axis == 'x' ? symbols.x : symbols.y) = symbol;
          add_constraint(symbol - (axis == 'x' ? at.x : at.y),
                         "point " + q + ": the " + std::string(1, axis) + " of " +
                             l_.links[r.link].name + "." + name);
        }
        point_symbols_[name] = symbols;
      }
  }

  // --- velocities --------------------------------------------------------------------------

  /// The quantity whose derivative is (up to sign) this velocity, if there is one.
  std::vector<int> quantities_of(const Velocity& v) const {
    switch (v.kind) {
      case VelocityKind::joint_rate: {
        const Joint& j = l_.joints[v.index];
        if (j.kind == JointKind::prismatic) return {slide_[v.index]};
        const bool first_fixed = fixed_orientation(j.first.link);
        const bool second_fixed = fixed_orientation(j.second.link);
        if (first_fixed == second_fixed) return {};
        return {angle_of_class_[find(first_fixed ? j.second.link : j.first.link)]};
      }
      case VelocityKind::angular_velocity:
        return {angle_of_class_[find(v.index)]};
      case VelocityKind::point_velocity: {
        const int q = point_symbols_.at(l_.links[v.index].points[v.point].name).quantity;
        return {q, q + 1};
      }
      case VelocityKind::twist:  // spatial only: the resolver refuses it here
        break;
    }
    return {};
  }

  void assign_roles() {
    linkage::assign_roles(l_, m_, [this](const Velocity& v) { return quantities_of(v); });
  }

  std::string name_of(const Velocity& v) const {
    switch (v.kind) {
      case VelocityKind::joint_rate:
        return l_.joints[v.index].name + "'";
      case VelocityKind::angular_velocity:
        return l_.links[v.index].name + "'";
      case VelocityKind::point_velocity:
        return l_.links[v.index].points[v.point].name;  // + ".x'" and ".y'"
      case VelocityKind::twist:                         // spatial only
        break;
    }
    return {};
  }

  /// Columns: outputs, inputs, then the rates of the other joints in declaration order.
  void velocity_columns() {
    ir::VelocityMatrix& L = m_.velocity;
    rate_column_.assign(l_.joints.size(), -1);
    auto add = [&](const Velocity& v) {
      if (v.kind == VelocityKind::joint_rate) rate_column_[v.index] = int(L.columns.size());
      const std::size_t first = L.columns.size();
      if (v.kind == VelocityKind::point_velocity) {
        L.columns.push_back({name_of(v) + ".x'"});
        L.columns.push_back({name_of(v) + ".y'"});
      } else {
        L.columns.push_back({name_of(v)});
      }
      set_column_quantities(L, first, quantities_of(v));
    };
    for (const Velocity& v : l_.outputs) add(v);
    L.output_count = int(L.columns.size());
    for (const Velocity& v : l_.inputs) add(v);
    L.input_count = int(L.columns.size()) - L.output_count;
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (rate_column_[j] < 0) {
        rate_column_[j] = int(L.columns.size());
        L.columns.push_back({l_.joints[j].name + "'"});
      }
    if (!l_.outputs.empty()) L.first_output = l_.outputs.front().location;
  }

  /// The unit twist of a joint in the world.
  Twist twist_of(int joint) const {
    const Joint& j = l_.joints[joint];
    if (j.kind == JointKind::prismatic) return {0, direction(j)};
    const Vec2 p = world(j.first);
    return {1, {p.y, -p.x}};
  }

  /// The twist of a link relative to the ground: per joint-rate column, its coefficient.
  std::map<int, Twist> twist_of_link(int link) const {
    std::map<int, Twist> t;
    for (const int k : path_to(link)) {
      const Twist u = twist_of(tree_[k].joint);
      const ex sign = tree_[k].sign;
      Twist& column = t[rate_column_[tree_[k].joint]];
      column.w += sign * u.w;
      column.v = column.v + sign * u.v;
    }
    return t;
  }

  /// Adds one row per non-zero component: a twist written as coefficients of columns.
  void add_twist_rows(const std::map<int, Twist>& t, const std::string& origin) {
    const char* parts[] = {"angular", "x", "y"};
    for (int part = 0; part < 3; ++part) {
      std::vector<ex> row(m_.velocity.columns.size(), 0);
      bool any = false;
      for (const auto& [column, twist] : t) {
        const ex& value = part == 0 ? twist.w : part == 1 ? twist.v.x : twist.v.y;
        row[column] = (row[column] + value).expand();
        any = any || !row[column].is_zero();
      }
      if (any) add_row(row, origin + ", " + parts[part]);
    }
  }

  void add_row(const std::vector<ex>& row, const std::string& origin) {
    rows_.push_back(row);
    m_.velocity.row_origins.push_back(origin);
  }

  void velocity_matrix() {
    velocity_columns();
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (in_tree_[j]) continue;
      const Joint& chord = l_.joints[j];
      // T(first) + twist(chord) * rate - T(second) = 0.
      std::map<int, Twist> t = twist_of_link(chord.first.link);
      const Twist u = twist_of(int(j));
      Twist& own = t[rate_column_[j]];
      own.w += u.w;
      own.v = own.v + u.v;
      for (const auto& [column, twist] : twist_of_link(chord.second.link)) {
        t[column].w -= twist.w;
        t[column].v = t[column].v - twist.v;
      }
      add_twist_rows(t, "loop " + std::to_string(chord_loop_.at(int(j))) + " twist");
    }
    int column = 0;
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list) {
        if (v.kind == VelocityKind::angular_velocity) define_angular_velocity(v, column);
        if (v.kind == VelocityKind::point_velocity) define_point_velocity(v, column);
        column += v.kind == VelocityKind::point_velocity ? 2 : 1;
      }
    m_.velocity.entries = GiNaC::matrix(rows_.size(), m_.velocity.columns.size());
    for (std::size_t i = 0; i < rows_.size(); ++i)
      for (std::size_t c = 0; c < rows_[i].size(); ++c) m_.velocity.entries(i, c) = rows_[i][c];
  }

  /// omega - (the angular part of the link's twist) = 0.
  void define_angular_velocity(const Velocity& v, int column) {
    std::vector<ex> row(m_.velocity.columns.size(), 0);
    row[column] = 1;
    for (const auto& [c, twist] : twist_of_link(v.index)) row[c] = (row[c] - twist.w).expand();
    add_row(row, name_of(v) + " = omega(" + l_.links[v.index].name + ")");
  }

  /// v_P - (the link's twist at P) = 0, with P's coordinates as variables.
  void define_point_velocity(const Velocity& v, int column) {
    const PointSymbols& p = point_symbols_.at(name_of(v));
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<ex> row(m_.velocity.columns.size(), 0);
      row[column + axis] = 1;
      for (const auto& [c, twist] : twist_of_link(v.index)) {
        // The velocity at P of the twist (w, v0): v0 + w k x P.
        const ex at = axis == 0 ? twist.v.x - twist.w * p.y : twist.v.y + twist.w * p.x;
        row[c] = (row[c] - at).expand();
      }
      add_row(row, m_.velocity.columns[column + axis].name + " = velocity(" +
                       l_.links[v.index].name + "." + name_of(v) + ")");
    }
  }

  struct PointSymbols {
    int link;
    ex x, y;
    int quantity;
  };

  const Linkage& l_;
  ir::Mechanism& m_;
  Derivation derivation_;
  std::vector<int> class_;           // orientation classes (union-find parents)
  std::vector<TreeEdge> tree_;       // per link
  std::vector<bool> in_tree_;        // per joint
  std::vector<int> order_;           // links in tree order, the ground first
  std::vector<int> angle_of_class_;  // quantity of the class rooted at a link, or -1
  std::map<int, int> trig_of_class_;
  std::vector<ex> cos_, sin_;
  std::vector<int> slide_;  // quantity of a prismatic joint's slide, or -1
  std::map<int, ex> slide_symbol_;
  std::vector<Pose> pose_;
  std::vector<ex> reach_;
  std::map<int, int> chord_loop_;
  std::map<std::string, PointSymbols> point_symbols_;
  std::vector<int> rate_column_;
  std::vector<std::vector<ex>> rows_;
};

}  // namespace

Derivation derive_planar(const Linkage& linkage, ir::Mechanism& mechanism) {
  return Deriver(linkage, mechanism).run();
}

}  // namespace singc::linkage
