// The assembly equations of a mechanism, Phi = 0 and cos^2 + sin^2 = 1 for each angle, solved
// numerically by Newton's method with minimum-norm steps (so that it works on the
// under-determined loop equations, landing near its start): for the mobility check's random
// assemblies and for placing a mechanism near a result box (pose.cpp).
#pragma once

#include <vector>

#include "assembly/numeric_polynomial.hpp"
#include "singc/ir.hpp"

namespace singc {

/// The configuration variables at quantity values (one per quantity, angles in radians): a
/// coordinate's value, an angle's cosine and sine.
std::vector<double> configuration_at(const ir::Mechanism& m, const std::vector<double>& values);

class AssemblyEquations {
 public:
  /// The equations at the parameters' default values.
  explicit AssemblyEquations(const ir::Mechanism& m);

  /// Newton from x (one value per configuration variable); true when it lands on the
  /// equations (every residual below 1e-10). Variables marked in `held` (if given, one flag
  /// per variable) keep their values: the others are solved for.
  bool solve(std::vector<double>& x, const std::vector<bool>& held = {}) const;

 private:
  std::size_t size_;
  std::vector<NumericPolynomial> rows_;
};

}  // namespace singc
