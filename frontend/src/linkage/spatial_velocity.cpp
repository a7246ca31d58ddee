// Pass 2 of a spatial linkage: the velocity matrix from twist loop equations over the joint
// rates (see linkage.hpp). A joint with k freedoms has k unit twists in the world; a link's twist
// is the sum of its tree joints' twists times their rates; each loop's twists sum to zero, six
// rows taken about the point of the loop that settles most passive columns (see
// add_best_twist_rows); each leg reduced to a distance gives one row, d . (v_B - v_A) = rho rho'
// (an S-S coupler: = 0); each input or
// output that is not a joint's rates adds the rows that define it from its link's twist.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "linkage/spatial_linkage.hpp"

namespace singc::linkage::spatial {
namespace {

using rigid::Twist;
using rigid::operator+;
using rigid::operator-;
using rigid::operator*;

const char* const kTwistParts[6] = {"wx", "wy", "wz", "vx", "vy", "vz"};

ex part_of(const Twist& t, int part) {
  return part < 3 ? t.w[part] : t.v[part - 3];
}

std::size_t term_count(const ex& e) {
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : (e.is_zero() ? 0 : 1);
}

/// The entry with fewest terms among e and the forms cos^2 + sin^2 = 1 gives it, one angle at a
/// time: a twist carried through a chain of rotations leaves c^2 + s^2 pairs that the
/// multilinear composition cannot see, and on the configuration space the forms are equal.
ex fewest_terms(ex e, const std::vector<std::pair<ex, ex>>& cosine_sine) {
  for (const auto& [c, s] : cosine_sine) {
    if (!e.has(c) && !e.has(s)) continue;
    const GiNaC::exmap no_s2{{GiNaC::pow(s, 2), 1 - GiNaC::pow(c, 2)}};
    const GiNaC::exmap no_c2{{GiNaC::pow(c, 2), 1 - GiNaC::pow(s, 2)}};
    for (const GiNaC::exmap& rule : {no_s2, no_c2}) {
      const ex other = e.subs(rule, GiNaC::subs_options::algebraic).expand();
      if (term_count(other) < term_count(e)) e = other;
    }
  }
  return e;
}

class VelocityDeriver {
 public:
  VelocityDeriver(const Placement& placement, ir::Mechanism& m)
      : l_(*placement.linkage), p_(placement), m_(m) {}

  void run() {
    assign_roles();
    velocity_matrix();
    joint_limits();
  }

 private:
  /// The limits of the tree joints' limited freedoms (a limited joint off the tree is refused
  /// by the placement). A freedom is a quantity, so its range bounds it already; the limit adds
  /// its rate, on the column of that freedom's rate. A free joint's rates are its link's twist,
  /// not its freedoms' rates: its ranges only bound the search.
  void joint_limits() {
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      const Joint& joint = l_.joints[j];
      if (joint.kind == JointKind::free || joint.kind == JointKind::spherical ||
          p_.rates_removed(int(j)))
        continue;
      for (std::size_t k = 0; k < joint.freedoms.size(); ++k) {
        const Freedom& f = joint.freedoms[k];
        const int q = p_.freedom_quantity[j][k];
        if (!f.limited || q < 0) continue;
        ex value, c, s;
        for (const auto& v : m_.configuration) {
          if (v.quantity != q) continue;
          (v.kind == VariableKind::cosine ? c
           : v.kind == VariableKind::sine ? s
                                          : value) = v.symbol;
        }
        const int column = rate_columns_[j][k];
        if (f.kind == QuantityKind::coordinate) {
          m_.limits.push_back(slide_limit(m_, f, value, column));
        } else if (!turns_all_round(m_, f)) {
          m_.limits.push_back(angle_limit(m_, f, c, s, column, true));
        }
      }
    }
  }

  /// The quantities whose derivatives are this velocity's rates, when its rates are such.
  std::vector<int> quantities_of(const Velocity& v) const {
    if (v.kind == VelocityKind::point_velocity) {
      std::vector<int> out;
      const PointSymbols& p = p_.points.at(l_.links[v.index].points[v.point].name);
      for (const auto& var : m_.configuration)
        for (const ex& s : p.at)
          if (GiNaC::ex(var.symbol).is_equal(s)) out.push_back(var.quantity);
      return out;
    }
    if (v.kind != VelocityKind::joint_rate) return {};
    const Joint& j = l_.joints[v.index];
    if (j.kind == JointKind::spherical || j.kind == JointKind::free) return {};
    std::vector<int> out;
    for (const int q : p_.freedom_quantity[v.index])
      if (q >= 0) out.push_back(q);
    return out;
  }

  void assign_roles() {
    linkage::assign_roles(l_, m_, [this](const Velocity& v) { return quantities_of(v); });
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
        return {n + ".wx'", n + ".wy'", n + ".wz'", n + ".vx'", n + ".vy'", n + ".vz'"};
      case JointKind::fixed:
        break;
    }
    return {};
  }

  /// The names of an input's or output's columns.
  std::vector<std::string> column_names(const Velocity& v) const {
    if (v.kind == VelocityKind::joint_rate) return rate_names(l_.joints[v.index]);
    if (v.kind == VelocityKind::point_velocity) {
      const std::string& p = l_.links[v.index].points[v.point].name;
      return {p + ".x'", p + ".y'", p + ".z'"};
    }
    const std::string& link = l_.links[v.index].name;
    std::vector<std::string> names;
    for (const int part : parts_of(v)) names.push_back(link + "." + kTwistParts[part] + "'");
    return names;
  }

  /// The components of an angular velocity (three) or of a twist (those chosen, or six).
  static std::vector<int> parts_of(const Velocity& v) {
    if (v.kind == VelocityKind::angular_velocity) return {0, 1, 2};
    if (!v.parts.empty()) return v.parts;
    return {0, 1, 2, 3, 4, 5};
  }

  /// The free joint whose rates are this twist: the link's tree joint, when it is a free joint
  /// from the ground as written (its rates are then the link's twist exactly), else -1.
  int free_joint_of_twist(const Velocity& v) const {
    if (v.kind != VelocityKind::twist || parts_of(v).size() != 6) return -1;
    const TreeEdge& e = p_.tree[v.index];
    if (e.joint < 0 || !e.forward || e.parent != p_.ground()) return -1;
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
      set_column_quantities(L, std::size_t(columns.front()), quantities_of(v));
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
      if (!rate_columns_[j].empty() || p_.rates_removed(int(j)) || l_.joints[j].follows) continue;
      for (const std::string& name : rate_names(l_.joints[j])) {
        rate_columns_[j].push_back(int(L.columns.size()));
        L.columns.push_back({name});
        column_joint_.push_back(int(j));
      }
    }
    // A follower moves on its leader's column (its twist is scaled in link_twists()).
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (l_.joints[j].follows) rate_columns_[j] = rate_columns_[l_.joints[j].follows->joint];
    if (!l_.outputs.empty()) L.first_output = l_.outputs.front().location;
  }

  /// Whether a joint's twist is computed from its second link's pose rather than its first's:
  /// from the parent for a tree joint (its own variables do not enter), from the shorter
  /// expression for one that closes a loop (both are equal on the configuration space).
  bool from_second(int joint, std::size_t first_terms, std::size_t second_terms) const {
    const Joint& j = l_.joints[joint];
    if (p_.in_tree[joint]) {
      const int child = p_.tree[j.second.link].joint == joint ? j.second.link : j.first.link;
      return !p_.tree[child].forward;
    }
    return second_terms < first_terms;
  }

  Twist either_side(int joint, const Twist& first, const Twist& second) const {
    return from_second(joint, p_.term_count(first), p_.term_count(second)) ? second : first;
  }

  Twist turn_twist(int joint, int axis) const {
    const Joint& j = l_.joints[joint];
    const Vec3 u = p_.unit_axis(joint, axis);
    return either_side(
        joint, rigid::to_world(p_.pose[j.first.link], rigid::rotation_twist(u, p_.local(j.first))),
        rigid::to_world(p_.pose[j.second.link], rigid::rotation_twist(u, p_.local(j.second))));
  }

  Twist slide_twist(int joint) const {
    const Joint& j = l_.joints[joint];
    const Vec3& d = j.axes[0];
    return either_side(joint, rigid::to_world(p_.pose[j.first.link], rigid::translation_twist(d)),
                       rigid::to_world(p_.pose[j.second.link], rigid::translation_twist(d)));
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
        const Vec3 u1 = p_.unit_axis(index, 0), u2 = p_.unit_axis(index, 1);
        if (p_.in_tree[index]) {
          const Vec3 centre = p_.local(j.first);  // in the frame between the turns
          return {rigid::to_world(p_.middle[index], rigid::rotation_twist(u1, centre)),
                  rigid::to_world(p_.middle[index], rigid::rotation_twist(u2, centre))};
        }
        // Off the tree: each axis from the link it is fixed in.
        return {
            rigid::to_world(p_.pose[j.first.link], rigid::rotation_twist(u1, p_.local(j.first))),
            rigid::to_world(p_.pose[j.second.link], rigid::rotation_twist(u2, p_.local(j.second)))};
      }
      case JointKind::spherical: {
        const Vec3 a = p_.world(j.first), b = p_.world(j.second);
        return turns_about(from_second(index, p_.term_count(a), p_.term_count(b)) ? b : a);
      }
      case JointKind::free: {
        std::vector<Twist> out = turns_about(origin_of(j.second.link));
        for (int k = 0; k < 3; ++k) {
          Vec3 e{0, 0, 0};
          e[k] = 1;
          out.push_back(rigid::translation_twist(e));
        }
        return out;
      }
      case JointKind::fixed:
        break;
    }
    return {};
  }

  /// Where the point whose velocity is twist(LINK)'s linear part is, in the world.
  Vec3 origin_of(int link) const { return p_.world(link, l_.links[link].origin); }

  using TwistSum = std::map<int, Twist>;  // column -> coefficient

  /// The twist of every link relative to the ground, down the tree.
  void link_twists() {
    twists_.assign(l_.joints.size(), {});
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (p_.removed_joint[j]) continue;
      twists_[j] = joint_twists(int(j));
      if (const auto& follow = l_.joints[j].follows)
        for (Twist& t : twists_[j]) t = rigid::expanded(follow->multiplier * t);
    }
    link_twist_.assign(l_.links.size(), {});
    for (const int k : p_.order) {
      const TreeEdge& e = p_.tree[k];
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
    for (const auto& [column, twist] : t) n += p_.term_count(twist);
    return n;
  }

  struct Reference {
    std::string name;
    Vec3 point;
  };

  /// The points a block of twist rows may take its moments about: the world origin, and each
  /// point of the joints whose rates it holds, as each of the joint's links places it. A place
  /// that an earlier candidate has already (a tree joint's point, as either of its links puts
  /// it) is left out: it would score the same and lose the tie, and trying it costs the most
  /// of a long chain's derivation.
  std::vector<Reference> references(const TwistSum& t) const {
    std::vector<Reference> out{{"the origin", {0, 0, 0}}};
    std::set<std::string> seen;
    const auto known = [&](const Vec3& p) {
      return std::any_of(out.begin(), out.end(), [&](const Reference& r) {
        return (r.point[0] - p[0]).expand().is_zero() && (r.point[1] - p[1]).expand().is_zero() &&
               (r.point[2] - p[2]).expand().is_zero();
      });
    };
    for (const auto& [column, twist] : t) {
      const int j = column_joint_[column];
      if (j < 0) continue;
      const Joint& joint = l_.joints[j];
      for (const PointRef& r : {joint.first, joint.second}) {
        const std::string name =
            l_.links[r.link].name + "." + l_.links[r.link].points[r.point].name;
        if (!seen.insert(name).second) continue;
        const Vec3 place = p_.world(r);
        if (!known(place)) out.push_back({name, place});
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
        constant = constant && !p_.depends_on_variables(e);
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
    auto score = [this](const TwistSum& s) {
      return std::make_pair(-settled_columns(s), sum_terms(s));
    };
    const TwistSum approximate = in_floats(t);
    auto lowest = score(approximate);
    const Reference* best = nullptr;
    for (const Reference& r : candidates) {
      const Vec3 c{r.point[0].evalf(), r.point[1].evalf(), r.point[2].evalf()};
      if (const auto n = score(in_floats(about(approximate, c))); n < lowest) {
        best = &r;
        lowest = n;
      }
    }
    add_twist_rows(best ? about(t, best->point) : t,
                   origin + " about " + (best ? best->name : "the origin"));
  }

  /// An expanded entry with its terms below 1e-12 of its largest dropped (the rounding left of
  /// a cancellation).
  static ex chopped(const ex& e) {
    const ex x = e.expand();
    if (!GiNaC::is_a<GiNaC::add>(x)) return x;
    const auto size = [](const ex& term) {
      const ex c = GiNaC::is_a<GiNaC::mul>(term) ? term.op(term.nops() - 1) : term;
      return GiNaC::is_a<GiNaC::numeric>(c) ? std::abs(GiNaC::ex_to<GiNaC::numeric>(c).to_double())
                                            : 1.0;
    };
    double largest = 0;
    for (std::size_t k = 0; k < x.nops(); ++k) largest = std::max(largest, size(x.op(k)));
    ex kept = 0;
    for (std::size_t k = 0; k < x.nops(); ++k)
      if (size(x.op(k)) > 1e-12 * largest) kept += x.op(k);
    return kept;
  }

  /// A twist sum in floating point, for scoring references only: it has the monomials and the
  /// cancellations of the exact sum without the long rationals that a URDF's generic rotations
  /// bring, whose products took most of a long chain's derivation (a humanoid's 8-joint arm:
  /// about 17 of 19 s). The rows are formed exactly about the reference chosen.
  static TwistSum in_floats(const TwistSum& t) {
    TwistSum out;
    for (const auto& [column, twist] : t) {
      Twist f;
      for (int k = 0; k < 3; ++k) {
        f.w[k] = chopped(twist.w[k].evalf());
        f.v[k] = chopped(twist.v[k].evalf());
      }
      out[column] = f;
    }
    return out;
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
      it = p_.term_count(it->second) == 0 ? t.erase(it) : std::next(it);
    }
    return t;
  }

  /// In how many blocks of rows (loops, inputs' and outputs' definitions) each column is.
  void count_column_blocks() {
    column_blocks_.assign(m_.velocity.columns.size(), 0);
    for (std::size_t j = 0; j < l_.joints.size(); ++j)
      if (!p_.in_tree[j] && !p_.removed_joint[j])
        for (const auto& [column, twist] : loop_sum(int(j))) ++column_blocks_[column];
    for (const auto& columns : velocity_columns_)
      for (const int c : columns) ++column_blocks_[c];
    for (const Leg& leg : p_.legs) {
      for (const int end : {0, 1})
        for (const auto& [column, twist] : link_twist_[leg.ends[end].link])
          ++column_blocks_[column];
      if (leg.prismatic >= 0) ++column_blocks_[rate_columns_[leg.prismatic][0]];
    }
    for (const auto* list : {&l_.outputs, &l_.inputs})
      for (const Velocity& v : *list)
        if (v.kind != VelocityKind::joint_rate && free_joint_of_twist(v) < 0)
          for (const auto& [column, twist] : link_twist_[v.index]) ++column_blocks_[column];
  }

  void loop_rows() {
    for (std::size_t j = 0; j < l_.joints.size(); ++j) {
      if (p_.in_tree[j] || p_.removed_joint[j]) continue;
      const TwistSum t = loop_sum(int(j));
      add_best_twist_rows(t, references(t),
                          "loop " + std::to_string(p_.loop_of.at(int(j))) + " twist");
    }
    for (std::size_t k = 0; k < p_.legs.size(); ++k) leg_row(p_.legs[k], p_.leg_loop[k]);
  }

  /// d . (v_B - v_A) - rho slope P' = 0, d the line between the leg's ends, v their velocities,
  /// rho = offset + slope P the leg's length (a coupler's is constant: no P').
  void leg_row(const Leg& c, int loop) {
    const Vec3 a = p_.world(c.ends[0]), b = p_.world(c.ends[1]);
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
    if (c.prismatic >= 0) {
      const int column = rate_columns_[c.prismatic][0];
      row[column] = (row[column] - c.length * c.slope).expand();
    }
    add_row(row, "loop " + std::to_string(loop) + " distance, rate");
  }

  /// The rows that define an input's or output's columns from the twist of its link.
  void define_velocity(const Velocity& v, const std::vector<int>& columns) {
    if (v.kind == VelocityKind::joint_rate || free_joint_of_twist(v) >= 0) return;
    const std::string& link = l_.links[v.index].name;
    const TwistSum& t = link_twist_[v.index];
    static const char* const axes[] = {"x", "y", "z"};
    if (v.kind == VelocityKind::point_velocity) {
      const Vec3& p = p_.points.at(l_.links[v.index].points[v.point].name).at;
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
    if (parts_of(v).size() != 6) {
      // Some components only: each a row about the link's origin o, where the linear part is
      // o's velocity with no angular column in it.
      const Vec3 o = origin_of(v.index);
      const std::vector<int> parts = parts_of(v);
      for (std::size_t i = 0; i < parts.size(); ++i) {
        std::vector<ex> row = empty_row();
        row[columns[i]] = 1;
        for (const auto& [c, twist] : t) {
          const Twist at_o{twist.w, twist.v + rigid::cross(twist.w, o)};
          row[c] = (row[c] - part_of(at_o, parts[i])).expand();
        }
        add_row(row, std::string(kTwistParts[parts[i]]) + " of " + what + " about its origin");
      }
      return;
    }
    // The twist's own columns as a twist sum: its angular part turns about the link's origin
    // o, whose velocity is its linear part, so (w, v_o) is the world-origin twist
    // (w, v_o + o x w); minus the link's twist down the tree, it sums to zero.
    const Vec3 o = origin_of(v.index);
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
    std::vector<std::pair<ex, ex>> cosine_sine;  // per angle
    for (std::size_t k = 0; k + 1 < m_.configuration.size(); ++k)
      if (m_.configuration[k].kind == VariableKind::cosine &&
          m_.configuration[k + 1].kind == VariableKind::sine &&
          m_.configuration[k].quantity == m_.configuration[k + 1].quantity)
        cosine_sine.emplace_back(m_.configuration[k].symbol, m_.configuration[k + 1].symbol);
    m_.velocity.entries = GiNaC::matrix(rows_.size(), m_.velocity.columns.size());
    for (std::size_t i = 0; i < rows_.size(); ++i)
      for (std::size_t c = 0; c < rows_[i].size(); ++c)
        m_.velocity.entries(i, c) = fewest_terms(rows_[i][c], cosine_sine);
  }

  const Linkage& l_;
  const Placement& p_;
  ir::Mechanism& m_;
  std::vector<std::vector<int>> rate_columns_;      // per joint
  std::vector<int> column_joint_;                   // per column: its joint, or -1
  std::vector<int> column_blocks_;                  // per column: the blocks of rows it is in
  std::vector<std::vector<int>> velocity_columns_;  // per output, then per input
  std::vector<std::vector<Twist>> twists_;          // per joint, per rate
  std::vector<TwistSum> link_twist_;                // per link
  std::vector<std::vector<ex>> rows_;
};

}  // namespace

void derive_velocities(const Placement& placement, ir::Mechanism& mechanism) {
  VelocityDeriver(placement, mechanism).run();
}

}  // namespace singc::linkage::spatial
