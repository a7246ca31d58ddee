// Fast numeric evaluation of the IR's polynomials: each is flattened once into terms (a double
// coefficient at the parameters' defaults, and powers of configuration variables), so that
// Newton's method in the mobility check does not go through GiNaC at every step.
#pragma once

#include <vector>

#include "singc/ir.hpp"

namespace singc {

class NumericPolynomial {
 public:
  /// `polynomial` in the mechanism's configuration variables and parameters.
  NumericPolynomial(const GiNaC::ex& polynomial, const ir::Mechanism& mechanism);

  /// The value at x (one entry per configuration variable).
  double operator()(const std::vector<double>& x) const;
  /// Adds the gradient at x, times `scale`, into `gradient`.
  void add_gradient(const std::vector<double>& x, double scale, double* gradient) const;

 private:
  struct Term {
    double coefficient;
    std::vector<std::pair<int, int>> powers;  // (variable, exponent)
  };
  std::vector<Term> terms_;
};

}  // namespace singc
