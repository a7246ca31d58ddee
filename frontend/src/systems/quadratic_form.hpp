// Pass 4: polynomial systems to the quadratic form of method.md section 3. Each monomial of
// degree two or more becomes an auxiliary variable defined by y = x^2 or z = x*y, so that all
// that is left is linear rows over the variables plus those definitions.
#pragma once

#include <string>
#include <vector>

#include "singc/ir.hpp"

namespace singc {

/// polynomial = 0, or polynomial >= 0 when `inequality`. An equation may define a
/// VariableKind::defined variable (`defines`, its index), which then records the row.
struct PolynomialRow {
  GiNaC::ex polynomial;
  std::string origin;
  bool inequality = false;
  int defines = -1;
};

/// Reduces the rows over the given primary variables (symbols not among them are parameters).
/// Auxiliary variables are appended after `primary`, named after their monomial ("x^2*y").
ir::QuadraticSystem reduce_to_quadratic(const std::string& name, const std::string& description,
                                        const std::vector<ir::Variable>& primary,
                                        const std::vector<PolynomialRow>& rows);

}  // namespace singc
