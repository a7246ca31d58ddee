// Pass 2 for links and joints: the links, joints and velocities of a file, with names resolved
// to indices and numbers to expressions in the parameters (see resolve_linkage.hpp). Whether the
// linkage is planar or spatial is settled here, from its points.
#include "language/resolve_linkage.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#include "urdf/urdf.hpp"

namespace singc {
namespace {

using GiNaC::ex;

constexpr const char* kPlanarOrSpatial =
    ": a linkage is planar, every point and axis (x, y), or spatial, every one (x, y, z)";

class LinkageResolver {
 public:
  LinkageResolver(const ast::Mechanism& m, ResolverContext& context) : ast_(m), c_(context) {}

  linkage::Linkage run() {
    linkage::Linkage l;
    l.spatial = is_spatial();
    if (!ast_.robots.empty()) read_robot(l);
    for (const auto& decl : ast_.links) l.links.push_back(resolve_link(decl, l));
    if (std::none_of(l.links.begin(), l.links.end(), [](const auto& k) { return k.ground; }))
      throw CompileError(start(), "no 'ground' line: a linkage needs a ground link");
    for (const auto& decl : ast_.extra_points) add_point(decl, l);
    if (ast_.joints.empty() && l.joints.empty())
      throw CompileError(start(), "the linkage has no joint");
    for (const auto& decl : ast_.joints) l.joints.push_back(resolve_joint(decl, l));
    check_roles_named(ast_);
    std::map<std::string, std::string> used;
    for (const auto& r : ast_.inputs) l.inputs.push_back(resolve_velocity(r, l, "input", used));
    for (const auto& r : ast_.outputs) l.outputs.push_back(resolve_velocity(r, l, "output", used));
    return l;
  }

  /// A linkage is spatial when its points are (x, y, z); planar when they are (x, y). A binary
  /// link (`P, Q length L`) fits either. Mixed dimensions, and a joint or velocity that only a
  /// spatial linkage has in a planar one, are errors.
  bool is_spatial() const {
    if (!ast_.robots.empty()) {
      for (const auto& link : ast_.links)
        for (const auto* items : {&link.points, &link.axes})
          for (const auto& p : *items)
            if (p.coordinates.size() != 3 && !link.binary)
              throw CompileError(p.location, "'" + p.name + "' has " + dimension(p) +
                                                 ", but a URDF robot is spatial: every point "
                                                 "and axis is (x, y, z)");
      return true;
    }
    const ast::PointDecl* first = nullptr;
    for (const auto& link : ast_.links) {
      if (link.binary) continue;
      for (const auto* items : {&link.points, &link.axes})
        for (const auto& p : *items) {
          if (!first) {
            first = &p;
            continue;
          }
          if (p.coordinates.size() != first->coordinates.size())
            throw CompileError(p.location, "'" + p.name + "' has " + dimension(p) + " but '" +
                                               first->name + "' (line " +
                                               std::to_string(first->location.line) + ") has " +
                                               dimension(*first) + kPlanarOrSpatial);
        }
    }
    if (first && first->coordinates.size() == 3) return true;
    // Planar, or only binary links: a spatial joint or velocity then makes it spatial only
    // when no point says otherwise.
    for (const auto& j : ast_.joints) {
      const char* kind = spatial_joint_kind(j);
      if (!kind) continue;
      if (!first) return true;
      const std::string planar = "this linkage is planar ('" + first->name + "' at line " +
                                 std::to_string(first->location.line) + " is (x, y))";
      if (j.kind == ast::JointDecl::Kind::revolute)
        throw CompileError(j.axes[0].location,
                           "'about' gives a revolute joint an axis in space, but " + planar +
                               ": a planar revolute joint turns about z");
      throw CompileError(j.location, std::string("a ") + kind +
                                         " joint belongs to a spatial linkage, whose points are "
                                         "(x, y, z), but " +
                                         planar);
    }
    for (const auto* list : {&ast_.inputs, &ast_.outputs})
      for (const auto& r : *list)
        if (r.kind == ast::RoleDecl::Kind::twist) {
          if (!first) return true;
          throw CompileError(r.location,
                             "twist() belongs to spatial linkages; in a planar one name "
                             "omega(LINK) and velocity(LINK.POINT)");
        }
    return false;
  }

  static std::string dimension(const ast::PointDecl& p) {
    return std::to_string(p.coordinates.size()) + " coordinates";
  }

  /// The kind of a joint that exists only in space ("spherical", ...), or null.
  static const char* spatial_joint_kind(const ast::JointDecl& j) {
    using K = ast::JointDecl::Kind;
    switch (j.kind) {
      case K::cylindrical:
        return "cylindrical";
      case K::universal:
        return "universal";
      case K::spherical:
        return "spherical";
      case K::free:
        return "free";
      case K::revolute:
        return j.axes.empty() ? nullptr : "revolute";
      case K::prismatic:
        break;
    }
    return nullptr;
  }

  linkage::Link resolve_link(const ast::LinkDecl& decl, const linkage::Linkage& so_far) {
    if (decl.ground)
      for (const auto& k : so_far.links)
        if (k.ground)
          throw CompileError(
              decl.location,
              ast_.robots.empty()
                  ? "a second ground ('" + k.name + "' is the ground); list all its points there"
                  : "the URDF's root link '" + k.name +
                        "' is the ground; add points to it with 'point'");
    c_.declare_name(decl.name, decl.location, {NameKind::link, int(so_far.links.size())});
    linkage::Link link{decl.name, decl.ground, {}, {}, decl.location};
    for (const auto& p : decl.points) {
      for (const auto& q : link.points)
        if (q.name == p.name)
          throw CompileError(p.location,
                             "point '" + p.name + "' is defined twice in link '" + decl.name + "'");
      link.points.push_back({p.name, vector_of(p.coordinates, "a point's coordinate"), p.location});
    }
    for (const auto& a : decl.axes) {
      for (const auto& q : link.axes)
        if (q.name == a.name)
          throw CompileError(a.location,
                             "axis '" + a.name + "' is defined twice in link '" + decl.name + "'");
      const linkage::Vec3 v = vector_of(a.coordinates, "an axis's coordinate");
      require_direction(v, a.location, "axis '" + a.name + "'");
      link.axes.push_back({a.name, v, a.location});
    }
    return link;
  }

  /// Two or three constant coordinates; z is 0 when there are two.
  linkage::Vec3 vector_of(const std::vector<ast::ExprPtr>& coordinates, const std::string& what) {
    linkage::Vec3 v{0, 0, 0};
    for (std::size_t i = 0; i < coordinates.size(); ++i) v[i] = c_.constant(*coordinates[i], what);
    return v;
  }

  void require_direction(const linkage::Vec3& v, const SourceLocation& at,
                         const std::string& what) const {
    double square = 0;
    for (const auto& c : v) {
      const double x = c_.evaluate(c, at, what);
      square += x * x;
    }
    if (square == 0.0) throw CompileError(at, what + " is zero and has no direction");
  }

  int link_index(const std::string& name, const SourceLocation& at) const {
    const NameInfo* info = c_.find_link(name);
    if (!info) throw CompileError(at, "unknown link '" + name + "'");
    return info->index;
  }

  linkage::PointRef point_ref(const ast::PointRef& r, const linkage::Linkage& l) const {
    const int k = link_index(r.link, r.location);
    const auto& points = l.links[k].points;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (points[i].name == r.point) return {k, int(i)};
    std::string names;
    for (const auto& p : points) names += (names.empty() ? "" : ", ") + p.name;
    throw CompileError(r.location, "link '" + r.link + "' has no point '" + r.point +
                                       "' (its points: " + names + ")");
  }

  linkage::Joint resolve_joint(const ast::JointDecl& decl, const linkage::Linkage& l) {
    using K = ast::JointDecl::Kind;
    c_.declare_name(decl.name, decl.location, {NameKind::joint, int(l.joints.size())});
    linkage::Joint joint;
    joint.name = decl.name;
    joint.location = decl.location;
    joint.first = point_ref(decl.first, l);
    joint.second = point_ref(decl.second, l);
    if (joint.first.link == joint.second.link)
      throw CompileError(decl.second.location,
                         "joint '" + decl.name + "' joins link '" + decl.first.link +
                             "' to itself; a joint connects two different links");
    if (l.spatial && decl.kind == K::revolute && decl.axes.empty())
      throw CompileError(decl.location, "revolute joint '" + decl.name +
                                            "' of a spatial linkage needs its axis: about "
                                            "(x, y, z) or about LINK.AXIS");
    for (const auto& a : decl.axes) joint.axes.push_back(axis(a, decl, l));
    const std::string& n = decl.name;
    auto angle = [&](const std::string& name, std::size_t range) {
      return freedom(name, QuantityKind::angle,
                     range < decl.ranges.size() ? decl.ranges[range] : nullptr, decl.location);
    };
    auto slide = [&](const std::string& name, std::size_t range) {
      return freedom(name, QuantityKind::coordinate, decl.ranges[range], decl.location);
    };
    switch (decl.kind) {
      case K::revolute:
        joint.kind = linkage::JointKind::revolute;
        joint.freedoms.push_back(angle(n, 0));
        break;
      case K::prismatic:
        joint.kind = linkage::JointKind::prismatic;
        joint.freedoms.push_back(slide(n, 0));
        break;
      case K::cylindrical:
        joint.kind = linkage::JointKind::cylindrical;
        joint.freedoms.push_back(angle(n + ".angle", 1));
        joint.freedoms.push_back(slide(n + ".slide", 0));
        break;
      case K::universal:
        joint.kind = linkage::JointKind::universal;
        joint.freedoms.push_back(angle(n + ".1", 0));
        joint.freedoms.push_back(angle(n + ".2", 1));
        require_not_parallel(joint, decl);
        break;
      case K::spherical:
        joint.kind = linkage::JointKind::spherical;
        joint.freedoms.push_back(freedom(n + ".phi", QuantityKind::angle, nullptr, decl.location));
        joint.freedoms.push_back(
            freedom(n + ".theta", QuantityKind::angle, nullptr, decl.location));
        // Euler angles cover each rotation once with theta in [-90deg, 90deg].
        joint.freedoms.back().lo = -GiNaC::Pi / 2;
        joint.freedoms.back().hi = GiNaC::Pi / 2;
        joint.freedoms.push_back(freedom(n + ".psi", QuantityKind::angle, nullptr, decl.location));
        break;
      case K::free:
        joint.kind = linkage::JointKind::free;
        for (std::size_t k = 0; k < 3; ++k) {
          c_.declare_name(decl.position.names[k], decl.position.locations[k],
                          {NameKind::freedom, int(l.joints.size())});
          joint.freedoms.push_back(freedom(decl.position.names[k], QuantityKind::coordinate,
                                           decl.position.ranges[k], decl.position.locations[k]));
        }
        for (std::size_t k = 0; k < 3; ++k) {
          c_.declare_name(decl.orientation.names[k], decl.orientation.locations[k],
                          {NameKind::freedom, int(l.joints.size())});
          joint.freedoms.push_back(freedom(decl.orientation.names[k], QuantityKind::angle,
                                           decl.orientation.ranges[k],
                                           decl.orientation.locations[k]));
        }
        break;
    }
    return joint;
  }

  /// A freedom's quantity: its range as written, else (angles only) the full circle.
  linkage::Freedom freedom(const std::string& name, QuantityKind kind,
                           const std::shared_ptr<const ast::Range>& written,
                           const SourceLocation& at) {
    linkage::Freedom f{name, kind, -GiNaC::Pi, GiNaC::Pi, written != nullptr, at};
    if (written) {
      std::tie(f.lo, f.hi) = c_.range(*written, name);
      f.location = written->location;
    }
    return f;
  }

  /// A joint's axis, written in place or named: (dx, dy) in a planar linkage, (x, y, z) in a
  /// spatial one, never zero.
  linkage::Vec3 axis(const ast::AxisDecl& a, const ast::JointDecl& joint,
                     const linkage::Linkage& l) {
    if (!a.components.empty()) {
      const std::size_t wanted = l.spatial ? 3 : 2;
      if (a.components.size() != wanted)
        throw CompileError(a.location,
                           "the axis has " + std::to_string(a.components.size()) +
                               " coordinates; in a " + (l.spatial ? "spatial" : "planar") +
                               " linkage an axis is " + (l.spatial ? "(x, y, z)" : "(dx, dy)"));
      const linkage::Vec3 v = vector_of(a.components, "an axis's coordinate");
      require_direction(v, a.location, "the axis");
      return v;
    }
    const int k = link_index(a.named.link, a.named.location);
    if (a.named.link != joint.first.link && a.named.link != joint.second.link)
      throw CompileError(a.named.location, "axis '" + a.named.link + "." + a.named.point +
                                               "' is not on joint '" + joint.name +
                                               "', which joins '" + joint.first.link + "' and '" +
                                               joint.second.link + "'");
    for (const auto& axis : l.links[k].axes)
      if (axis.name == a.named.point) return axis.at;
    std::string names;
    for (const auto& axis : l.links[k].axes) names += (names.empty() ? "" : ", ") + axis.name;
    throw CompileError(a.named.location,
                       "link '" + a.named.link + "' has no axis '" + a.named.point + "'" +
                           (names.empty() ? " (it declares none: axis NAME = (x, y, z))"
                                          : " (its axes: " + names + ")"));
  }

  void require_not_parallel(const linkage::Joint& j, const ast::JointDecl& decl) const {
    double cross = 0;
    for (int i = 0; i < 3; ++i) {
      const int a = (i + 1) % 3, b = (i + 2) % 3;
      const ex c = j.axes[0][a] * j.axes[1][b] - j.axes[0][b] * j.axes[1][a];
      const double x = c_.evaluate(c, decl.axes[1].location, "the axes' cross product");
      cross += x * x;
    }
    if (cross == 0.0)
      throw CompileError(decl.axes[1].location, "the universal joint '" + decl.name +
                                                    "' has parallel axes; they must cross");
  }

  linkage::Velocity resolve_velocity(const ast::RoleDecl& r, const linkage::Linkage& l,
                                     const std::string& word,
                                     std::map<std::string, std::string>& used) const {
    using K = ast::RoleDecl::Kind;
    linkage::Velocity v{linkage::VelocityKind::joint_rate, -1, -1, r.location, {}};
    std::string spelled;
    switch (r.kind) {
      case K::name:
        throw CompileError(r.location,
                           "in a linkage, inputs and outputs are rate(JOINT), omega(LINK), "
                           "velocity(LINK.POINT) or twist(LINK), not a bare name");
      case K::rate: {
        const NameInfo* info = c_.find_name(r.name);
        if (!info || info->kind != NameKind::joint)
          throw CompileError(r.location, "unknown joint '" + r.name + "'");
        v.index = info->index;
        if (l.joints[v.index].kind == linkage::JointKind::fixed)
          throw CompileError(r.location, "joint '" + r.name + "' is fixed: it has no rate");
        if (const auto& follow = l.joints[v.index].follows)
          throw CompileError(r.location, "joint '" + r.name + "' follows '" +
                                             l.joints[follow->joint].name +
                                             "' (<mimic>): its rate is that joint's, times the "
                                             "multiplier; name rate(" +
                                             l.joints[follow->joint].name + ")");
        spelled = "rate(" + r.name + ")";
        break;
      }
      case K::omega:
        v.kind = linkage::VelocityKind::angular_velocity;
        v.index = moving_link(r, l, "omega");
        spelled = "omega(" + r.name + ")";
        break;
      case K::twist:
        v.kind = linkage::VelocityKind::twist;
        v.index = moving_link(r, l, "twist");
        spelled = "twist(" + r.name + ")";
        break;
      case K::velocity: {
        v.kind = linkage::VelocityKind::point_velocity;
        v.index = moving_link(r, l, "velocity");
        const linkage::PointRef p = point_ref({r.name, r.point, r.location}, l);
        v.point = p.point;
        spelled = "velocity(" + r.name + "." + r.point + ")";
        break;
      }
    }
    if (const auto it = used.find(spelled); it != used.end())
      throw CompileError(r.location,
                         spelled + " is already an " + it->second +
                             (it->second == word ? "" : "; it cannot also be an " + word));
    // A twist holds its link's angular velocity.
    const std::string other = r.kind == K::twist   ? "omega(" + r.name + ")"
                              : r.kind == K::omega ? "twist(" + r.name + ")"
                                                   : "";
    if (!other.empty() && used.count(other))
      throw CompileError(r.location, spelled + " and " + other +
                                         " both hold the angular "
                                         "velocity of '" +
                                         r.name + "'; name one");
    used[spelled] = word;
    return v;
  }

  int moving_link(const ast::RoleDecl& r, const linkage::Linkage& l, const char* what) const {
    const int k = link_index(r.name, r.location);
    if (l.links[k].ground)
      throw CompileError(r.location, std::string(what) + "(" + r.name + ") of the ground, " +
                                         "which does not move");
    return k;
  }

  /// `robot "FILE.urdf"`: the whole tree of the URDF file, its root the ground, its links and
  /// joints named as in the file, before the file's own.
  void read_robot(linkage::Linkage& l) {
    const ast::RobotDecl& decl = ast_.robots.front();
    if (ast_.robots.size() > 1)
      throw CompileError(ast_.robots[1].location, "a second 'robot' line: a file builds on one");
    namespace fs = std::filesystem;
    const fs::path path = fs::path(decl.path).is_absolute()
                              ? fs::path(decl.path)
                              : fs::path(ast_.file).parent_path() / decl.path;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw CompileError(decl.location, "cannot read the URDF file '" + decl.path +
                                            "' (a relative path is from this file's folder)");
    urdf::Robot robot = urdf::read_robot(path.string(), {});
    for (linkage::Link& link : robot.linkage.links) {
      c_.declare_name(link.name, decl.location, {NameKind::link, int(l.links.size())});
      l.links.push_back(std::move(link));
    }
    for (linkage::Joint& joint : robot.linkage.joints) {
      c_.declare_name(joint.name, decl.location, {NameKind::joint, int(l.joints.size())});
      l.joints.push_back(std::move(joint));
    }
    home_ = std::move(robot.home);
    l.read_from = path.string();
    l.reading = std::move(robot.description);
  }

  /// `point LINK.NAME = (x, y, z)` or `axis ...`, in the link's frame: a URDF link's URDF frame,
  /// which its home pose puts in the world.
  void add_point(const ast::ExtraPointDecl& decl, linkage::Linkage& l) {
    const int k = link_index(decl.where.link, decl.where.location);
    linkage::Link& link = l.links[k];
    auto& items = decl.axis ? link.axes : link.points;
    for (const auto& p : items)
      if (p.name == decl.where.point)
        throw CompileError(decl.where.location,
                           std::string(decl.axis ? "axis" : "point") + " '" + decl.where.point +
                               "' is defined twice in link '" + link.name + "'");
    if (decl.coordinates.size() != 3)
      throw CompileError(decl.where.location, "a point or axis added to a link is (x, y, z)");
    linkage::Vec3 v = vector_of(decl.coordinates, "a coordinate");
    if (decl.axis) require_direction(v, decl.where.location, "axis '" + decl.where.point + "'");
    if (const auto it = home_.find(link.name); it != home_.end()) {
      using rigid::operator*;
      using rigid::operator+;
      v = rigid::expanded(decl.axis ? it->second.R * v : it->second.R * v + it->second.t);
    }
    items.push_back({decl.where.point, v, decl.where.location});
  }

 private:
  SourceLocation start() const { return {ast_.file, 1, 1}; }

  const ast::Mechanism& ast_;
  ResolverContext& c_;
  std::map<std::string, rigid::Motion> home_;  // a URDF link's frame at home, by link name
};

}  // namespace

void check_roles_named(const ast::Mechanism& ast) {
  const SourceLocation start{ast.file, 1, 1};
  if (ast.outputs.empty() && !ast.inputs.empty())
    throw CompileError(start,
                       "no 'output' line: name the outputs (or leave out the inputs too, "
                       "for the configuration space only; outputs alone give the workspace)");
}

linkage::Linkage resolve_linkage(const ast::Mechanism& mechanism, ResolverContext& context) {
  return LinkageResolver(mechanism, context).run();
}

}  // namespace singc
