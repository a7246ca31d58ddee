// What both linkage passes share: the dispatch between them, and the bookkeeping of the
// quantities and configuration variables they declare.
#include "linkage/linkage.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace singc::linkage {

Derivation derive(const Linkage& linkage, ir::Mechanism& mechanism, const SpatialOptions& options) {
  return linkage.spatial ? derive_spatial(linkage, mechanism, options)
                         : derive_planar(linkage, mechanism);
}

namespace {

const char* kind_name(JointKind kind) {
  switch (kind) {
    case JointKind::revolute:
      return "revolute";
    case JointKind::prismatic:
      return "prismatic";
    case JointKind::cylindrical:
      return "cylindrical";
    case JointKind::universal:
      return "universal";
    case JointKind::spherical:
      return "spherical";
    case JointKind::free:
      return "free";
    case JointKind::fixed:
      break;
  }
  return "fixed";
}

}  // namespace

ir::Drawing drawing_of(const Linkage& l,
                       const std::function<std::optional<Vec3>(const PointRef&)>& world) {
  ir::Drawing d;
  d.spatial = l.spatial;
  // Points a world position is missing for are left out, so indices are remapped.
  std::vector<std::vector<int>> drawn(l.links.size());
  for (std::size_t k = 0; k < l.links.size(); ++k) {
    const Link& link = l.links[k];
    ir::DrawnLink out{link.name, link.ground, false, {}};
    for (std::size_t p = 0; p < link.points.size(); ++p) {
      const std::optional<Vec3> at = world({int(k), int(p)});
      drawn[k].push_back(at ? int(out.points.size()) : -1);
      if (at) out.points.push_back({link.points[p].name, (*at)[0], (*at)[1], (*at)[2]});
    }
    d.links.push_back(std::move(out));
  }
  const auto is_joint_rate = [](const std::vector<Velocity>& velocities, int joint) {
    return std::any_of(velocities.begin(), velocities.end(), [&](const Velocity& v) {
      return v.kind == VelocityKind::joint_rate && v.index == joint;
    });
  };
  for (std::size_t j = 0; j < l.joints.size(); ++j) {
    const Joint& joint = l.joints[j];
    const int first = drawn[joint.first.link][joint.first.point];
    const int second = drawn[joint.second.link][joint.second.point];
    if (first < 0 || second < 0) continue;
    d.joints.push_back({joint.name, kind_name(joint.kind), joint.first.link, first,
                        joint.second.link, second, is_joint_rate(l.inputs, int(j)),
                        is_joint_rate(l.outputs, int(j))});
  }
  for (const Velocity& v : l.outputs) {
    if (v.kind == VelocityKind::angular_velocity || v.kind == VelocityKind::twist)
      d.links[v.index].output = true;
    if (v.kind == VelocityKind::point_velocity && drawn[v.index][v.point] >= 0)
      d.output_points.emplace_back(v.index, drawn[v.index][v.point]);
  }
  return d;
}

int rate_count(JointKind kind) {
  switch (kind) {
    case JointKind::revolute:
    case JointKind::prismatic:
      return 1;
    case JointKind::cylindrical:
    case JointKind::universal:
      return 2;
    case JointKind::spherical:
      return 3;
    case JointKind::free:
      return 6;
    case JointKind::fixed:
      break;
  }
  return 0;
}

int add_quantity(ir::Mechanism& m, const std::string& name, QuantityKind kind, const GiNaC::ex& lo,
                 const GiNaC::ex& hi, const SourceLocation& at) {
  const int q = int(m.quantities.size());
  m.quantities.push_back({name, kind, Role::passive, lo, hi, at, {}});
  return q;
}

GiNaC::ex add_variable(ir::Mechanism& m, const std::string& name, VariableKind kind, int quantity) {
  m.configuration.push_back({name, kind, quantity, GiNaC::realsymbol(name)});
  return m.configuration.back().symbol;
}

void assign_roles(const Linkage& l, ir::Mechanism& m,
                  const std::function<std::vector<int>(const Velocity&)>& quantities_of) {
  using Roles = std::pair<const std::vector<Velocity>*, Role>;
  for (const auto& [list, role] : {Roles{&l.inputs, Role::input}, Roles{&l.outputs, Role::output}})
    for (const Velocity& v : *list)
      for (const int q : quantities_of(v)) {
        m.quantities[q].role = role;
        m.quantities[q].role_location = v.location;
      }
}

namespace {

/// A constant as a floating-point number unless it is rational (cos(13/36 Pi) is one number to
/// the kernels); an expression in the parameters stays as it is.
GiNaC::ex number(const GiNaC::ex& e) {
  const GiNaC::ex value = e.evalf();
  return GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::is_a<GiNaC::numeric>(value) ? e : value;
}

/// A limit needs a range of some width: g divides by it. One of none locks the freedom, which
/// a fixed joint or --fix says plainly (a URDF `<limit lower="0" upper="0">` included).
void require_width(const ir::Mechanism& m, const Freedom& f) {
  if (m.at_defaults(f.hi - f.lo) > 0) return;
  std::ostringstream range;
  range << "[" << m.at_defaults(f.lo) << ", " << m.at_defaults(f.hi) << "]";
  throw CompileError(f.location, "the range of '" + f.name + "', " + range.str() +
                                     ", has no width: lock the joint with a fixed joint or "
                                     "--fix instead");
}

std::string range_origin(const ir::Mechanism& m, const Freedom& f) {
  std::ostringstream range;
  range << "line " << f.location.line << ": " << f.name << " in [" << m.at_defaults(f.lo) << ", "
        << m.at_defaults(f.hi) << "]";
  return range.str();
}

}  // namespace

void set_column_quantities(ir::VelocityMatrix& L, std::size_t first,
                           const std::vector<int>& quantities) {
  if (quantities.size() != L.columns.size() - first) return;
  for (std::size_t k = 0; k < quantities.size(); ++k) L.columns[first + k].quantity = quantities[k];
}

bool turns_all_round(const ir::Mechanism& m, const Freedom& f) {
  return m.at_defaults(f.hi - f.lo) >= 2 * M_PI - 1e-12;
}

// On the unit circle, (cos t, sin t) is on the arc [lo, hi] (hi - lo < 2 pi) exactly where it is
// within h = (hi - lo) / 2 of the arc's middle m: g = (cos(t - m) - cos h) / (1 - cos h) >= 0,
// whose derivative -sin(t - m) / (1 - cos h) is nonzero at both limits.
ir::JointLimit angle_limit(const ir::Mechanism& m, const Freedom& f, const GiNaC::ex& c,
                           const GiNaC::ex& s, int column, bool in_range) {
  require_width(m, f);
  const GiNaC::ex middle = (f.lo + f.hi) / 2, half = (f.hi - f.lo) / 2;
  const GiNaC::ex scale = number(1 / (1 - GiNaC::cos(half)));
  const GiNaC::ex cm = number(GiNaC::cos(middle)), sm = number(GiNaC::sin(middle));
  return {f.name,
          (scale * (cm * c + sm * s - number(GiNaC::cos(half)))).expand(),
          (scale * (sm * c - cm * s)).expand(),
          column,
          in_range,
          range_origin(m, f) + ": (cos(" + f.name + " - m) - cos h) / (1 - cos h) >= 0"};
}

// g = (d - lo)(hi - d) / h^2 with h = (hi - lo) / 2: at most 1, at the middle.
ir::JointLimit slide_limit(const ir::Mechanism& m, const Freedom& f, const GiNaC::ex& d,
                           int column) {
  require_width(m, f);
  const GiNaC::ex half = (f.hi - f.lo) / 2, scale = 1 / GiNaC::pow(half, 2);
  return {f.name,
          (scale * (d - f.lo) * (f.hi - d)).expand(),
          (scale * (f.lo + f.hi - 2 * d)).expand(),
          column,
          true,
          range_origin(m, f) + ": (" + f.name + " - lo)(hi - " + f.name + ") / h^2 >= 0"};
}

}  // namespace singc::linkage
