// Test helpers: numeric evaluation of IR expressions and random points of the configuration
// variables (angles as cos/sin pairs on the unit circle).
#pragma once

#include <cmath>
#include <map>
#include <random>
#include <string>

#include <singc/frontend.hpp>

namespace singc::testing {

inline std::string example(const std::string& name) {
  return std::string(SINGC_EXAMPLES_DIR) + "/" + name + ".sym";
}

inline double value(const GiNaC::ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<GiNaC::numeric>(e.subs(at).evalf()).to_double();
}

/// The configuration variables at the given quantity values (by name; radians for angles), the
/// parameters at their defaults.
inline GiNaC::exmap at_quantities(const ir::Mechanism& m, const std::map<std::string, double>& q) {
  GiNaC::exmap at;
  for (const auto& p : m.parameters) at[p.symbol] = p.default_value;
  for (const auto& v : m.configuration) {
    const double x = q.at(m.quantities[v.quantity].name);
    at[v.symbol] = v.kind == VariableKind::cosine ? std::cos(x)
                   : v.kind == VariableKind::sine ? std::sin(x)
                                                  : x;
  }
  return at;
}

/// Parameters at their defaults, angles uniformly on the circle, coordinates in their ranges.
/// `angles` receives the angle of each angle quantity (by quantity index).
inline GiNaC::exmap random_configuration(const ir::Mechanism& m, std::mt19937& rng,
                                         std::map<int, double>* angles = nullptr) {
  GiNaC::exmap at;
  for (const auto& p : m.parameters) at[p.symbol] = p.default_value;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::map<int, double> t;
  for (std::size_t q = 0; q < m.quantities.size(); ++q) t[int(q)] = -3.14159 + 6.28318 * unit(rng);
  for (const auto& v : m.configuration) {
    if (v.kind == VariableKind::cosine) at[v.symbol] = std::cos(t[v.quantity]);
    if (v.kind == VariableKind::sine) at[v.symbol] = std::sin(t[v.quantity]);
    if (v.kind == VariableKind::coordinate) at[v.symbol] = -2.0 + 4.0 * unit(rng);
  }
  if (angles) *angles = t;
  return at;
}

}  // namespace singc::testing
