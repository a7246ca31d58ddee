// Placing a linkage at a configuration (singc/pose.hpp): quantity values to configuration
// variables, Newton onto the assembly equations, the drawing's points evaluated there.
#include <singc/pose.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "assembly/assembly_equations.hpp"
#include "assembly/numeric_polynomial.hpp"

namespace singc {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void apply_parameters(ir::Mechanism& m, const std::map<std::string, double>& parameters) {
  for (const auto& [name, value] : parameters) {
    bool found = false;
    for (ir::Parameter& p : m.parameters)
      if (p.name == name) {
        p.default_value = value;
        found = true;
      }
    if (!found) throw PoseError("the mechanism " + m.name + " has no parameter '" + name + "'");
  }
}

/// A start for Newton: the given values, and the middle of its range for each other quantity
/// (`given` says which were given).
std::vector<double> quantity_values(const ir::Mechanism& m,
                                    const std::map<std::string, double>& values,
                                    std::vector<bool>& given) {
  std::vector<double> out;
  std::vector<std::string> names;
  for (const ir::Quantity& q : m.quantities) {
    names.push_back(q.name);
    const auto it = values.find(q.name);
    given.push_back(it != values.end());
    out.push_back(it != values.end() ? it->second
                                     : 0.5 * (m.at_defaults(q.lo) + m.at_defaults(q.hi)));
  }
  for (const auto& [name, value] : values)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw PoseError("the mechanism " + m.name + " has no quantity '" + name +
                      "' (quantities: " + joined(names) + ")");
  return out;
}

/// The quantities back from configuration variables: atan2 of an angle's sine and cosine.
std::vector<std::pair<std::string, double>> quantities_at(const ir::Mechanism& m,
                                                          const std::vector<double>& x) {
  std::vector<double> value(m.quantities.size(), 0.0), cosine(m.quantities.size(), 1.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const ir::Variable& v = m.configuration[i];
    if (v.kind == VariableKind::cosine) cosine[std::size_t(v.quantity)] = x[i];
    if (v.kind == VariableKind::coordinate) value[std::size_t(v.quantity)] = x[i];
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const ir::Variable& v = m.configuration[i];
    if (v.kind == VariableKind::sine)
      value[std::size_t(v.quantity)] = std::atan2(x[i], cosine[std::size_t(v.quantity)]);
  }
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t q = 0; q < m.quantities.size(); ++q)
    out.emplace_back(m.quantities[q].name, value[q]);
  return out;
}

/// The configuration variables of the assembly Newton finds from `values`; with quantities to
/// find (not all given), from further starts too when that fails: the free quantities drawn in
/// their ranges by a seeded generator, so that the same request places the linkage the same way.
/// Throws PoseError when no start assembles it.
std::vector<double> assemble(const ir::Mechanism& m, std::vector<double> values,
                             const std::vector<bool>& given) {
  const bool all_given = std::count(given.begin(), given.end(), true) == long(given.size());
  // Some quantities given: those are held and the others found; all of them (a box's
  // middle): all move to the assembly nearby.
  std::vector<bool> held;
  if (!all_given)
    for (const ir::Variable& v : m.configuration) held.push_back(given[std::size_t(v.quantity)]);
  const AssemblyEquations equations(m);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < (all_given ? 1 : 50); ++attempt) {
    if (attempt > 0)
      for (std::size_t q = 0; q < m.quantities.size(); ++q) {
        if (given[q]) continue;
        const double lo = m.at_defaults(m.quantities[q].lo), hi = m.at_defaults(m.quantities[q].hi);
        values[q] = lo + (hi - lo) * unit(random);
      }
    std::vector<double> x = configuration_at(m, values);
    if (equations.solve(x, held)) return x;
  }
  throw PoseError("no assembly of " + m.name +
                  (all_given ? std::string(" was found near the given configuration (is it a "
                                           "result of this mechanism, with these parameters?)")
                             : std::string(" was found with the given values (give more "
                                           "quantities, or others)")));
}

}  // namespace

Pose pose_at(ir::Mechanism m, const std::map<std::string, double>& values,
             const std::map<std::string, double>& parameters) {
  if (m.drawing.links.empty())
    throw PoseError("the mechanism " + m.name +
                    " is written as equations: only links and joints can be drawn");
  apply_parameters(m, parameters);
  std::vector<bool> given;
  const std::vector<double> start = quantity_values(m, values, given);
  const std::vector<double> x = assemble(m, start, given);
  Pose pose;
  pose.mechanism = m.name;
  pose.spatial = m.drawing.spatial;
  pose.quantities = quantities_at(m, x);
  for (const ir::DrawnLink& link : m.drawing.links) {
    PlacedLink placed{link.name, link.ground, link.output, {}};
    for (const ir::DrawnPoint& p : link.points) {
      PlacedPoint point{p.name, {}};
      const GiNaC::ex* coordinates[] = {&p.x, &p.y, &p.z};
      for (int k = 0; k < 3; ++k) point.at[k] = NumericPolynomial(*coordinates[k], m)(x);
      placed.points.push_back(point);
    }
    pose.links.push_back(std::move(placed));
  }
  pose.joints = m.drawing.joints;
  pose.output_points = m.drawing.output_points;
  return pose;
}

}  // namespace singc
